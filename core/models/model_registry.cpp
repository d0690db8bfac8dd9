#include <numbers>

#include "core/models/kinematic_car.h"
#include "core/models/model.h"

namespace rrtbench {

std::map<std::string, ModelSpec> builtin_models() {
  std::map<std::string, ModelSpec> models;
  models["kinematic_car"] = ModelSpec{
      .type = "kinematic_car",
      .description = "kinematic car, eq. 1: state (x, y, theta) at the rear-axle midpoint",
      .state_names = {"x_m", "y_m", "theta_rad"},
      .state_is_angle = {false, false, true},
      .params = {{"wheelbase_m", "distance between the axles, L", true}},
      .input_fields = {{"speed_mps", 1.0}, {"steer_deg", std::numbers::pi / 180.0}},
      .has_closed_form = true,
      .build =
          [](const ModelConfig& c) -> std::unique_ptr<Model> {
        return std::make_unique<KinematicCar>(KinematicCarParams{c.params.at("wheelbase_m")},
                                              c.inputs, c.step);
      },
  };
  return models;
}

}  // namespace rrtbench

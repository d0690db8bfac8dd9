#include <numbers>

#include "core/models/dynamic_bicycle.h"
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
  models["dynamic_bicycle"] = ModelSpec{
      .type = "dynamic_bicycle",
      .description = "dynamic bicycle, eq. 9: state (x, y, theta, Vx, Vy, r) at the centre of "
                     "gravity, body-frame velocities, linear tyres with C_y = -C",
      .state_names = {"x_m", "y_m", "theta_rad", "vx_mps", "vy_mps", "r_radps"},
      .state_is_angle = {false, false, true, false, false, false},
      .params = {{"mass_kg", "m", true},
                 {"inertia_kgm2", "moment of inertia about z, I", true},
                 {"cg_to_rear_m", "centre of gravity to the rear axle, a", true},
                 {"cg_to_front_m", "centre of gravity to the front axle, b", true},
                 {"min_speed_mps", "floor on |Vx| in the slip angles (the Vx -> 0 guard)", true},
                 {"max_slip_rad", "bound on each slip angle (the guard's clamp; not in eq. 9); default pi/2, "
                                  "1e9 never binds (the clamp off)", true, std::numbers::pi / 2}},
      .input_fields = {{"front_traction_N", 1.0},
                       {"rear_traction_N", 1.0},
                       {"steer_deg", std::numbers::pi / 180.0},
                       {"cornering_N_per_rad", 1.0}},
      .has_closed_form = false,
      .build =
          [](const ModelConfig& c) -> std::unique_ptr<Model> {
        return std::make_unique<DynamicBicycle>(
            DynamicBicycleParams{c.params.at("mass_kg"), c.params.at("inertia_kgm2"),
                                 c.params.at("cg_to_rear_m"), c.params.at("cg_to_front_m"),
                                 c.params.at("min_speed_mps"), c.params.at("max_slip_rad")},
            c.inputs, c.step);
      },
  };
  return models;
}

}  // namespace rrtbench

#include <stdexcept>

#include "core/samplers/custom_joint_sampler.h"
#include "core/samplers/custom_sampler.h"
#include "core/samplers/goal_bias_sampler.h"
#include "core/samplers/sampler.h"
#include "core/samplers/uniform_sampler.h"

namespace rrtbench {

std::map<std::string, SamplerSpec> builtin_samplers() {
  std::map<std::string, SamplerSpec> samplers;
  samplers["uniform"] = {"uniform", "U-PDF: uniform over the state bounds",
                         [](const SamplerContext& c) -> std::unique_ptr<Sampler> {
                           return std::make_unique<UniformSampler>(*c.space);
                         }};
  samplers["goal-bias"] = {"goal-bias",
                           "GB-PDF: the goal with probability planner.goal_bias, else uniform",
                           [](const SamplerContext& c) -> std::unique_ptr<Sampler> {
                             return std::make_unique<GoalBiasSampler>(*c.space, c.goal,
                                                                      c.goal_bias);
                           }};
  samplers["custom"] = {
      "custom",
      "C-PDF: each coordinate independently from its histogram of the collected samples S "
      "(needs --distribution)",
      [](const SamplerContext& c) -> std::unique_ptr<Sampler> {
        if (c.distribution == nullptr)
          throw std::invalid_argument("sampler custom needs a distribution (--distribution FILE)");
        return std::make_unique<CustomSampler>(*c.space, *c.distribution, c.draw, c.uniform_mix);
      }};
  samplers["custom-joint"] = {
      "custom-joint",
      "C*-PDF: a cell of the joint histogram of the collected samples S (needs --distribution)",
      [](const SamplerContext& c) -> std::unique_ptr<Sampler> {
        if (c.distribution == nullptr)
          throw std::invalid_argument(
              "sampler custom-joint needs a distribution (--distribution FILE)");
        return std::make_unique<CustomJointSampler>(*c.space, *c.distribution, c.draw,
                                                    c.uniform_mix);
      }};
  return samplers;
}

}  // namespace rrtbench

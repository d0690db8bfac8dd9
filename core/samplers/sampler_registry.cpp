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
  return samplers;
}

}  // namespace rrtbench

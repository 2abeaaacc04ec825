#include "kdl_ik_options.hpp"

#include "manip/ik_solver.hpp"

namespace manip::kdl_ik {

IkOptions IkOptions::fromParams(PluginParams& params) {
  IkOptions options;
  options.timeout = params.number("timeout", options.timeout);
  params.requireRange("timeout", options.timeout, 1e-6, 10.0, " s",
                      "the restarts' time budget per call");
  options.max_solutions = params.integer("max_solutions", options.max_solutions);
  params.requireRange("max_solutions", options.max_solutions, 1, IkSolutions::kCapacity, "",
                      "an answer holds at most 16 solutions");
  options.max_attempts = params.integer("max_attempts", options.max_attempts);
  params.requireRange("max_attempts", options.max_attempts, 1, 1000000, "",
                      "solver runs per call, the seed's included");
  options.max_iterations = params.integer("max_iterations", options.max_iterations);
  params.requireRange("max_iterations", options.max_iterations, 1, 10000, "",
                      "Levenberg-Marquardt steps per run");
  const int seed = params.integer("seed", 1);
  params.requireRange("seed", seed, 0, 2147483647);
  options.seed = static_cast<std::uint64_t>(seed);
  return options;
}

}  // namespace manip::kdl_ik

// The kdl_ik plugin's parameters (docs/formats.md, "kdl_ik"), read and range-checked once.
#pragma once

#include <cstdint>

#include "manip/plugin_params.hpp"

namespace manip::kdl_ik {

struct IkOptions {
  // The defaults solve 99.8% of reachable six-axis poses from an unrelated seed at a median of
  // a few hundred microseconds (benchmarks/spatial_ik_bench.cpp): a KDL run is 10 to 20 steps
  // of a 6x6 SVD, and a second solution costs about as much again as the first.
  double timeout = 0.005;   // s per solvePose call, for the random restarts
  int max_solutions = 2;    // distinct answers after which the search stops
  int max_attempts = 200;   // LMA runs per call, the seed's included
  int max_iterations = 50;  // Levenberg-Marquardt steps per run
  std::uint64_t seed = 1;   // of the restarts' random generator: the same call, the same answer

  static IkOptions fromParams(PluginParams& params);
};

}  // namespace manip::kdl_ik

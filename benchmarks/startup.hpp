// Whole-process start-up, measured beside the planning figures: the `manip` tool that sits next
// to manip-bench, run as a user runs it, for `check-config` and for `plan` of one scene.
#pragma once

#include <filesystem>
#include <string>

namespace manip::bench {

struct StartupFigures {
  int runs = 0;
  double check_config_ms = 0.0;  // median wall time of `manip check-config CONFIG`
  double plan_ms = 0.0;          // median wall time of `manip plan SCENE --config CONFIG`
};

// Runs each command `runs` times, alternating, output discarded. Throws Error when the tool is
// missing or a command fails with bad input or a crash (a request that fails, exit 1, counts).
StartupFigures measureStartup(const std::filesystem::path& tool, const std::string& config,
                              const std::string& scene, int runs);

// "start-up (median of N whole processes): check-config X ms, plan SCENE Y ms"
std::string startupLine(const StartupFigures& figures, const std::string& scene_name);

}  // namespace manip::bench

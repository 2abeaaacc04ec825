// config/handeye_dynamixel.yaml pointed at a (virtual) bus, for the end-to-end tests.
#pragma once

#include <string>

#include "test_support.hpp"

namespace manip::test {

// Writes the shipped Dynamixel config into `dir` with `port` and the trajectory's times
// scaled by `time_scale` (the virtual servos move faster than real ones); returns its path.
// The reply timeout is 0.2 s instead of the real bus's 20 ms: on a loaded test machine (CI
// runs two tests at once on two cores) the virtual servos' thread may answer later than that,
// and a servo that never answers is still found out within a second.
inline std::string dynamixelConfig(const TempDir& dir, const std::string& port, double time_scale) {
  std::string config = readFile(sourceDir() / "config/handeye_dynamixel.yaml");
  config.replace(config.find("/dev/ttyUSB0"), 12,
                 port + "\n    time_scale: " + std::to_string(time_scale) + "\n    timeout: 0.2");
  config.replace(config.find("../robots"), 9, (sourceDir() / "robots").string());
  return dir.write("dynamixel.yaml", config);
}

}  // namespace manip::test

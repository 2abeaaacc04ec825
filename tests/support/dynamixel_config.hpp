// config/handeye_dynamixel.yaml pointed at a (virtual) bus, for the end-to-end tests.
#pragma once

#include <string>

#include "test_support.hpp"

namespace manip::test {

// Writes the shipped Dynamixel config into `dir` with `port` and the trajectory's times
// scaled by `time_scale` (the virtual servos move faster than real ones); returns its path.
inline std::string dynamixelConfig(const TempDir& dir, const std::string& port, double time_scale) {
  std::string config = readFile(sourceDir() / "config/handeye_dynamixel.yaml");
  config.replace(config.find("/dev/ttyUSB0"), 12,
                 port + "\n    time_scale: " + std::to_string(time_scale));
  config.replace(config.find("../robots"), 9, (sourceDir() / "robots").string());
  return dir.write("dynamixel.yaml", config);
}

}  // namespace manip::test

#include <iostream>

#include "tools.hpp"

namespace manip::vision_tools {

int calibrateCamera(const std::vector<std::string>&) {
  std::cerr << "manip calibrate-camera: not built yet\n";
  return 2;
}

}  // namespace manip::vision_tools

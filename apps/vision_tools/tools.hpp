// The commands of `manip-vision` (docs/formats.md#the-manip-command-line). Each takes the
// arguments after its name and returns the exit status: 0 done, 1 an image could not be read or
// used, 2 bad input (options, files). Errors go to stderr.
#pragma once

#include <string>
#include <vector>

namespace manip::vision_tools {

int readBoard(const std::vector<std::string>& args);
int calibrateCamera(const std::vector<std::string>& args);

}  // namespace manip::vision_tools

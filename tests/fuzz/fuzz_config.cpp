// libFuzzer: any bytes as a robot config load with every plugin it names (their parameters
// read and checked) or are refused with manip::Error; nothing else may escape or crash.
#include "fuzz_input.hpp"
#include "manip/robot.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    manip::Robot::load(manip::fuzz::writeInput(data, size, "robot.yaml"));
  } catch (const manip::Error&) {
  }
  return 0;
}

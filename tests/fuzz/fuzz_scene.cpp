// libFuzzer: any bytes as a scene file load or are refused with manip::Error (file:line and
// what is wrong); nothing else may escape, crash, hang or grow without bound.
#include "fuzz_input.hpp"
#include "manip/scene.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    manip::Scene::load(manip::fuzz::writeInput(data, size, "scene.yaml"));
  } catch (const manip::Error&) {
  }
  return 0;
}

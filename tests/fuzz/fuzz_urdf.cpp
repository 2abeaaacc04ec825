// libFuzzer: any bytes as the URDF of the urdf_arm plugin give an arm model or manip::Error
// (file:line, the joint or link); never a crash or a hang (the loop check runs before any walk).
#include "fuzz_input.hpp"
#include "manip/arm_model.hpp"
#include "manip/config.hpp"
#include "manip/plugin_loader.hpp"
#include "manip/plugin_params.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const manip::RobotDescription robot{manip::fuzz::writeInput(data, size, "arm.urdf"), "base",
                                      "gripper"};
  try {
    manip::PluginParams params(YAML::Load("{}"), "fuzz.yaml", "urdf_arm");
    manip::PluginContext context{params, &robot, nullptr, nullptr};
    static const manip::PluginLoader loader;
    loader.create<manip::ArmModel>("urdf_arm", context);
  } catch (const manip::Error&) {
  }
  return 0;
}

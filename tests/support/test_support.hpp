// Helpers shared by the tests: temporary folders, files, and the source/build locations.
#pragma once

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <stdexcept>
#include <string>

namespace manip::test {

inline std::filesystem::path sourceDir() { return MANIP_SOURCE_DIR; }
inline std::filesystem::path binaryDir() { return MANIP_BINARY_DIR; }

// The whole text of a file ("" when it cannot be read).
inline std::string readFile(const std::filesystem::path& file) {
  std::ifstream in(file);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// A fresh folder, removed with everything in it when the object goes.
class TempDir {
 public:
  TempDir() {
    std::random_device seed;
    path_ = std::filesystem::temp_directory_path() /
            ("manip-test-" + std::to_string(seed()) + "-" + std::to_string(seed()));
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  const std::filesystem::path& path() const { return path_; }
  std::string write(const std::string& name, const std::string& text) const {
    const auto file = path_ / name;
    std::filesystem::create_directories(file.parent_path());
    std::ofstream(file) << text;
    return file.string();
  }

 private:
  std::filesystem::path path_;
};

// Runs a shell command, returning its exit status and what it printed (stdout and stderr).
struct CommandResult {
  int status = -1;
  std::string output;
};
CommandResult runCommand(const std::string& command);

}  // namespace manip::test

#include "manip/arm_model.hpp"
#include "manip/config.hpp"
#include "manip/ik_solver.hpp"
#include "manip/plugin_loader.hpp"

namespace manip::test {

inline std::string handEyeUrdf() { return (sourceDir() / "robots/handeye/handeye.urdf").string(); }

// Creates one plugin the way a Robot would, with `yaml` as its own parameters.
template <typename Role>
std::unique_ptr<Role> makePlugin(const std::string& name, const std::string& yaml,
                                 const RobotDescription* robot = nullptr,
                                 const ArmModel* arm = nullptr, const IkSolver* ik = nullptr) {
  PluginParams params(YAML::Load(yaml), "test.yaml", name);
  PluginContext context{params, robot, arm, ik};
  return PluginLoader().create<Role>(name, context);
}

inline std::unique_ptr<ArmModel> loadArm(const std::string& urdf = handEyeUrdf(),
                                         const std::string& base = "base",
                                         const std::string& tool = "gripper",
                                         const std::string& yaml = "{}") {
  const RobotDescription robot{urdf, base, tool};
  return makePlugin<ArmModel>("urdf_arm", yaml, &robot);
}

}  // namespace manip::test

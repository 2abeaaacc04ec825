// The camera plugins through robot configs: sim_camera renders the simulator's table and the
// reader finds the pieces where the simulator has them; v4l2_camera (no camera on this machine)
// refuses a missing device, a device that is not a camera and a bad calibration file with
// file:line, at once rather than hanging.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <chrono>

#include "manip/grasper.hpp"
#include "manip/robot.hpp"
#include "manip/vision/board_reader.hpp"
#include "test_support.hpp"

namespace manip {
namespace {

using ::testing::HasSubstr;

std::string configWith(const test::TempDir& dir, const std::string& camera,
                       const std::string& actuator = "sim") {
  const std::string root = test::sourceDir().string();
  return dir.write("robot.yaml",
                   "robot:\n  urdf: " + root +
                       "/robots/handeye/handeye.urdf\n  base_link: base\n"
                       "  tool_link: gripper\nplugins:\n"
                       "  arm_model: { plugin: urdf_arm }\n"
                       "  ik_solver: { plugin: planar3_analytic_ik }\n"
                       "  collision_world: { plugin: sat2d_collision }\n"
                       "  planner: { plugin: rrt_connect }\n" +
                       (actuator.empty() ? "" : "  actuator: { plugin: " + actuator + " }\n") +
                       "  camera: " + camera + "\n");
}

std::string calibrationFile() {
  return (test::sourceDir() / "config/handeye_camera.yaml").string();
}

TEST(SimCamera, SeesThePiecesWhereTheSimulatorHasThem) {
  const auto robot = Robot::load((test::sourceDir() / "config/handeye_sim.yaml").string());
  ASSERT_NE(robot->camera(), nullptr);
  EXPECT_EQ(robot->pluginName("camera"), "sim_camera");
  Scene scene;
  scene.arm = JointVector::Zero(3);
  const std::vector<std::pair<std::string, PlanarPose>> placed = {
      {"blue0", {0.336, -0.230, 0}}, {"green1", {0.230, -0.230, 0}}, {"blue2", {0.200, 0.200, 0}}};
  for (const auto& [name, pose] : placed)
    scene.objects.push_back({{name, Shape::cylinder(0.0185, 0.030), pose, 0.0}, true});
  resetSimulation(*robot, scene);
  const vision::BoardReader reader(robot->camera()->calibration());
  const std::vector<ObjectState> truth = robot->actuator()->observer()->observeObjects();
  for (int frame = 0; frame < 3; ++frame) {  // each frame in its own light
    const vision::BoardReading reading = reader.read(robot->camera()->capture());
    ASSERT_TRUE(reading.ok) << reading.failure;
    EXPECT_EQ(reading.squares[0], vision::PieceColour::blue);
    EXPECT_EQ(reading.squares[4], vision::PieceColour::green);
    ASSERT_EQ(reading.pieces.size(), 3u);
    for (const ObjectState& object : truth) {
      double nearest = 1e9;
      for (const auto& piece : reading.pieces)
        nearest = std::min(nearest, std::hypot(piece.position.x() - object.pose.x,
                                               piece.position.y() - object.pose.y));
      EXPECT_LT(nearest, 0.005) << object.name;
    }
  }
}

// The renderer is a module beside the plugin, loaded at the first frame: a plugin copied
// without it loads and checks its config, and its first frame says which file is missing.
TEST(SimCamera, AMissingRendererIsReportedAtTheFirstFrame) {
  const test::TempDir dir;
  const std::filesystem::path copy =
      std::filesystem::path(dir.path()) / "libmanip_plugin_sim_camera.so";
  std::filesystem::copy_file(test::binaryDir() / "plugins_out/libmanip_plugin_sim_camera.so", copy);
  const auto robot = Robot::load(
      configWith(dir, "{ plugin: " + copy.string() + ", calibration: " + calibrationFile() + " }"));
  ASSERT_NE(robot->camera(), nullptr);
  try {
    robot->camera()->capture();
    ADD_FAILURE() << "captured without the renderer";
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("sim_camera cannot load its renderer"));
    EXPECT_THAT(e.what(), HasSubstr((std::filesystem::path(dir.path()) /
                                     "sim_camera/libmanip_sim_camera_frames.so")
                                        .string()));
  }
}

TEST(SimCamera, NeedsASimulatorAndACalibration) {
  const test::TempDir dir;
  try {
    Robot::load(
        configWith(dir, "{ plugin: sim_camera, calibration: " + calibrationFile() + " }", ""));
    ADD_FAILURE() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.what(), HasSubstr("actuator must observe the objects"));
  }
  try {
    Robot::load(configWith(dir, "{ plugin: sim_camera, blur: -1 }"));
    ADD_FAILURE() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.what(), HasSubstr("robot.yaml:11:"));
    EXPECT_THAT(e.what(), HasSubstr("calibration"));
  }
  try {
    Robot::load(configWith(
        dir, "{ plugin: sim_camera, calibration: " + calibrationFile() + ", nosie: 3 }"));
    ADD_FAILURE() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.what(), HasSubstr("unknown parameter 'nosie'"));
  }
}

TEST(V4l2Camera, AMissingDeviceIsAClearErrorAtOnce) {
  const test::TempDir dir;
  const auto start = std::chrono::steady_clock::now();
  try {
    Robot::load(configWith(dir, "{ plugin: v4l2_camera, device: /dev/video-none, calibration: " +
                                    calibrationFile() + " }"));
    ADD_FAILURE() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.what(), HasSubstr("robot.yaml:11:"));
    EXPECT_THAT(e.what(), HasSubstr("no camera at '/dev/video-none' (no such device)"));
  }
  try {  // a device that is there but is no camera
    Robot::load(configWith(
        dir, "{ plugin: v4l2_camera, device: /dev/null, calibration: " + calibrationFile() + " }"));
    ADD_FAILURE() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.what(), HasSubstr("'/dev/null' cannot be opened as a V4L2 camera"));
  }
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(20)) << "no hang";
}

TEST(V4l2Camera, ABadCalibrationFileSaysFileAndLine) {
  const test::TempDir dir;
  const std::string bad =
      dir.write("camera.yaml", test::readFile(calibrationFile()) + "lens: wide\n");
  try {
    Robot::load(
        configWith(dir, "{ plugin: v4l2_camera, device: /dev/null, calibration: " + bad + " }"));
    ADD_FAILURE() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.what(), HasSubstr(bad + ":23:"));
    EXPECT_THAT(e.what(), HasSubstr("lens"));
  }
  try {
    Robot::load(configWith(
        dir, "{ plugin: v4l2_camera, calibration: " + dir.path().string() + "/none.yaml }"));
    ADD_FAILURE() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.what(), HasSubstr("none.yaml"));
  }
}

}  // namespace
}  // namespace manip

// The `manip` command line: listing plugins and checking configs, with the exit statuses of
// spec/formats.md.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <fstream>

#include "test_support.hpp"

using ::testing::HasSubstr;
using ::testing::Not;

namespace manip {
namespace {

std::string manipTool() { return (test::binaryDir() / "bin" / "manip").string(); }

TEST(Cli, PluginsListsRoleNameVersionAndLibrary) {
  const auto result = test::runCommand(manipTool() + " plugins");
  EXPECT_EQ(result.status, 0) << result.output;
  EXPECT_THAT(result.output, HasSubstr("arm_model          test_arm               " +
                                       std::to_string(kPluginApiVersion)));
  EXPECT_THAT(result.output, HasSubstr("libmanip_plugin_test_arm.so"));
  EXPECT_THAT(result.output, HasSubstr("(not a plugin)"));
}

TEST(Cli, CheckConfigPrintsSummary) {
  test::TempDir dir;
  dir.write("robot.urdf", "<robot name='r'/>");
  const std::string config =
      dir.write("robot.yaml", R"(robot: { urdf: robot.urdf, base_link: b, tool_link: t }
plugins:
  arm_model: { plugin: test_arm }
  ik_solver: { plugin: test_ik }
  collision_world: { plugin: test_world }
  planner: { plugin: test_planner }
)");
  const auto result = test::runCommand(manipTool() + " check-config " + config);
  EXPECT_EQ(result.status, 0) << result.output;
  EXPECT_THAT(result.output, HasSubstr("ok"));
  EXPECT_THAT(result.output, HasSubstr("planner            test_planner"));
}

TEST(Cli, CheckConfigBadInputExitsTwoWithFileAndLine) {
  test::TempDir dir;
  const std::string config = dir.write("robot.yaml", "robot:\n  urdf: [\n");
  const auto result = test::runCommand(manipTool() + " check-config " + config);
  EXPECT_EQ(result.status, 2);
  EXPECT_THAT(result.output, HasSubstr(config + ":3:"));
}

TEST(Cli, UnknownCommandAndMissingArgumentsExitTwo) {
  EXPECT_EQ(test::runCommand(manipTool() + " frobnicate").status, 2);
  EXPECT_EQ(test::runCommand(manipTool() + " check-config").status, 2);
  EXPECT_EQ(test::runCommand(manipTool()).status, 2);
}

}  // namespace
}  // namespace manip

#include <nlohmann/json.hpp>

#include "manip/scene.hpp"
#include "path_check.hpp"

namespace manip {
namespace {

std::string config(const std::string& name) {
  return (test::sourceDir() / "config" / name).string();
}
std::string sampleScene() {
  return (test::sourceDir() / "config/scenes/move_to_centre.yaml").string();
}

TEST(Cli, ShippedConfigsCheckOut) {
  for (const std::string name : {"handeye_sim.yaml", "handeye_bullet_ompl.yaml"}) {
    const auto result = test::runCommand(manipTool() + " check-config " + config(name));
    EXPECT_EQ(result.status, 0) << result.output;
    EXPECT_THAT(result.output, HasSubstr("actuator           sim"));
  }
}

TEST(Cli, PlanJsonIsOneObjectWhosePathsPassTheRecheck) {
  const auto result = test::runCommand(manipTool() + " plan " + sampleScene() + " --config " +
                                       config("handeye_sim.yaml") + " --json 2>/dev/null");
  ASSERT_EQ(result.status, 0) << result.output;
  const auto json = nlohmann::json::parse(result.output);
  EXPECT_EQ(json["ok"], true);
  EXPECT_EQ(json["request"], "move_to");
  EXPECT_TRUE(json["error"].is_null());
  EXPECT_EQ(json["joint_names"], nlohmann::json({"shoulder", "elbow", "wrist"}));
  EXPECT_FALSE(json.contains("objects")) << "plan executes nothing";
  ASSERT_EQ(json["phases"].size(), 3u);
  // The paths as printed, re-checked in the unpadded scene at 10x the planner's resolution.
  const Scene scene = Scene::load(sampleScene());
  const auto arm = test::loadArm();
  const auto empty = test::makePlugin<CollisionWorld>("sat2d_collision", "{}", nullptr, arm.get());
  const std::vector<std::string> names = {"grasp", "deliver", "disengage"};
  const std::vector<PhaseKind> kinds = {PhaseKind::grasp, PhaseKind::deliver, PhaseKind::disengage};
  GraspResult printed;
  for (size_t p = 0; p < 3; ++p) {
    const auto& phase = json["phases"][p];
    EXPECT_EQ(phase["name"], names[p]);
    EXPECT_GE(phase["planning_time_s"].get<double>(), 0.0);
    Path path;
    for (const auto& point : phase["path"])
      path.push_back((JointVector(3) << point[0], point[1], point[2]).finished());
    printed.phases.push_back({kinds[p], phase.value("object", ""), path, 0.0, {}});
  }
  for (const std::string& problem :
       check::recheckResult(*arm, *empty, scene, *scene.request, printed, 0.0005))
    ADD_FAILURE() << problem;
}

TEST(Cli, RunReportsWhereObjectsEndedAndRecordsAReplay) {
  test::TempDir dir;
  const std::string replay = (dir.path() / "replay.json").string();
  const auto result =
      test::runCommand(manipTool() + " run " + sampleScene() + " --config " +
                       config("handeye_sim.yaml") + " --json --record " + replay + " 2>/dev/null");
  ASSERT_EQ(result.status, 0) << result.output;
  const auto json = nlohmann::json::parse(result.output);
  ASSERT_EQ(json["objects"].size(), 3u);
  EXPECT_EQ(json["objects"][0]["name"], "blue1");
  EXPECT_NEAR(json["objects"][0]["position"][0].get<double>(), 0.230, 0.010);
  EXPECT_NEAR(json["objects"][0]["position"][1].get<double>(), -0.230, 0.010);
  std::ifstream in(replay);
  const auto recorded = nlohmann::json::parse(in);
  EXPECT_EQ(recorded["format"], "manip-replay-1");
  ASSERT_GT(recorded["frames"].size(), 30u);
  EXPECT_EQ(recorded["frames"].back()["links"].size(), 4u);
  EXPECT_EQ(recorded["events"].back()["ok"], true);
}

// The libraries a command maps, as the dynamic linker reports them (LD_DEBUG=files).
std::string librariesLoadedBy(const std::string& command) {
  return test::runCommand("LD_DEBUG=files " + command + " 2>&1 >/dev/null | grep 'file='").output;
}

TEST(Cli, PlanningLoadsNeitherTheActuatorNorTheCameraAndRunLoadsBoth) {
  const std::string args = sampleScene() + " --config " + config("handeye_sim.yaml");
  const std::string planned = librariesLoadedBy(manipTool() + " plan " + args);
  EXPECT_THAT(planned, HasSubstr("libmanip_plugin_rrt_connect.so"));
  EXPECT_THAT(planned, HasSubstr("libmanip_plugin_cbracket.so"));
  EXPECT_THAT(planned, Not(HasSubstr("libmanip_plugin_sim.so")));
  EXPECT_THAT(planned, Not(HasSubstr("libmanip_plugin_sim_camera.so")));
  EXPECT_THAT(planned, Not(HasSubstr("libopencv_core")));
  const std::string ran = librariesLoadedBy(manipTool() + " run " + args);
  EXPECT_THAT(ran, HasSubstr("libmanip_plugin_sim.so"));
  EXPECT_THAT(ran, HasSubstr("libmanip_plugin_sim_camera.so"));
  const std::string checked =
      librariesLoadedBy(manipTool() + " check-config " + config("handeye_sim.yaml"));
  EXPECT_THAT(checked, HasSubstr("libmanip_plugin_sim_camera.so"));
  // The camera's renderer, and OpenCV with it, come with the first frame, not with the config.
  EXPECT_THAT(checked, Not(HasSubstr("libmanip_sim_camera_frames.so")));
  EXPECT_THAT(checked, Not(HasSubstr("libopencv_core")));
}

TEST(Cli, ExitStatusOneForAFailedRequestTwoForBadInput) {
  test::TempDir dir;
  const std::string taken = dir.write("taken.yaml", R"(objects:
  - { name: a, shape: cylinder, radius: 0.0185, height: 0.03, position: [0.2, 0.2] }
  - { name: b, shape: cylinder, radius: 0.0185, height: 0.03, position: [0.23, -0.23] }
request: { type: move_to, object: a, target: [0.23, -0.23] }
)");
  auto result = test::runCommand(manipTool() + " plan " + taken + " --config " +
                                 config("handeye_sim.yaml") + " --json 2>/dev/null");
  EXPECT_EQ(result.status, 1);
  const auto json = nlohmann::json::parse(result.output);
  EXPECT_EQ(json["error"], "no_deliver_state");
  EXPECT_EQ(json["ok"], false);
  const std::string broken =
      dir.write("broken.yaml", "objects:\n  - { name: a, shape: cone, position: [0, 0] }\n");
  result =
      test::runCommand(manipTool() + " plan " + broken + " --config " + config("handeye_sim.yaml"));
  EXPECT_EQ(result.status, 2);
  EXPECT_THAT(result.output, HasSubstr(broken + ":2:"));
  EXPECT_THAT(result.output, HasSubstr("unknown shape 'cone'"));
  result = test::runCommand(manipTool() + " plan " + taken);
  EXPECT_EQ(result.status, 2);
  EXPECT_THAT(result.output, HasSubstr("needs a scene file and --config CFG"));
}

TEST(Cli, CheckConfigOfALoopingUrdfExitsTwoAtTheJoint) {
  // The issue's case: the wrist joint's parent set to its own child made check-config hang.
  std::string urdf = test::readFile(test::handEyeUrdf());
  const std::string parent = "<parent link=\"forearm\"/>\n    <child link=\"hand\"/>";
  ASSERT_NE(urdf.find(parent), std::string::npos);
  urdf.replace(urdf.find(parent), parent.find('\n'), "<parent link=\"hand\"/>");
  test::TempDir dir;
  const std::string file = dir.write("loop.urdf", urdf);
  std::string yaml = test::readFile(config("handeye_sim.yaml"));
  yaml.replace(yaml.find("../robots/handeye/handeye.urdf"), 30, "loop.urdf");
  const std::string robot = dir.write("loop.yaml", yaml);
  // timeout: a regression fails here instead of hanging the test run.
  const auto result = test::runCommand("timeout 20 " + manipTool() + " check-config " + robot);
  EXPECT_EQ(result.status, 2) << result.output;
  EXPECT_THAT(result.output, HasSubstr(file + ":61: joint 'wrist' makes a loop: link 'hand' is "
                                              "its own ancestor (hand -> hand)"));
}

}  // namespace
}  // namespace manip

// The `manip` command line: listing plugins and checking configs, with the exit statuses of
// spec/formats.md.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "test_support.hpp"

using ::testing::HasSubstr;

namespace manip {
namespace {

std::string manipTool() { return (test::binaryDir() / "bin" / "manip").string(); }

TEST(Cli, PluginsListsRoleNameVersionAndLibrary) {
  const auto result = test::runCommand(manipTool() + " plugins");
  EXPECT_EQ(result.status, 0) << result.output;
  EXPECT_THAT(result.output, HasSubstr("arm_model          test_arm               1"));
  EXPECT_THAT(result.output, HasSubstr("libmanip_plugin_test_arm.so"));
  EXPECT_THAT(result.output, HasSubstr("(not a plugin)"));
}

TEST(Cli, CheckConfigPrintsSummary) {
  test::TempDir dir;
  dir.write("robot.urdf", "<robot name='r'/>");
  const std::string config = dir.write("robot.yaml", R"(robot: { urdf: robot.urdf, base_link: b, tool_link: t }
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

// Hostile but ordinary input to the programs, one test per kind: each ends with a clear
// message and the documented exit status, never a crash, a hang or a lost result.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "test_support.hpp"

using ::testing::HasSubstr;

namespace manip {
namespace {

std::string manipTool() { return (test::binaryDir() / "bin" / "manip").string(); }
std::string simConfig() { return (test::sourceDir() / "config/handeye_sim.yaml").string(); }
std::string sampleScene() {
  return (test::sourceDir() / "config/scenes/move_to_centre.yaml").string();
}
// The sim config with its URDF by absolute path, to be written anywhere.
std::string movableSimConfig() {
  std::string text = test::readFile(simConfig());
  const std::string relative = "../robots/handeye/handeye.urdf";
  text.replace(text.find(relative), relative.size(), test::handEyeUrdf());
  const std::string calibration = "calibration: handeye_camera.yaml";
  if (const auto at = text.find(calibration); at != std::string::npos)
    text.replace(at, calibration.size(),
                 "calibration: " + (test::sourceDir() / "config/handeye_camera.yaml").string());
  return text;
}
std::string plan(const std::string& scene, const std::string& tail = "") {
  return manipTool() + " plan " + scene + " --config " + simConfig() + " " + tail;
}

// The JSON a script reads from stdout (stderr dropped), parsed, or a failure.
nlohmann::json stdoutJson(const std::string& command, int expected_status) {
  const auto result = test::runCommand(command + " 2>/dev/null");
  EXPECT_EQ(result.status, expected_status) << command << "\n" << result.output;
  try {
    return nlohmann::json::parse(result.output);
  } catch (const nlohmann::json::exception& e) {
    ADD_FAILURE() << "stdout is not one JSON document: " << e.what() << "\n" << result.output;
    return {};
  }
}

TEST(HostileInput, ANameThatIsNotUtf8IsRefusedWhereItIs) {
  test::TempDir dir;
  std::string text = test::readFile(sampleScene());
  text.replace(text.find("blue2"), 5, "caf\xe9");
  const std::string scene = dir.write("latin1.yaml", text);
  const auto json = stdoutJson(plan(scene, "--json"), 2);
  EXPECT_EQ(json.value("error", ""), "invalid_input");
  EXPECT_THAT(json.value("message", ""), HasSubstr(scene + ":6:"));
  EXPECT_THAT(json.value("message", ""), HasSubstr("not valid UTF-8 (byte 0xE9)"));
}

TEST(HostileInput, ABadSceneWithJsonStillPrintsTheResultsShape) {
  test::TempDir dir;
  const std::string scene = dir.write("bad.yaml", "objects:\n  - { name: a, shape: cone }\n");
  const auto json = stdoutJson(plan(scene, "--json"), 2);
  EXPECT_EQ(json.value("ok", true), false);
  EXPECT_EQ(json.value("error", ""), "invalid_input");
  EXPECT_THAT(json.value("message", ""), HasSubstr(scene + ":2:"));
  EXPECT_TRUE(json.contains("phases"));
}

TEST(HostileInput, AWriteToStdoutThatFailsIsAnError) {
  auto result = test::runCommand(plan(sampleScene(), "--json > /dev/full"));
  EXPECT_EQ(result.status, 3);
  EXPECT_THAT(result.output, HasSubstr("cannot write to standard output"));
  result = test::runCommand(plan(sampleScene(), "--json >&-"));
  EXPECT_EQ(result.status, 3);
  EXPECT_THAT(result.output, HasSubstr("cannot write to standard output"));
}

TEST(HostileInput, AReplayThatCannotBeWrittenIsRefusedBeforeAnythingMoves) {
  const std::string run = manipTool() + " run " + sampleScene() + " --config " + simConfig();
  const auto json = stdoutJson(run + " --json --record /proc/no-such-dir/x.json", 2);
  EXPECT_EQ(json.value("error", ""), "invalid_input");
  EXPECT_THAT(json.value("message", ""), HasSubstr("cannot write /proc/no-such-dir/x.json"));
  EXPECT_TRUE(json["phases"].empty()) << "nothing planned, nothing moved";
  const auto game = test::runCommand((test::binaryDir() / "bin/tictactoe").string() + " --config " +
                                     simConfig() + " --record /proc/no-such-dir/x.json");
  EXPECT_EQ(game.status, 2);
  EXPECT_THAT(game.output, HasSubstr("cannot write /proc/no-such-dir/x.json"));
  EXPECT_THAT(game.output, ::testing::Not(HasSubstr("game 1 of 1"))) << "refused before playing";
}

// The simulator kept at the wall clock's pace, so that a signal arrives mid-motion.
TEST(HostileInput, CtrlCOrSigtermDuringARunStopsItAndPrintsTheWholeResult) {
  test::TempDir dir;
  std::string text = movableSimConfig();
  const std::string sim = "{ plugin: sim }";
  ASSERT_NE(text.find(sim), std::string::npos);
  text.replace(text.find(sim), sim.size(), "{ plugin: sim, real_time_factor: 1.0 }");
  const std::string config = dir.write("paced.yaml", text);
  for (const auto& [signal, status] : {std::pair{"INT", 130}, std::pair{"TERM", 143}}) {
    const std::string out = (dir.path() / (std::string(signal) + ".json")).string();
    const auto result = test::runCommand(
        manipTool() + " run " + sampleScene() + " --config " + config + " --json > " + out +
        " 2>/dev/null & pid=$!; sleep 1.5; kill -" + signal + " $pid; wait $pid; echo status=$?");
    EXPECT_THAT(result.output, HasSubstr("status=" + std::to_string(status))) << signal;
    std::ifstream in(out);
    nlohmann::json json;
    ASSERT_NO_THROW(json = nlohmann::json::parse(in)) << "the result was cut off by SIG" << signal;
    EXPECT_EQ(json.value("error", ""), "interrupted");
    EXPECT_EQ(json.value("failed_step", ""), "execute");
    ASSERT_TRUE(json.contains("fault"));
    EXPECT_EQ(json["fault"]["joint_state"].size(), 3u) << "where the arm stopped";
    EXPECT_FALSE(json["objects"].empty()) << "what the stop left on the table";
  }
}

TEST(HostileInput, HelpOfACommandIsNotAnError) {
  for (const char* command : {"plan", "run", "check-config", "plugins"}) {
    const auto result = test::runCommand(manipTool() + " " + command + " --help");
    EXPECT_EQ(result.status, 0) << command;
    EXPECT_THAT(result.output, HasSubstr("usage: manip")) << command;
  }
}

// A config naming a plugin by a path that is no plugin library, and config and scene files
// that are no files.
TEST(HostileInput, WhatTheLoaderIsGivenIsNamedForWhatItIs) {
  test::TempDir dir;
  const std::string base = movableSimConfig();
  const auto withPlanner = [&](const std::string& path) {
    std::string text = base;
    const std::string line = "plugin: rrt_connect";
    text.replace(text.find(line), line.size(), "plugin: " + path);
    return test::runCommand(manipTool() + " check-config " + dir.write("robot.yaml", text));
  };
  auto result = withPlanner("/etc/passwd");
  EXPECT_EQ(result.status, 2);
  EXPECT_THAT(result.output, HasSubstr("/etc/passwd is not a shared library: not an ELF file"));
  result = withPlanner("/dev/zero.so");
  EXPECT_EQ(result.status, 2);
  EXPECT_THAT(result.output, HasSubstr("plugin library not found: /dev/zero.so"));
  result = withPlanner("/dev/zero");
  EXPECT_EQ(result.status, 2);
  EXPECT_THAT(result.output, HasSubstr("/dev/zero is not a plugin library: it is not a file"));
  result = withPlanner("/tmp/");
  EXPECT_EQ(result.status, 2);
  EXPECT_THAT(result.output, HasSubstr("is not a plugin library: it is a folder"));

  result = test::runCommand(manipTool() + " check-config /dev/null");
  EXPECT_EQ(result.status, 2);
  EXPECT_THAT(result.output, HasSubstr("/dev/null: is a character device, not a file"));
  result = test::runCommand(plan(dir.path().string()));
  EXPECT_EQ(result.status, 2);
  EXPECT_THAT(result.output, HasSubstr(dir.path().string() + ": is a directory, not a file"));
}

TEST(HostileInput, APluginPathThatIsNoFolderIsAnErrorAtItsLine) {
  test::TempDir dir;
  const std::string file_not_folder = dir.write("not_a_folder", "x");
  std::filesystem::create_symlink("loop", dir.path() / "loop");
  for (const std::string& entry : {file_not_folder, (dir.path() / "loop").string()}) {
    std::string text = movableSimConfig();
    text.replace(text.find("plugins:"), 8, "plugin_paths: [" + entry + "]\nplugins:");
    const auto result =
        test::runCommand(manipTool() + " check-config " + dir.write("paths.yaml", text));
    EXPECT_EQ(result.status, 2) << entry;
    EXPECT_THAT(result.output, HasSubstr("plugin_paths entry '" + entry + "'"));
    EXPECT_THAT(result.output, HasSubstr("is not a folder"));
  }
}

TEST(HostileInput, ASecondYamlDocumentIsRefusedNotIgnored) {
  test::TempDir dir;
  const std::string scene =
      dir.write("two.yaml", test::readFile(sampleScene()) + "---\nobjects: []\n");
  const auto result = test::runCommand(plan(scene));
  EXPECT_EQ(result.status, 2);
  EXPECT_THAT(result.output, HasSubstr("a second YAML document"));
}

TEST(HostileInput, ARestStateBeyondTheLimitsIsAnInvalidRequestBeforePlanning) {
  test::TempDir dir;
  std::string text = test::readFile(sampleScene());
  const std::string rest = "rest_state: [0.0, 0.0, 0.0]";
  text.replace(text.find(rest), rest.size(), "rest_state: [0.0, 9.0, 0.0]");
  const auto json = stdoutJson(plan(dir.write("rest.yaml", text), "--json"), 1);
  EXPECT_EQ(json.value("error", ""), "invalid_request");
  EXPECT_THAT(json.value("message", ""), HasSubstr("rest_state: joint 'elbow' = 9.0"));
  EXPECT_TRUE(json["phases"].empty()) << "refused before any planning";
}

TEST(HostileInput, ANegativeSeedIsRefusedNotWrapped) {
  const auto result = test::runCommand((test::binaryDir() / "bin/tictactoe").string() +
                                       " --config " + simConfig() + " --seed -1");
  EXPECT_EQ(result.status, 2);
  EXPECT_THAT(result.output, HasSubstr("--seed must be from 0 to 4294967295 (got -1)"));
}

// A library cut short in a searched folder (an interrupted copy) costs nothing to a config
// that does not name it; `manip plugins` lists it as not a plugin.
TEST(HostileInput, ADamagedLibraryInAPluginFolderIsHarmlessUntilNamed) {
  test::TempDir dir;
  const std::string whole =
      test::readFile((test::binaryDir() / "plugins_out/libmanip_plugin_sim.so").string());
  dir.write("libmanip_plugin_cut.so", whole.substr(0, whole.size() / 3));
  const std::string env = "MANIP_PLUGIN_PATH=" + dir.path().string() + " ";
  auto result = test::runCommand(env + manipTool() + " check-config " + simConfig());
  EXPECT_EQ(result.status, 0) << result.output;
  result = test::runCommand(env + manipTool() + " plugins");
  EXPECT_EQ(result.status, 0) << result.output;
  EXPECT_THAT(result.output,
              HasSubstr("(not a plugin)     " + dir.path().string() + "/libmanip_plugin_cut.so"));
}

}  // namespace
}  // namespace manip

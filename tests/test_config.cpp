// The robot config: a good one loads; each malformed one gives its own message and line.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "manip/grasper.hpp"
#include "manip/robot.hpp"
#include "test_support.hpp"

using ::testing::HasSubstr;

namespace manip {
namespace {

const char* kGood = R"(robot:
  urdf: robot.urdf
  base_link: base
  tool_link: tool
plugins:
  arm_model: { plugin: test_arm, length: 2.5 }
  ik_solver: { plugin: test_ik }
  collision_world: { plugin: test_world }
  planner: { plugin: test_planner }
)";

struct ConfigTest : ::testing::Test {
  test::TempDir dir;
  void SetUp() override { dir.write("robot.urdf", "<robot name='r'/>"); }
  // Loads `text` as a config, expecting an error containing `message` at `line`.
  void expectError(const std::string& text, int line, const std::string& message) {
    const std::string file = dir.write("robot.yaml", text);
    try {
      Robot::load(file);
      ADD_FAILURE() << "expected an error for:\n" << text;
    } catch (const ConfigError& e) {
      EXPECT_EQ(e.line(), line) << e.what();
      EXPECT_THAT(e.what(), HasSubstr(message));
      // Line 0 is the whole file: "file: message", with no position.
      EXPECT_THAT(e.what(),
                  HasSubstr(line > 0 ? file + ":" + std::to_string(line) + ":" : file + ": "));
    }
  }
  std::string replaced(const std::string& from, const std::string& to) {
    std::string text = kGood;
    const auto at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return text.replace(at, from.size(), to);
  }
};

TEST_F(ConfigTest, GoodConfigLoadsEveryRoleInOrder) {
  const auto robot = Robot::load(dir.write("robot.yaml", kGood));
  EXPECT_EQ(robot->arm().dof(), 1);
  EXPECT_EQ(robot->pluginName("planner"), "test_planner");
  EXPECT_EQ(robot->constraint(), nullptr);
  EXPECT_EQ(robot->actuator(), nullptr);
  EXPECT_EQ(robot->config().robot.urdf, (dir.path() / "robot.urdf").string());
}

TEST_F(ConfigTest, GrasperSectionSetsTheGraspersOptions) {
  const auto robot = Robot::load(dir.write(
      "robot.yaml", std::string(kGood) + "grasper:\n  padding: 0.004\n  max_replans: 0\n"
                                         "  planning: { step_size: 0.05, smooth: false }\n"
                                         "  relocation: { max_blockers: 1, spot_distances: [0.2], "
                                         "direct_share: 0.5 }\n"));
  const Grasper grasper(*robot);
  const GrasperOptions& o = grasper.options();
  EXPECT_DOUBLE_EQ(o.padding, 0.004);
  EXPECT_EQ(o.max_replans, 0);
  EXPECT_DOUBLE_EQ(o.planning.step_size, 0.05);
  EXPECT_FALSE(o.planning.smooth);
  EXPECT_EQ(o.relocation.max_blockers, 1);
  EXPECT_EQ(o.relocation.spot_distances, std::vector<double>{0.2});
  EXPECT_DOUBLE_EQ(o.relocation.direct_share, 0.5);
  // What the section does not name keeps its default.
  const GrasperOptions defaults;
  EXPECT_DOUBLE_EQ(o.placement_tolerance, defaults.placement_tolerance);
  EXPECT_EQ(o.relocation.max_spots, defaults.relocation.max_spots);
  // Without the section, the defaults.
  const auto plain = Robot::load(dir.write("plain.yaml", kGood));
  EXPECT_DOUBLE_EQ(Grasper(*plain).options().padding, defaults.padding);
}

TEST_F(ConfigTest, GrasperSectionErrorsPointAtTheKey) {
  const std::string good = kGood;
  expectError(good + "grasper:\n  paddin: 0.004\n", 11, "paddin");
  expectError(good + "grasper:\n  padding: -1\n", 11, "'padding' must not be negative");
  expectError(good + "grasper:\n  relocation:\n    direct_share: 2\n", 12,
              "'direct_share' is a share of the time");
  // The set-down's options and the nudge's (within half the placement tolerance, a restore's
  // margin), each at the line of its own key.
  for (const auto& [line, why] : std::vector<std::pair<std::string, std::string>>{
           {"max_staging_spots: -1", "'max_staging_spots' must not be negative"},
           {"staging_distances: [0.1, 0]", "every staging distance must be positive"},
           {"staging_directions: 0", "'staging_directions' must be at least 1"},
           {"staging_distances: near", "staging_distances"},
           {"max_nudges: -1", "'max_nudges' must not be negative"},
           {"nudge_distance: 0", "'nudge_distance' must be above 0 and at most half of"},
           {"nudge_distance: 0.006", "'nudge_distance' must be above 0 and at most half of"}})
    expectError(good + "grasper:\n  relocation:\n    " + line + "\n", 12, why);
  expectError(good +
                  "grasper:\n  placement_tolerance: 0.004\n  relocation:\n"
                  "    nudge_distance: 0.003\n",
              13, "at most half of placement_tolerance (0.002");
  expectError(good + "grasper:\n  planning: { step_siz: 1 }\n", 11, "step_siz");
  expectError(good + "grasper: 3\n", 10, "'grasper' must be a mapping");
}

TEST_F(ConfigTest, RelativePathsResolveAgainstTheConfigFolder) {
  dir.write("sub/deeper/robot.urdf", "<robot name='r'/>");
  const std::string file =
      dir.write("sub/robot.yaml", replaced("urdf: robot.urdf", "urdf: deeper/robot.urdf"));
  const auto robot = Robot::load(file);
  EXPECT_EQ(robot->config().robot.urdf, (dir.path() / "sub/deeper/robot.urdf").string());
}

TEST_F(ConfigTest, MissingFile) {
  try {
    Robot::load((dir.path() / "nope.yaml").string());
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.what(), HasSubstr("nope.yaml: no such file"));
  }
}

TEST_F(ConfigTest, EmptyFile) { expectError("", 1, "the config file is empty"); }
TEST_F(ConfigTest, BadYaml) { expectError("robot:\n  urdf: [unclosed\n", 3, "invalid YAML"); }
TEST_F(ConfigTest, TopLevelNotAMapping) {
  expectError("- a\n- b\n", 1, "the config file must be a mapping");
}
TEST_F(ConfigTest, UnknownTopLevelKey) {
  expectError(std::string(kGood) + "plugin_path: []\n", 10,
              "unknown key 'plugin_path' in the config file");
}
TEST_F(ConfigTest, DuplicateKey) {
  expectError(replaced("  tool_link: tool\n", "  tool_link: tool\n  base_link: other\n"), 5,
              "duplicate key 'base_link'");
}
TEST_F(ConfigTest, MissingRobotSection) {
  expectError("plugins:\n  arm_model: { plugin: test_arm }\n", 1,
              "missing required section 'robot'");
}
TEST_F(ConfigTest, UnknownKeyInRobot) {
  expectError(replaced("  tool_link: tool\n", "  tool_link: tool\n  tool_frame: x\n"), 5,
              "unknown key 'tool_frame' in 'robot'");
}
TEST_F(ConfigTest, MissingToolLink) {
  expectError(replaced("  tool_link: tool\n", ""), 2, "missing required key 'tool_link'");
}
TEST_F(ConfigTest, UrdfWrongType) {
  expectError(replaced("urdf: robot.urdf", "urdf: [a, b]"), 2, "'urdf' must be a non-empty string");
}
TEST_F(ConfigTest, UrdfFileMissing) {
  expectError(replaced("urdf: robot.urdf", "urdf: missing.urdf"), 2, "robot description not found");
}
TEST_F(ConfigTest, MissingRole) {
  expectError(replaced("  planner: { plugin: test_planner }\n", ""), 6,
              "missing required role 'planner'");
}
TEST_F(ConfigTest, UnknownRole) {
  expectError(std::string(kGood) + "  gripper: { plugin: x }\n", 10,
              "unknown key 'gripper' in 'plugins'");
}
TEST_F(ConfigTest, RoleEntryNotAMapping) {
  expectError(replaced("{ plugin: test_ik }", "test_ik"), 7, "plugins.ik_solver must be a mapping");
}
TEST_F(ConfigTest, RoleWithoutPluginKey) {
  expectError(replaced("{ plugin: test_ik }", "{ name: test_ik }"), 7,
              "missing required key 'plugin'");
}
TEST_F(ConfigTest, UnknownPluginName) {
  expectError(replaced("plugin: test_planner", "plugin: rrt_conect"), 9,
              "no planner plugin named 'rrt_conect'");
}
TEST_F(ConfigTest, PluginOfWrongRole) {
  expectError(replaced("plugin: test_planner", "plugin: test_world"), 9,
              "has role 'collision_world', not 'planner'");
}
TEST_F(ConfigTest, UnknownPluginParameter) {
  expectError(replaced("length: 2.5", "lenght: 2.5"), 6,
              "arm_model 'test_arm': unknown parameter 'lenght'");
}
TEST_F(ConfigTest, PluginParameterWrongType) {
  expectError(replaced("length: 2.5", "length: long"), 6, "'length' must be a number");
}
TEST_F(ConfigTest, PluginRejectsParameterValue) {
  expectError(replaced("length: 2.5", "length: -1"), 6, "'length' must be positive");
}
TEST_F(ConfigTest, PluginConstructorFails) {
  expectError(replaced("{ plugin: test_planner }", "{ plugin: test_planner, fail: true }"), 9,
              "test_planner was asked to fail");
}
// A program may put an entry of its own into a loaded config (manip-bench does, from its
// command line): the plugin is created from it, and messages name where the entry came from.
TEST_F(ConfigTest, ARoleEntryFromElsewhereNamesItsSource) {
  const RobotConfig loaded = RobotConfig::load(dir.write("robot.yaml", kGood));
  const std::string source = "--planners 'test_planner{fial: true}'";
  auto withPlanner = [&](const std::string& text) {
    RobotConfig config = loaded;
    YAML::Node node = loadYamlText(text, source);
    node["plugin"] = "test_planner";
    config.roles["planner"] = RoleEntry{"test_planner", node, source};
    return config;
  };
  EXPECT_EQ(Robot::create(withPlanner("{fail: false}"))->pluginName("planner"), "test_planner");
  try {
    Robot::create(withPlanner("            {fial: true}"));  // where it stands in the item
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.what(),
                HasSubstr(source + ":1:14: planner 'test_planner': unknown parameter 'fial'"));
  }
  try {
    loadYamlText("{fail: [true}", source);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.what(), HasSubstr(source + ":1:13: invalid YAML"));
  }
}
TEST_F(ConfigTest, PluginPathsWrongType) {
  expectError(replaced("plugins:\n", "plugin_paths: 3\nplugins:\n"), 5,
              "'plugin_paths' must be a list");
}

// loadYamlFile checks every file before anything walks it: a recursive alias in a plugin's
// parameters would otherwise reach the plugin as a node that contains itself.
TEST_F(ConfigTest, RecursiveAliasInPluginParameters) {
  expectError(replaced("length: 2.5", "length: 2.5, shape: &s [1, [2, *s]]"), 6,
              "6:65: alias '*s' is inside the node it refers to (anchor '&s' at line 6, column "
              "54): recursive aliases are not allowed");
}
TEST_F(ConfigTest, RecursiveAliasOfASection) {
  std::string text = replaced("robot:\n", "robot: &robot\n");
  text.replace(text.find("  tool_link: tool\n"), 17, "  tool_link: tool\n  again: *robot\n");
  expectError(text, 5, "5:10: alias '*robot' is inside the node it refers to");
}
TEST_F(ConfigTest, DeepNestingInPluginParameters) {
  expectError(replaced("length: 2.5",
                       "length: 2.5, extra: " + std::string(100, '[') + std::string(100, ']')),
              6, "mappings and lists are nested more than 64 levels deep");
}
TEST_F(ConfigTest, AliasesThatAreNotRecursiveStillLoad) {
  std::string text = replaced("base_link: base", "base_link: &link base");
  text.replace(text.find("tool_link: tool"), 15, "tool_link: *link");
  text.replace(text.find("plugins:"), 8, "plugin_paths: [&here ., *here]\nplugins:");
  const auto robot = Robot::load(dir.write("robot.yaml", text));
  EXPECT_EQ(robot->config().robot.tool_link, "base");
  ASSERT_EQ(robot->config().plugin_paths.size(), 2u);
  EXPECT_EQ(robot->config().plugin_paths[1], robot->config().plugin_paths[0]);
}
TEST_F(ConfigTest, FileOverTheSizeLimitIsNotRead) {
  expectError(std::string(kGood) + "#" + std::string(16u << 20, ' ') + "\n", 0,
              "file is too large (more than 16 MiB, the limit for a YAML input)");
}

}  // namespace
}  // namespace manip

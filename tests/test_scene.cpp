// Scene files: a good one loads; each malformed one says what is wrong and where.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "manip/scene.hpp"
#include "test_support.hpp"

using ::testing::HasSubstr;

namespace manip {
namespace {

const char* kGood = R"(arm: [0.0, 0.1, -0.1]
objects:
  - name: blue1
    shape: cylinder
    radius: 0.0185
    height: 0.030
    position: [0.200, 0.200]
  - { name: wall, shape: box, size: [0.04, 0.2, 0.05], position: [0.0, -0.3], yaw: 0.3, movable: false }
  - { name: ball, shape: sphere, radius: 0.01, position: [-0.2, 0.1] }
request:
  type: move_to
  object: blue1
  target: [0.230, -0.230]
  rest: settle
  rest_state: [0.0, 0.0, 0.0]
  seed: 7
  time_limit: 2.5
)";

struct SceneTest : ::testing::Test {
  test::TempDir dir;
  void expectError(const std::string& text, int line, const std::string& message) {
    const std::string file = dir.write("scene.yaml", text);
    try {
      Scene::load(file);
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

TEST_F(SceneTest, GoodSceneLoads) {
  const Scene scene = Scene::load(dir.write("scene.yaml", kGood));
  ASSERT_EQ(scene.objects.size(), 3u);
  EXPECT_EQ(scene.objects[0].spec.shape.kind, Shape::Kind::cylinder);
  EXPECT_DOUBLE_EQ(scene.objects[1].spec.pose.heading, 0.3);
  EXPECT_FALSE(scene.objects[1].movable);
  ASSERT_TRUE(scene.request.has_value());
  EXPECT_EQ(scene.request->type, RequestType::move_to);
  EXPECT_EQ(scene.request->seed, 7u);
  EXPECT_DOUBLE_EQ(scene.request->target->y(), -0.23);
  EXPECT_DOUBLE_EQ((*scene.arm)[1], 0.1);
}

// A hundred thousand objects load (each is checked against its neighbours only, not against
// every object before it: this took hours), and an overlap among them is still found.
TEST_F(SceneTest, AHundredThousandObjectsLoadAndOverlapsAreStillFound) {
  std::string text = "objects:\n";
  for (int i = 0; i < 100000; ++i)
    text += "  - { name: o" + std::to_string(i) +
            ", shape: cylinder, radius: 0.001, height: 0.02, position: [" +
            std::to_string(-0.5 - (i / 625) * 0.0025) + ", " +
            std::to_string(-0.78 + (i % 625) * 0.0025) + "] }\n";
  const Scene scene = Scene::load(dir.write("many.yaml", text));
  EXPECT_EQ(scene.objects.size(), 100000u);
  text +=
      "  - { name: late, shape: cylinder, radius: 0.002, height: 0.02, position: [-0.6, 0.1] }\n";
  expectError(text, 100002, "object 'late' overlaps object 'o");
}

TEST_F(SceneTest, Empty) { expectError("", 1, "the scene file is empty"); }
TEST_F(SceneTest, BadYaml) {
  expectError("objects:\n  - { name: a, shape: [\n", 3, "invalid YAML");
}
TEST_F(SceneTest, UnknownTopLevelKey) {
  expectError(std::string(kGood) + "obstacles: []\n", 18,
              "unknown key 'obstacles' in the scene file");
}
TEST_F(SceneTest, UnknownShape) {
  expectError(replaced("shape: cylinder", "shape: cone"), 4,
              "object 'blue1': unknown shape 'cone'");
}
TEST_F(SceneTest, MissingRadius) {
  expectError(replaced("    radius: 0.0185\n", ""), 3,
              "object 'blue1': missing required key 'radius'");
}
TEST_F(SceneTest, NegativeRadius) {
  expectError(replaced("radius: 0.0185", "radius: -0.0185"), 5,
              "object 'blue1' radius must be positive");
}
TEST_F(SceneTest, NotANumber) {
  expectError(replaced("height: 0.030", "height: .nan"), 6, "object 'blue1' height must be finite");
}
TEST_F(SceneTest, WrongType) {
  expectError(replaced("height: 0.030", "height: tall"), 6,
              "object 'blue1' height must be a number");
}
TEST_F(SceneTest, PositionNeedsTwoOrThreeNumbers) {
  expectError(replaced("position: [0.200, 0.200]", "position: [0.2]"), 7,
              "object 'blue1' position must be [x, y] or [x, y, z] (got 1 number)");
}
TEST_F(SceneTest, BoxNeedsThreeSizes) {
  expectError(replaced("size: [0.04, 0.2, 0.05]", "size: [0.04, 0.2]"), 8,
              "object 'wall' size must have 3 numbers");
}
TEST_F(SceneTest, KeyThatDoesNotApply) {
  expectError(replaced("shape: box,", "shape: box, radius: 0.1,"), 8,
              "object 'wall': 'radius' does not apply to a box");
}
TEST_F(SceneTest, DuplicateName) {
  expectError(replaced("name: ball", "name: blue1"), 9, "duplicate object name 'blue1'");
}
TEST_F(SceneTest, DuplicateKey) {
  expectError(replaced("    height: 0.030\n", "    height: 0.030\n    height: 0.040\n"), 7,
              "duplicate key 'height'");
}
TEST_F(SceneTest, OffTheTable) {
  expectError(replaced("position: [-0.2, 0.1]", "position: [-1.5, 0.1]"), 9,
              "object 'ball' is off the table");
}
TEST_F(SceneTest, ObjectsOverlap) {
  expectError(replaced("position: [-0.2, 0.1]", "position: [0.21, 0.2]"), 9,
              "object 'ball' overlaps object 'blue1' (");
}
TEST_F(SceneTest, UnknownObjectKey) {
  expectError(replaced("    height: 0.030\n", "    height: 0.030\n    colour: blue\n"), 7,
              "unknown key 'colour' in an object");
}
TEST_F(SceneTest, MovableMustBeBoolean) {
  expectError(replaced("movable: false", "movable: maybe"), 8, "'movable' must be true or false");
}
TEST_F(SceneTest, UnknownRequestType) {
  expectError(replaced("type: move_to", "type: teleport"), 11, "unknown request type 'teleport'");
}
TEST_F(SceneTest, UnknownRequestKey) {
  expectError(replaced("  seed: 7\n", "  seed: 7\n  speed: 2\n"), 17,
              "unknown key 'speed' in the request");
}
TEST_F(SceneTest, BadRest) {
  expectError(replaced("rest: settle", "rest: sleep"), 14,
              "request rest must be 'stay' or 'settle'");
}
TEST_F(SceneTest, BadSeed) {
  expectError(replaced("seed: 7", "seed: -2"), 16, "request seed must be a whole number");
}
TEST_F(SceneTest, BadTimeLimit) {
  expectError(replaced("time_limit: 2.5", "time_limit: 0"), 17,
              "request time_limit must be positive");
}
TEST_F(SceneTest, ArmNotAList) {
  expectError(replaced("arm: [0.0, 0.1, -0.1]", "arm: 0.0"), 1, "arm must be a list of numbers");
}
// yaml-cpp turns a recursive alias into a node that contains itself; walking it used to
// overflow the stack (SIGSEGV in `manip plan`). It must be an error at the alias instead.
TEST_F(SceneTest, RecursiveAliasInAList) {
  expectError("objects: &a [*a]\n", 1, "1:14: alias '*a' is inside the node it refers to");
}
TEST_F(SceneTest, RecursiveAliasNamesItsAnchor) {
  expectError(replaced("request:\n", "request: &req\n  sweep_angle: [0.0, *req]\n"), 11,
              "alias '*req' is inside the node it refers to (anchor '&req' at line 10, column 10)");
}
TEST_F(SceneTest, RecursiveAliasInAMapping) {
  expectError("request: &r { type: move_to, object: *r }\n", 1,
              "alias '*r' is inside the node it refers to");
}
std::string nestedLists(int levels) {
  return std::string(static_cast<size_t>(levels), '[') +
         std::string(static_cast<size_t>(levels), ']');
}
TEST_F(SceneTest, DeepNestingIsRefused) {
  expectError("arm: " + nestedLists(100) + "\n", 1,
              "mappings and lists are nested more than 64 levels deep");
}
TEST_F(SceneTest, DeepNestingIsRefusedWhereItPassesTheLimit) {
  // The top-level mapping is level 1 and the list on line k is level k.
  std::string text = "arm:\n";
  for (int level = 2; level <= 100; ++level) text += std::string(2 * (level - 2), ' ') + "-\n";
  expectError(text, 65, "nested more than 64 levels deep");
}
TEST_F(SceneTest, DeepNestingThroughAnAliasIsRefused) {
  // Neither part alone is too deep; a walk over the request meets both.
  expectError("arm: &deep " + nestedLists(40) + "\nrequest: { type: rest, rest_state: " +
                  std::string(30, '[') + "*deep" + std::string(30, ']') + " }\n",
              2, "nested more than 64 levels deep with what alias '*deep' brings in");
}
TEST_F(SceneTest, AliasBombIsRefused) {
  std::string text = "a: &a [x, x, x, x, x, x, x, x, x, x]\n";
  for (char name = 'b'; name <= 'j'; ++name) {
    const std::string previous = "*" + std::string(1, static_cast<char>(name - 1));
    text += std::string(1, name) + ": &" + std::string(1, name) + " [" + previous;
    for (int k = 1; k < 10; ++k) text += ", " + previous;
    text += "]\n";
  }
  // 10^9 nodes for a walk; the sixth line crosses the limit.
  expectError(text, 6, "aliases expand the document by more than 1000000 nodes");
}
TEST_F(SceneTest, AliasesThatAreNotRecursiveStillLoad) {
  const Scene scene = Scene::load(dir.write("scene.yaml", R"(arm: &zero [0.0, 0.0, 0.0]
objects:
  - { name: a, shape: cylinder, radius: &r 0.0185, height: &h 0.03, position: [0.2, 0.2] }
  - { name: b, shape: cylinder, radius: *r, height: *h, position: [-0.2, 0.2] }
  - { name: c, shape: cylinder, radius: *r, height: *h, position: &p [0.0, 0.25] }
request: { type: move_to, object: a, target: *p, rest_state: *zero }
)"));
  ASSERT_EQ(scene.objects.size(), 3u);
  EXPECT_DOUBLE_EQ(scene.objects[2].spec.shape.radius, 0.0185);
  EXPECT_DOUBLE_EQ(scene.objects[1].spec.shape.height, 0.03);
  ASSERT_TRUE(scene.request.has_value());
  EXPECT_DOUBLE_EQ(scene.request->target->y(), 0.25);
  EXPECT_EQ(scene.request->rest_state->size(), 3);
}
TEST_F(SceneTest, NestingUpToTheLimitLoads) {
  // The top-level mapping and the arm's list are two of the 64 levels.
  // The reader accepts it; only the scene has no use for a list inside the arm's list.
  expectError("arm: [" + nestedLists(62) + "]\n", 1, "1:7: arm must be a number");
}
TEST_F(SceneTest, FileOverTheSizeLimitIsNotRead) {
  // A valid file (one long comment) that is only wrong in being too large.
  expectError("#" + std::string(16u << 20, ' ') + "\narm: [0.0]\n", 0,
              "file is too large (more than 16 MiB, the limit for a YAML input)");
}
TEST_F(SceneTest, MissingFile) {
  try {
    Scene::load((dir.path() / "none.yaml").string());
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.what(), HasSubstr("none.yaml: no such file"));
  }
}

}  // namespace
}  // namespace manip

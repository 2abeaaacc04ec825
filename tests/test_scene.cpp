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
      EXPECT_THAT(e.what(), HasSubstr(file + ":" + std::to_string(line) + ":"));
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
TEST_F(SceneTest, PositionNeedsTwoNumbers) {
  expectError(replaced("position: [0.200, 0.200]", "position: [0.2]"), 7,
              "object 'blue1' position must have 2 numbers (got 1)");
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
TEST_F(SceneTest, MissingFile) {
  try {
    Scene::load((dir.path() / "none.yaml").string());
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.what(), HasSubstr("none.yaml:0:0: cannot open file"));
  }
}

}  // namespace
}  // namespace manip

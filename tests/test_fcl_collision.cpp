// fcl_collision on hand-made cases whose answer is known from the Hand/Eye arm's geometry:
// at q = 0 the arm lies along +x, its boxes spanning z = 0 .. 48 mm; the forearm's box spans
// x = 0.217 .. 0.405 m and y = -20 .. 20 mm. test_fcl_crosscheck.cpp compares it with Bullet.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "manip/collision_world.hpp"
#include "test_support.hpp"

using ::testing::HasSubstr;

namespace manip {
namespace {

constexpr double kForearmSide = 0.020;  // m, the forearm box's half width
constexpr double kArmTop = 0.048;       // m, the top of every link box

JointVector joints(double a, double b, double c) {
  JointVector q(3);
  q << a, b, c;
  return q;
}
const JointVector kStretched = joints(0, 0, 0);

// A 20 mm cube beside the forearm at q = 0, `gap` from it (negative: overlapping).
ObjectSpec cubeBesideForearm(double gap, double padding = 0.0) {
  return {.name = "cube",
          .shape = Shape::box({0.02, 0.02, 0.02}),
          .pose = {0.311, kForearmSide + gap + 0.01, 0.0},
          .padding = padding};
}

// A box of the given full extents as a mesh of twelve triangles.
Shape boxMesh(const Eigen::Vector3d& size) {
  Shape mesh;
  mesh.kind = Shape::Kind::mesh;
  mesh.source = "box.obj";
  for (int i = 0; i < 8; ++i)
    mesh.hull_points.emplace_back(((i & 1) ? 0.5 : -0.5) * size.x(),
                                  ((i & 2) ? 0.5 : -0.5) * size.y(),
                                  ((i & 4) ? 0.5 : -0.5) * size.z());
  mesh.triangles = {{0, 2, 3}, {0, 3, 1}, {4, 5, 7}, {4, 7, 6}, {0, 1, 5}, {0, 5, 4},
                    {2, 6, 7}, {2, 7, 3}, {0, 4, 6}, {0, 6, 2}, {1, 3, 7}, {1, 7, 5}};
  return mesh;
}

std::string errorOf(const std::function<void()>& action) {
  try {
    action();
  } catch (const Error& e) {
    return e.what();
  }
  return "no error";
}

class FclCollision : public ::testing::Test {
 protected:
  std::unique_ptr<ArmModel> arm = test::loadArm();
  std::unique_ptr<CollisionWorld> world =
      test::makePlugin<CollisionWorld>("fcl_collision", "{}", nullptr, arm.get());
};

TEST_F(FclCollision, NeedsAnArm) {
  EXPECT_THAT(errorOf([] { test::makePlugin<CollisionWorld>("fcl_collision", "{}"); }),
              HasSubstr("fcl_collision needs an arm_model"));
}

TEST_F(FclCollision, BoxOverlappingByOneMillimetreCollidesAndOneMillimetreApartDoesNot) {
  world->addObject(cubeBesideForearm(-0.001));
  const auto contact = world->explain(kStretched);
  ASSERT_TRUE(contact.has_value());
  EXPECT_EQ(contact->describe(), "forearm touches object:cube");
  world->moveObject("cube", cubeBesideForearm(0.001).pose);
  EXPECT_FALSE(world->inCollision(kStretched)) << world->explain(kStretched)->describe();
  EXPECT_FALSE(world->explain(kStretched).has_value());
}

TEST_F(FclCollision, ArmPassesUnderAnElevatedObject) {
  // A board across the forearm, 1 mm above the arm's top: the arm passes under it.
  ObjectSpec board{.name = "shelf",
                   .shape = Shape::box({0.05, 0.20, 0.01}),
                   .pose = {0.311, 0.0, 0.3},
                   .elevation = kArmTop + 0.001};
  world->addObject(board);
  EXPECT_FALSE(world->inCollision(kStretched));
  // Lowered 2 mm, it rests 1 mm into the forearm.
  world->removeObject("shelf");
  board.elevation = kArmTop - 0.001;
  world->addObject(board);
  ASSERT_TRUE(world->inCollision(kStretched));
  EXPECT_EQ(world->explain(kStretched)->second, "object:shelf");
}

TEST_F(FclCollision, PaddingGrowsEverySide) {
  world->addObject(cubeBesideForearm(0.002, 0.003));  // 2 mm away, padded by 3 mm
  EXPECT_TRUE(world->inCollision(kStretched));
  world->removeObject("cube");
  world->addObject(cubeBesideForearm(0.002, 0.001));
  EXPECT_FALSE(world->inCollision(kStretched));
  // Up and down too: 2 mm above the arm, free unpadded and with 1 mm; 3 mm reaches down to it.
  ObjectSpec above{.name = "above",
                   .shape = Shape::cylinder(0.01, 0.02),
                   .pose = {0.311, 0.0, 0.0},
                   .padding = 0.001,
                   .elevation = kArmTop + 0.002};
  world->addObject(above);
  EXPECT_FALSE(world->inCollision(kStretched)) << world->explain(kStretched)->describe();
  world->removeObject("above");
  above.padding = 0.003;
  world->addObject(above);
  EXPECT_TRUE(world->inCollision(kStretched));
}

TEST_F(FclCollision, PaddedMeshBoxGrowsLikeAPaddedBox) {
  ObjectSpec mesh = cubeBesideForearm(0.002, 0.003);
  mesh.shape = boxMesh({0.02, 0.02, 0.02});
  world->addObject(mesh);
  EXPECT_TRUE(world->inCollision(kStretched));
  world->removeObject("cube");
  mesh.padding = 0.001;
  world->addObject(mesh);
  EXPECT_FALSE(world->inCollision(kStretched));
  mesh.padding = 0.0;
  mesh.pose = cubeBesideForearm(-0.001).pose;
  world->removeObject("cube");
  world->addObject(mesh);
  EXPECT_TRUE(world->inCollision(kStretched));
}

TEST_F(FclCollision, AttachedObjectMayTouchItsHandButNotOtherObjects) {
  const JointVector grasp = joints(-0.6, 0.9, -0.7);
  const Eigen::Vector3d tool = arm->toolFrame(grasp).translation();
  // Wider than the 42.5 mm opening: it overlaps the fingers of the hand holding it.
  world->addObject({.name = "carried",
                    .shape = Shape::cylinder(0.0215, 0.03),
                    .pose = {tool.x(), tool.y(), 0.0}});
  ASSERT_TRUE(world->inCollision(grasp)) << "as an obstacle it touches the fingers";
  world->setObjectMode("carried", ObjectMode::attached, grasp);
  const JointVector later = joints(0.2, 0.5, -0.4);
  EXPECT_FALSE(world->inCollision(later)) << world->explain(later)->describe();
  const Eigen::Vector3d ahead = arm->toolFrame(later) * Eigen::Vector3d(0.035, 0, 0);
  world->addObject({.name = "other",
                    .shape = Shape::cylinder(0.0185, 0.03),
                    .pose = {ahead.x(), ahead.y(), 0.0}});
  const auto contact = world->explain(later);
  ASSERT_TRUE(contact.has_value());
  EXPECT_EQ(contact->describe(), "object:carried touches object:other");
  world->setObjectMode("carried", ObjectMode::ignored, later);
  EXPECT_FALSE(world->inCollision(later)) << "the hand alone stops short of 'other'";
}

TEST_F(FclCollision, AttachedObjectHitsTheArmsOtherLinks) {
  // A 30 cm rod held across the fingers, then the wrist folded back: the rod lies across the
  // forearm.
  const JointVector grasp = joints(0, 0, 0);
  const Eigen::Vector3d tool = arm->toolFrame(grasp).translation();
  world->addObject(
      {.name = "rod", .shape = Shape::box({0.02, 0.30, 0.02}), .pose = {tool.x(), tool.y(), 0.0}});
  world->setObjectMode("rod", ObjectMode::attached, grasp);
  EXPECT_FALSE(world->inCollision(grasp)) << world->explain(grasp)->describe();
  const JointVector folded = joints(0, 0, 2.6);
  const auto contact = world->explain(folded);
  ASSERT_TRUE(contact.has_value());
  EXPECT_EQ(contact->describe(), "object:rod touches forearm");
  world->setObjectMode("rod", ObjectMode::ignored, folded);
  EXPECT_FALSE(world->inCollision(folded)) << "the arm alone is free folded so";
}

TEST_F(FclCollision, ExplainNamesTheBaseAndSelfCollisions) {
  const auto folded = world->explain(joints(0.0, 2.6, 2.6));
  ASSERT_TRUE(folded.has_value());
  EXPECT_EQ(folded->describe(), "upper_arm touches hand");
  world->addObject({.name = "at_base", .shape = Shape::sphere(0.02), .pose = {-0.03, 0.03, 0.0}});
  const auto contact = world->explain(joints(-1.0, 0.0, 0.0));
  ASSERT_TRUE(contact.has_value());
  EXPECT_EQ(contact->describe(), "base touches object:at_base");
  world->moveObject("at_base", {-0.03, 0.04, 0.0});
  EXPECT_FALSE(world->inCollision(joints(-1.0, 0.0, 0.0)));
}

TEST_F(FclCollision, CloneIsIndependent) {
  world->addObject(cubeBesideForearm(-0.001));
  const auto copy = world->clone();
  copy->removeObject("cube");
  EXPECT_FALSE(copy->inCollision(kStretched));
  EXPECT_TRUE(world->inCollision(kStretched));
  world->moveObject("cube", cubeBesideForearm(0.001).pose);
  copy->addObject(cubeBesideForearm(-0.001));
  EXPECT_FALSE(world->inCollision(kStretched));
  EXPECT_TRUE(copy->inCollision(kStretched));
}

TEST_F(FclCollision, BadObjectsAreRefusedAndLeaveNoTrace) {
  EXPECT_THAT(errorOf([&] {
                world->addObject({.name = "flat", .shape = Shape::box({0.1, 0, 0.1}), .pose = {}});
              }),
              HasSubstr("object 'flat': box size must be a positive number"));
  EXPECT_THAT(
      errorOf([&] { world->addObject({.name = "", .shape = Shape::sphere(0.01), .pose = {}}); }),
      HasSubstr("non-empty name"));
  EXPECT_THAT(errorOf([&] {
                world->addObject(
                    {.name = "pad", .shape = Shape::sphere(0.01), .pose = {}, .padding = -0.001});
              }),
              HasSubstr("padding must be zero or positive"));
  Shape no_triangles = boxMesh({0.02, 0.02, 0.02});
  no_triangles.triangles.clear();
  EXPECT_THAT(
      errorOf([&] { world->addObject({.name = "hull", .shape = no_triangles, .pose = {}}); }),
      HasSubstr("object 'hull': mesh box.obj has no triangles"));
  Shape bad_index = boxMesh({0.02, 0.02, 0.02});
  bad_index.triangles.push_back({0, 1, 8});
  EXPECT_THAT(
      errorOf([&] { world->addObject({.name = "broken", .shape = bad_index, .pose = {}}); }),
      HasSubstr("triangle with vertex 8, but only 8 vertices"));
  world->addObject(cubeBesideForearm(-0.001));
  EXPECT_THAT(errorOf([&] { world->addObject(cubeBesideForearm(0.1)); }),
              HasSubstr("duplicate object name 'cube'"));
  EXPECT_THAT(errorOf([&] {
                world->moveObject("cube", {std::nan(""), 0, 0});
              }),
              HasSubstr("the pose must be finite"));
  // Nothing half-added: only the cube is there, and it was not moved.
  EXPECT_THAT(errorOf([&] { world->removeObject("hull"); }),
              HasSubstr("unknown object 'hull' (objects: cube)"));
  EXPECT_TRUE(world->inCollision(kStretched));
}

}  // namespace
}  // namespace manip

// Both collision plugins on the seed's hand-built cases, object bookkeeping and bad input.
// test_collision_crosscheck.cpp compares them on random scenes.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>

#include "manip/collision_world.hpp"
#include "test_support.hpp"

using ::testing::HasSubstr;

namespace manip {
namespace {

ObjectSpec piece(const std::string& name, double x, double y, double radius = 0.0185) {
  return {name, Shape::cylinder(radius, 0.030), {x, y, 0.0}, 0.0};
}

JointVector joints(double a, double b, double c) {
  JointVector q(3);
  q << a, b, c;
  return q;
}

class CollisionTest : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override {
    world = test::makePlugin<CollisionWorld>(GetParam(), "{}", nullptr, arm.get());
  }
  // Where the tool frame is, and a point given in the hand's frame, for configuration q.
  Eigen::Vector2d inHand(const JointVector& q, double x, double y) const {
    std::vector<Eigen::Isometry3d> frames;
    arm->linkFrames(q, frames);
    return (frames.back() * Eigen::Vector3d(x, y, 0)).head<2>();
  }
  std::unique_ptr<ArmModel> arm = test::loadArm();
  std::unique_ptr<CollisionWorld> world;
};

TEST_P(CollisionTest, EmptyTableStretchedArmIsFree) {
  EXPECT_FALSE(world->inCollision(joints(0, 0, 0)));
  EXPECT_FALSE(world->explain(joints(0.5, -0.5, 1.0)).has_value());
}

TEST_P(CollisionTest, LinkThreeFoldedOntoLinkOne) {  // seed figure 9
  const JointVector folded = joints(0.0, 2.6, 2.6);
  ASSERT_TRUE(world->inCollision(folded));
  const auto contact = world->explain(folded);
  ASSERT_TRUE(contact.has_value());
  EXPECT_EQ(contact->first, "upper_arm");
  EXPECT_EQ(contact->second, "hand");
}

TEST_P(CollisionTest, LinkTwoThroughAPiece) {  // seed figure 10
  world->addObject(piece("green1", 0.217 + 0.094, 0.0));
  const auto contact = world->explain(joints(0, 0, 0));
  ASSERT_TRUE(contact.has_value());
  EXPECT_EQ(contact->first, "forearm");
  EXPECT_EQ(contact->second, "object:green1");
  EXPECT_FALSE(world->inCollision(joints(1.0, 0, 0)));
}

TEST_P(CollisionTest, CBracketAroundAPieceWithoutTouchingIt) {
  const JointVector q = joints(-0.6, 0.9, -0.7);
  const Eigen::Vector3d tool = arm->toolFrame(q).translation();
  world->addObject(piece("blue1", tool.x(), tool.y()));
  EXPECT_FALSE(world->inCollision(q)) << world->explain(q)->describe();
  // A piece a little too wide for the 42.5 mm opening does touch the fingers.
  world->addObject(piece("wide", tool.x(), tool.y(), 0.0215));
  world->setObjectMode("blue1", ObjectMode::ignored, q);
  const auto contact = world->explain(q);
  ASSERT_TRUE(contact.has_value());
  EXPECT_EQ(contact->first, "hand");
}

TEST_P(CollisionTest, PieceJustOutsideAFinger) {
  const JointVector q = joints(0.4, -0.8, 0.3);
  const double finger_outer = 0.0225 + 0.00125, r = 0.0185;
  const Eigen::Vector2d clear = inHand(q, 0.0775, finger_outer + r + 0.0005);
  world->addObject(piece("outside", clear.x(), clear.y(), r));
  EXPECT_FALSE(world->inCollision(q));
  const Eigen::Vector2d touching = inHand(q, 0.0775, finger_outer + r - 0.0005);
  world->moveObject("outside", {touching.x(), touching.y(), 0.0});
  EXPECT_TRUE(world->inCollision(q));
}

TEST_P(CollisionTest, AttachedPieceMovesWithTheToolAndHitsOthers) {
  const JointVector grasp = joints(-0.6, 0.9, -0.7);
  const Eigen::Vector3d tool = arm->toolFrame(grasp).translation();
  world->addObject(piece("carried", tool.x(), tool.y()));
  world->setObjectMode("carried", ObjectMode::attached, grasp);
  const JointVector later = joints(0.2, 0.5, -0.4);
  const PlanarPose carried_later = world->objectPose("carried", later);
  const Eigen::Isometry3d tool_later = arm->toolFrame(later);
  EXPECT_NEAR(carried_later.x, tool_later.translation().x(), 1e-9);
  EXPECT_NEAR(carried_later.y, tool_later.translation().y(), 1e-9);
  EXPECT_FALSE(world->inCollision(later)) << "the carried piece may touch its own hand";
  // An obstacle just beyond the fingertips: clear of the hand, but not of the carried piece.
  const Eigen::Vector3d ahead = tool_later * Eigen::Vector3d(0.030, 0, 0);
  world->addObject(piece("other", ahead.x(), ahead.y()));
  const auto contact = world->explain(later);
  ASSERT_TRUE(contact.has_value());
  EXPECT_EQ(contact->describe(), "object:carried touches object:other");
  // Released, it stays where it was carried to, and resting objects do not collide.
  world->setObjectMode("carried", ObjectMode::obstacle, later);
  EXPECT_NEAR(world->objectPose("carried", grasp).x, carried_later.x, 1e-9);
  EXPECT_FALSE(world->inCollision(later)) << world->explain(later)->describe();
}

TEST_P(CollisionTest, IgnoredAndRemovedObjectsDoNotCount) {
  world->addObject(piece("p", 0.311, 0.0));
  ASSERT_TRUE(world->inCollision(joints(0, 0, 0)));
  world->setObjectMode("p", ObjectMode::ignored, joints(0, 0, 0));
  EXPECT_FALSE(world->inCollision(joints(0, 0, 0)));
  world->setObjectMode("p", ObjectMode::obstacle, joints(0, 0, 0));
  EXPECT_TRUE(world->inCollision(joints(0, 0, 0)));
  world->removeObject("p");
  EXPECT_FALSE(world->inCollision(joints(0, 0, 0)));
}

TEST_P(CollisionTest, PaddingInflatesAnObject) {
  world->addObject(
      {"near", Shape::cylinder(0.01, 0.03), {0.311, 0.032, 0.0}, 0.0});  // 2 mm off the forearm
  EXPECT_FALSE(world->inCollision(joints(0, 0, 0)));
  world->removeObject("near");
  world->addObject({"near", Shape::cylinder(0.01, 0.03), {0.311, 0.032, 0.0}, 0.003});
  EXPECT_TRUE(world->inCollision(joints(0, 0, 0)));
}

TEST_P(CollisionTest, CloneIsIndependent) {
  world->addObject(piece("p", 0.311, 0.0));
  auto copy = world->clone();
  EXPECT_TRUE(copy->inCollision(joints(0, 0, 0)));
  copy->removeObject("p");
  EXPECT_FALSE(copy->inCollision(joints(0, 0, 0)));
  EXPECT_TRUE(world->inCollision(joints(0, 0, 0)));
}

std::string errorOf(const std::function<void()>& action) {
  try {
    action();
  } catch (const Error& e) {
    return e.what();
  }
  return "no error";
}

TEST_P(CollisionTest, BadInputIsExplained) {
  world->addObject(piece("p", 0.3, 0.1));
  EXPECT_THAT(errorOf([&] {
                world->moveObject("q", {0, 0, 0});
              }),
              HasSubstr("unknown object 'q' (objects: p)"));
  EXPECT_THAT(errorOf([&] { world->removeObject("q"); }), HasSubstr("unknown object 'q'"));
  EXPECT_THAT(errorOf([&] { world->addObject(piece("p", 0.1, 0.1)); }),
              HasSubstr("duplicate object name 'p'"));
  EXPECT_THAT(errorOf([&] { world->addObject(piece("neg", 0.1, 0.1, -0.01)); }),
              HasSubstr("object 'neg': radius must be a positive number"));
  EXPECT_THAT(errorOf([&] {
                world->addObject({"box", Shape::box({0.1, 0.0, 0.1}), {}, 0.0});
              }),
              HasSubstr("box size must be a positive"));
  EXPECT_THAT(errorOf([&] { world->addObject(piece("nan", std::nan(""), 0.1)); }),
              HasSubstr("object 'nan': the pose must be finite"));
  EXPECT_THAT(errorOf([&] {
                world->moveObject("p", {0.1, INFINITY, 0});
              }),
              HasSubstr("the pose must be finite"));
  EXPECT_THAT(errorOf([&] {
                world->addObject({"", Shape::sphere(0.01), {}, 0.0});
              }),
              HasSubstr("non-empty name"));
  EXPECT_THAT(errorOf([&] {
                world->addObject({"pad", Shape::sphere(0.01), {}, -0.1});
              }),
              HasSubstr("padding must be zero or positive"));
  // Nothing half-added after a refusal.
  EXPECT_THAT(errorOf([&] { world->removeObject("neg"); }),
              HasSubstr("unknown object 'neg' (objects: p)"));
}

INSTANTIATE_TEST_SUITE_P(Plugins, CollisionTest,
                         ::testing::Values("sat2d_collision", "bullet_collision"));

Shape cubeMesh(double side) {
  Shape mesh;
  mesh.kind = Shape::Kind::mesh;
  for (int i = 0; i < 8; ++i)
    mesh.hull_points.emplace_back((i & 1) ? side / 2 : -side / 2, (i & 2) ? side / 2 : -side / 2,
                                  (i & 4) ? side : 0.0);
  return mesh;
}

// The order of a segment check: every step once, the end first, then coarse to fine (each level
// halves the spacing of the one before).
TEST(CoarseToFine, VisitsEveryStepOnceEndFirstAndStopsWhenAsked) {
  for (int steps = 1; steps <= 300; ++steps) {
    std::vector<int> order;
    EXPECT_FALSE(coarseToFine(steps, [&](int k) {
      order.push_back(k);
      return false;
    }));
    ASSERT_EQ(static_cast<int>(order.size()), steps);
    EXPECT_EQ(order.front(), steps);
    std::vector<int> sorted = order;
    std::sort(sorted.begin(), sorted.end());
    for (int k = 1; k <= steps; ++k) ASSERT_EQ(sorted[static_cast<size_t>(k - 1)], k);
    // Each step's lowest set bit (its level) never grows after the first visit.
    auto level = [](int k) { return k & -k; };
    for (size_t i = 2; i < order.size(); ++i) ASSERT_LE(level(order[i]), level(order[i - 1]));
  }
  int visits = 0;
  EXPECT_TRUE(coarseToFine(16, [&](int k) { return ++visits, k == 4; }));
  EXPECT_EQ(visits, 3);  // 16, 8, 4
}

TEST(Sat2dCollision, RefusesMeshes) {
  const auto arm = test::loadArm();
  const auto world = test::makePlugin<CollisionWorld>("sat2d_collision", "{}", nullptr, arm.get());
  EXPECT_THAT(errorOf([&] {
                world->addObject({"m", cubeMesh(0.03), {0.3, 0, 0}, 0.0});
              }),
              HasSubstr("cannot represent the mesh of object 'm' in the plane"));
}

TEST(BulletCollision, MeshObjectsAsConvexHulls) {
  const auto arm = test::loadArm();
  const auto world = test::makePlugin<CollisionWorld>("bullet_collision", "{}", nullptr, arm.get());
  world->addObject({"m", cubeMesh(0.03), {0.311, 0.0, 0.0}, 0.0});
  EXPECT_TRUE(world->inCollision(joints(0, 0, 0)));
  world->moveObject("m", {0.311, 0.0375, 0.0});  // 2.5 mm beside the forearm
  EXPECT_FALSE(world->inCollision(joints(0, 0, 0)));
}

}  // namespace
}  // namespace manip

// Conformance suite for the role `collision_world` (manip/collision_world.hpp): what ANY
// collision world must do, checked through the interface alone, with the robot's arm model.
//  - An empty world is free at the arm's home configuration (the middle of its joint ranges).
//  - An object on any link's body collides, `explain` then names it ("object:<name>"), and
//    `inCollision(q)` is true exactly when `explain(q)` has a value, with real body names.
//  - moveObject away frees the arm again; removeObject forgets the name. An object just off a
//    link is free, and collides when its padding reaches the link.
//  - An `ignored` object takes no part in checks. An `attached` one follows the tool frame
//    (objectPose), may touch the tool link holding it, and collides with other objects.
//  - addObject throws manip::Error for a duplicate or empty name, a non-positive size or a NaN
//    pose, leaving no trace; an unknown name throws everywhere.
//  - checkSegment(from, to, steps) collides exactly when inCollision does at one of its steps.
//  - clone() is independent: changing the copy leaves the original alone, and back.
// Objects are upright cylinders and boxes resting on the table (z = 0 at their bottom), placed
// from the arm model's forward kinematics. Without Setup::make, the world under test is a
// clone() of the robot's, which the suite must not change. Usage (see manip/testing/setup.hpp):
//
//   #include <manip/testing/collision_world_suite.hpp>
//   using manip::testing::CollisionWorldConformance;
//   INSTANTIATE_TEST_SUITE_P(Mine, CollisionWorldConformance,
//                            ::testing::Values(manip::testing::Setup{"mine", "my_robot.yaml"}),
//                            manip::testing::SetupName());
//
// Every check is also a function taking an empty world and returning an AssertionResult.
#pragma once

#include "manip/testing/collision_world_checks.hpp"

namespace manip::testing {

class CollisionWorldConformance : public ::testing::TestWithParam<Setup> {
 protected:
  void SetUp() override {
    robot_ = Robot::load(GetParam().config);
    copy_ = robot_->world().clone();  // the robot's own world is not to be changed
    ASSERT_NE(copy_, nullptr) << "clone() of the robot's collision world returned null";
    ASSERT_TRUE(
        findPluginUnderTest<CollisionWorld>(GetParam(), *robot_, owned_, copy_.get(), world_));
  }
  CollisionWorld& world() { return *world_; }
  const ArmModel& arm() const { return robot_->arm(); }

 private:
  std::unique_ptr<Robot> robot_;
  std::unique_ptr<CollisionWorld> copy_;  // goes before the robot
  std::unique_ptr<Plugin> owned_;         // made by Setup::make; goes before the robot
  CollisionWorld* world_ = nullptr;
};

TEST_P(CollisionWorldConformance, EmptyWorldIsFreeAtHome) {
  MANIP_EXPECT_CONFORMS(checkFreeWhenEmpty(world(), arm()));
}
TEST_P(CollisionWorldConformance, ObjectOnAnyLinkCollidesAndIsNamed) {
  MANIP_EXPECT_CONFORMS(checkObjectOnLinks(world(), arm()));
}
TEST_P(CollisionWorldConformance, PaddingInflatesAnObject) {
  MANIP_EXPECT_CONFORMS(checkPaddingInflates(world(), arm()));
}
TEST_P(CollisionWorldConformance, InCollisionAgreesWithExplain) {
  MANIP_EXPECT_CONFORMS(checkExplainAgrees(world(), arm()));
}
TEST_P(CollisionWorldConformance, IgnoredObjectTakesNoPart) {
  MANIP_EXPECT_CONFORMS(checkIgnoredMode(world(), arm()));
}
TEST_P(CollisionWorldConformance, AttachedObjectFollowsTheTool) {
  MANIP_EXPECT_CONFORMS(checkAttachedFollowsTool(world(), arm()));
}
TEST_P(CollisionWorldConformance, AttachedObjectMayTouchTheToolLinkHoldingIt) {
  MANIP_EXPECT_CONFORMS(checkAttachedMayTouchHoldingLink(world(), arm()));
}
TEST_P(CollisionWorldConformance, AttachedObjectCollidesWithOtherObjects) {
  MANIP_EXPECT_CONFORMS(checkAttachedHitsObjects(world(), arm()));
}
TEST_P(CollisionWorldConformance, InvalidObjectsThrowAndLeaveNoTrace) {
  MANIP_EXPECT_CONFORMS(checkRejectsInvalidObjects(world(), arm()));
}
TEST_P(CollisionWorldConformance, UnknownNamesThrow) {
  MANIP_EXPECT_CONFORMS(checkRejectsUnknownNames(world(), arm()));
}
TEST_P(CollisionWorldConformance, SegmentCheckAgreesWithEachConfiguration) {
  MANIP_EXPECT_CONFORMS(checkSegmentAgrees(world(), arm()));
}
TEST_P(CollisionWorldConformance, CloneIsIndependent) {
  MANIP_EXPECT_CONFORMS(checkCloneIndependent(world(), arm()));
}
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(CollisionWorldConformance);

}  // namespace manip::testing

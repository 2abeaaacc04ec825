// Conformance suite for the role `planner` (manip/planner.hpp): what ANY planner must do,
// checked through the interface alone, in a clone of the robot's collision world, without a
// motion constraint.
// Every returned path is re-checked here: it starts at the start, ends at one of the goals
// exactly as given, stays within the joint limits, and every straight segment is collision-free
// when interpolated at 0.005 rad (max-norm).
//  - A free problem (start and goal whose straight line is free) is solved, with such a path;
//    so is one whose other goal is in collision.
//  - A start in collision or outside the limits gives `start_invalid`.
//  - Goals all in collision or outside the limits never give `solved`.
//  - A goal behind walls that joint 0 cannot turn the arm across is never `solved`, and the
//    planner returns (within its time limit and a generous margin).
//  - When an obstacle blocks the straight line, a path the planner returns is valid, and the
//    same problem with the same seed gives the same result and path again.
//  - With `cancel` already set, the planner returns promptly, unsolved or with a valid path.
// Usage (see manip/testing/setup.hpp):
//
//   #include <manip/testing/planner_suite.hpp>
//   using manip::testing::PlannerConformance;
//   INSTANTIATE_TEST_SUITE_P(Mine, PlannerConformance,
//                            ::testing::Values(manip::testing::Setup{"mine", "my_robot.yaml"}),
//                            manip::testing::SetupName());
//
// Every check is also a function taking an empty world and returning an AssertionResult.
#pragma once

#include "manip/testing/planner_checks.hpp"

namespace manip::testing {

class PlannerConformance : public ::testing::TestWithParam<Setup> {
 protected:
  void SetUp() override {
    robot_ = Robot::load(GetParam().config);
    world_ = robot_->world().clone();
    ASSERT_NE(world_, nullptr) << "clone() of the robot's collision world returned null";
    ASSERT_TRUE(
        findPluginUnderTest<Planner>(GetParam(), *robot_, owned_, &robot_->planner(), planner_));
  }
  Planner& planner() { return *planner_; }
  const ArmModel& arm() const { return robot_->arm(); }
  CollisionWorld& world() { return *world_; }

 private:
  std::unique_ptr<Robot> robot_;
  std::unique_ptr<CollisionWorld> world_;  // a clone of the robot's, to change
  std::unique_ptr<Plugin> owned_;          // made by Setup::make; goes before the robot
  Planner* planner_ = nullptr;
};

TEST_P(PlannerConformance, SolvesFreeProblemsWithValidPaths) {
  MANIP_EXPECT_CONFORMS(checkSolvesFreeProblems(planner(), arm(), world()));
}
TEST_P(PlannerConformance, SkipsAGoalInCollision) {
  MANIP_EXPECT_CONFORMS(checkSkipsInvalidGoal(planner(), arm(), world()));
}
TEST_P(PlannerConformance, StartInCollisionOrOutsideLimitsIsStartInvalid) {
  MANIP_EXPECT_CONFORMS(checkStartInvalid(planner(), arm(), world()));
}
TEST_P(PlannerConformance, InvalidGoalsAreNeverSolved) {
  MANIP_EXPECT_CONFORMS(checkGoalsInvalid(planner(), arm(), world()));
}
TEST_P(PlannerConformance, GoalBehindWallsIsNeverSolved) {
  MANIP_EXPECT_CONFORMS(checkBlockedGoal(planner(), arm(), world()));
}
TEST_P(PlannerConformance, PathAroundAnObstacleIsValid) {
  MANIP_EXPECT_CONFORMS(checkDetour(planner(), arm(), world()));
}
TEST_P(PlannerConformance, SameSeedGivesTheSamePath) {
  MANIP_EXPECT_CONFORMS(
      checkSameSeedSamePath(planner(), arm(), world(), GetParam().repeatable_smoothing));
}
TEST_P(PlannerConformance, CancelledBeforeStartReturnsPromptly) {
  MANIP_EXPECT_CONFORMS(checkCancelled(planner(), arm(), world()));
}
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(PlannerConformance);

}  // namespace manip::testing

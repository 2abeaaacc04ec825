// The c-bracket constraint on the seed's figures 16-19: a step along the fingers is admissible,
// one against them is not, and the repair turns the bracket about its centre.
#include <gtest/gtest.h>

#include "manip/motion_constraint.hpp"
#include "test_support.hpp"

namespace manip {
namespace {

struct CBracketTest : ::testing::Test {
  std::unique_ptr<ArmModel> arm = test::loadArm();
  std::unique_ptr<IkSolver> ik =
      test::makePlugin<IkSolver>("planar3_analytic_ik", "{}", nullptr, arm.get());
  std::unique_ptr<MotionConstraint> constraint =
      test::makePlugin<MotionConstraint>("cbracket", "{}", nullptr, arm.get(), ik.get());

  // The elbow-up configuration putting the bracket centre at (x, y) with its fingers at `heading`.
  JointVector at(double x, double y, double heading) const {
    IkSolutions solutions;
    ik->solve({x, y, heading}, solutions);
    EXPECT_GT(solutions.count, 0);
    for (int s = 0; s < solutions.count; ++s)
      if (solutions.branch[s] == 1) return solutions.q[s];
    return solutions.q[0];
  }
  PlanarPose bracket(const JointVector& q) const {
    const Eigen::Isometry3d t = arm->toolFrame(q);
    return {t.translation().x(), t.translation().y(),
            std::atan2(t.linear()(1, 0), t.linear()(0, 0))};
  }
};

TEST_F(CBracketTest, MovingWhereTheFingersPointIsAdmissible) {  // figure 16
  const JointVector from = at(0.30, 0.00, -M_PI / 2);           // fingers point along -y
  EXPECT_TRUE(constraint->admissible(from, at(0.30, -0.01, -M_PI / 2)));
  EXPECT_TRUE(
      constraint->admissible(from, at(0.3064, -0.01, -M_PI / 2)));  // 32.6 deg off: inside 40
}

TEST_F(CBracketTest, MovingAgainstOrAcrossTheFingersIsNot) {  // figure 17
  const JointVector from = at(0.30, 0.00, -M_PI / 2);
  EXPECT_FALSE(constraint->admissible(from, at(0.30, 0.01, -M_PI / 2)));     // pulling back
  EXPECT_FALSE(constraint->admissible(from, at(0.31, 0.00, -M_PI / 2)));     // sideways
  EXPECT_FALSE(constraint->admissible(from, at(0.3092, -0.01, -M_PI / 2)));  // 42.6 deg off
}

TEST_F(CBracketTest, TurningAboutTheCentreIsAdmissible) {
  const JointVector from = at(0.30, 0.00, -M_PI / 2);
  EXPECT_TRUE(constraint->admissible(from, at(0.30, 0.00, -M_PI / 2 + 0.3)));
}

TEST_F(CBracketTest, RepairTurnsTheBracketFiveDegreesTowardsTheGoal) {  // figures 18 and 19
  const JointVector from = at(0.30, 0.00, -M_PI / 2);
  const JointVector goal = at(0.36, 0.05, -M_PI / 2);  // up and to the right: behind the fingers
  ASSERT_FALSE(constraint->admissible(from, goal));
  JointVector repaired;
  ASSERT_TRUE(constraint->repair(from, goal, Motion::forward, repaired));
  const PlanarPose before = bracket(from), after = bracket(repaired);
  EXPECT_NEAR(after.x, before.x, 1e-9);
  EXPECT_NEAR(after.y, before.y, 1e-9);
  // Towards the goal direction (atan2(0.05, 0.06) = 39.8 deg) the short way round is positive.
  EXPECT_NEAR(wrapAngle(after.heading - before.heading), 5.0 * M_PI / 180.0, 1e-9);
  EXPECT_TRUE(constraint->admissible(from, repaired));
  EXPECT_GT(repaired[1] * from[1], 0.0) << "stays on the same elbow branch";
  // Repeated repairs turn the bracket about the piece until pushing becomes admissible.
  JointVector q = from;
  int turns = 0;
  while (!constraint->admissible(q, goal) && turns < 100) {
    ASSERT_TRUE(constraint->repair(q, goal, Motion::forward, repaired));
    q = repaired;
    ++turns;
  }
  EXPECT_LT(turns, 100);
  EXPECT_NEAR(bracket(q).x, 0.30, 1e-9);
}

TEST_F(CBracketTest, BackwardRepairTurnsTheFingersAwayFromTheGoal) {
  const JointVector from = at(0.30, 0.00, M_PI / 2);  // fingers point along +y
  const JointVector goal = at(0.30, 0.05, M_PI / 2);
  // Run backwards (goal tree), the step from the goal side towards `from` moves along -y.
  JointVector repaired;
  ASSERT_TRUE(constraint->repair(from, goal, Motion::backward, repaired));
  const double turned = wrapAngle(bracket(repaired).heading - M_PI / 2);
  EXPECT_NEAR(std::abs(turned), 5.0 * M_PI / 180.0, 1e-9);
}

TEST_F(CBracketTest, ParametersAreValidated) {
  EXPECT_THROW(test::makePlugin<MotionConstraint>("cbracket", "{max_deviation: 4}", nullptr,
                                                  arm.get(), ik.get()),
               ConfigError);
  EXPECT_THROW(test::makePlugin<MotionConstraint>("cbracket", "{rotate_stepp: 0.1}", nullptr,
                                                  arm.get(), ik.get()),
               ConfigError);
  const auto strict = test::makePlugin<MotionConstraint>("cbracket", "{max_deviation: 0.2}",
                                                         nullptr, arm.get(), ik.get());
  EXPECT_FALSE(strict->admissible(at(0.30, 0.00, -M_PI / 2), at(0.3064, -0.01, -M_PI / 2)));
}

}  // namespace
}  // namespace manip

// The planar3_analytic_ik plugin's 3-D goals (solvePose): a goal at the tool's height, turned
// from the tool's orientation only about +z, is solved, and the arm model's forward kinematics
// (the independent fact) reaches it; any other goal is one a planar arm cannot take.
#include <gtest/gtest.h>

#include <random>

#include "test_support.hpp"

namespace manip {
namespace {

class Planar3Pose : public ::testing::Test {
 protected:
  Planar3Pose()
      : arm_(test::loadArm()),
        ik_(test::makePlugin<IkSolver>("planar3_analytic_ik", "{}", nullptr, arm_.get())) {}

  JointVector randomConfiguration(std::mt19937& rng) const {
    JointVector q(arm_->dof());
    for (int j = 0; j < arm_->dof(); ++j)
      q[j] = std::uniform_real_distribution<double>(arm_->joints()[j].lower,
                                                    arm_->joints()[j].upper)(rng);
    return q;
  }

  static PoseGoal poseOf(const Eigen::Isometry3d& tool) {
    return {tool.translation(), Eigen::Quaterniond(tool.linear()), false};
  }

  std::unique_ptr<ArmModel> arm_;
  std::unique_ptr<IkSolver> ik_;
};

TEST_F(Planar3Pose, GoalsTurnedAboutZAreSolvedAndTheSeedsBranchComesFirst) {
  std::mt19937 rng(21);
  IkSolutions out;
  for (int i = 0; i < 1000; ++i) {
    const JointVector q0 = randomConfiguration(rng);
    const PoseGoal goal = poseOf(arm_->toolFrame(q0));
    ik_->solvePose(goal, q0, out);
    ASSERT_GT(out.count, 0) << "q0 = " << q0.transpose();
    EXPECT_LT((out.q[0] - q0).cwiseAbs().maxCoeff(), 1e-7) << "q0 = " << q0.transpose();
    for (int s = 0; s < out.count; ++s) {
      const Eigen::Isometry3d reached = arm_->toolFrame(out.q[s]);
      EXPECT_LT((reached.translation() - goal.position).norm(), 1e-9);
      EXPECT_LT(Eigen::Quaterniond(reached.linear()).angularDistance(goal.orientation), 1e-9);
    }
  }
}

TEST_F(Planar3Pose, AGoalBuiltFromAHeadingIsReachedWithIt) {
  const JointVector zero = JointVector::Zero(arm_->dof());
  const Eigen::Isometry3d at_zero = arm_->toolFrame(zero);
  std::mt19937 rng(22);
  const Eigen::Isometry3d tool = arm_->toolFrame(randomConfiguration(rng));
  const double turn = std::atan2(tool.linear()(1, 0), tool.linear()(0, 0)) -
                      std::atan2(at_zero.linear()(1, 0), at_zero.linear()(0, 0));
  PoseGoal goal;
  goal.position = tool.translation();
  goal.orientation =
      Eigen::AngleAxisd(turn, Eigen::Vector3d::UnitZ()) * Eigen::Quaterniond(at_zero.linear());
  IkSolutions out;
  ik_->solvePose(goal, zero, out);
  ASSERT_GT(out.count, 0);
  const Eigen::Isometry3d reached = arm_->toolFrame(out.q[0]);
  EXPECT_LT((reached.translation() - goal.position).norm(), 1e-9);
  EXPECT_LT(Eigen::Quaterniond(reached.linear()).angularDistance(goal.orientation), 1e-9);
}

TEST_F(Planar3Pose, GoalsAPlanarArmCannotTakeAreUnsupported) {
  std::mt19937 rng(23);
  const JointVector q0 = randomConfiguration(rng);
  const PoseGoal reachable = poseOf(arm_->toolFrame(q0));
  IkSolutions out;
  PoseGoal tilted = reachable;
  tilted.orientation = Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitX()) * reachable.orientation;
  ik_->solvePose(tilted, q0, out);
  EXPECT_EQ(out.count, 0);
  EXPECT_EQ(out.failure, IkFailure::unsupported_goal);
  PoseGoal higher = reachable;
  higher.position.z() += 0.01;
  ik_->solvePose(higher, q0, out);
  EXPECT_EQ(out.count, 0);
  EXPECT_EQ(out.failure, IkFailure::unsupported_goal);
  PoseGoal position_only = reachable;
  position_only.position_only = true;
  ik_->solvePose(position_only, q0, out);
  EXPECT_EQ(out.count, 0);
  EXPECT_EQ(out.failure, IkFailure::unsupported_goal);
  PoseGoal invalid = reachable;
  invalid.position.x() = std::nan("");
  ik_->solvePose(invalid, q0, out);
  EXPECT_EQ(out.count, 0);
  EXPECT_EQ(out.failure, IkFailure::invalid_target);
}

}  // namespace
}  // namespace manip

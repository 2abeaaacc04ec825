// The planar3_analytic_ik plugin against forward kinematics, its independent fact.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <random>

#include "test_support.hpp"

namespace manip {
namespace {

PlanarPose toolPose(const ArmModel& arm, const JointVector& q) {
  const Eigen::Isometry3d t = arm.toolFrame(q);
  return {t.translation().x(), t.translation().y(), std::atan2(t.linear()(1, 0), t.linear()(0, 0))};
}

JointVector randomConfiguration(const ArmModel& arm, std::mt19937& rng) {
  JointVector q(arm.dof());
  for (int j = 0; j < arm.dof(); ++j)
    q[j] =
        std::uniform_real_distribution<double>(arm.joints()[j].lower, arm.joints()[j].upper)(rng);
  return q;
}

// For random configurations inside the limits: every IK answer reproduces the pose under FK
// and lies inside the limits, and the configuration we started from is among the answers.
void checkRoundTrip(const ArmModel& arm, const IkSolver& ik, int samples, unsigned seed) {
  std::mt19937 rng(seed);
  IkSolutions solutions;
  int both_branches = 0;
  for (int i = 0; i < samples; ++i) {
    const JointVector q = randomConfiguration(arm, rng);
    const PlanarPose pose = toolPose(arm, q);
    ik.solve(pose, solutions);
    ASSERT_GT(solutions.count, 0) << "no solution for a reachable pose, q = " << q.transpose();
    bool found_start = false;
    for (int s = 0; s < solutions.count; ++s) {
      const JointVector& answer = solutions.q[s];
      const PlanarPose reached = toolPose(arm, answer);
      EXPECT_NEAR(reached.x, pose.x, 1e-9);
      EXPECT_NEAR(reached.y, pose.y, 1e-9);
      EXPECT_NEAR(wrapAngle(reached.heading - pose.heading), 0.0, 1e-9);
      for (int j = 0; j < arm.dof(); ++j) {
        EXPECT_GE(answer[j], arm.joints()[j].lower);
        EXPECT_LE(answer[j], arm.joints()[j].upper);
      }
      found_start = found_start || (answer - q).cwiseAbs().maxCoeff() < 1e-7;
    }
    EXPECT_TRUE(found_start) << "the original configuration is missing, q = " << q.transpose();
    both_branches += solutions.count >= 2 && solutions.branch[0] != solutions.branch[1];
  }
  EXPECT_GT(both_branches, samples / 10) << "elbow-up and elbow-down were rarely both found";
}

TEST(Planar3Ik, HandEyeRoundTripOverTenThousandPoses) {
  const auto arm = test::loadArm();
  const auto ik = test::makePlugin<IkSolver>("planar3_analytic_ik", "{}", nullptr, arm.get());
  checkRoundTrip(*arm, *ik, 10000, 7);
}

TEST(Planar3Ik, BothBranchesAreMirrorImages) {
  const auto arm = test::loadArm();
  const auto ik = test::makePlugin<IkSolver>("planar3_analytic_ik", "{}", nullptr, arm.get());
  IkSolutions solutions;
  ik->solve({0.30, -0.20, -0.5}, solutions);
  ASSERT_EQ(solutions.count, 2);
  EXPECT_EQ(solutions.branch[0], 1);
  EXPECT_EQ(solutions.branch[1], -1);
  EXPECT_NEAR(solutions.q[0][1], -solutions.q[1][1], 1e-12);
}

TEST(Planar3Ik, FullStretchHasOneSolution) {
  const auto arm = test::loadArm();
  const auto ik = test::makePlugin<IkSolver>("planar3_analytic_ik", "{}", nullptr, arm.get());
  IkSolutions solutions;
  ik->solve({0.217 + 0.186 + 0.0797, 0.0, 0.0}, solutions);
  ASSERT_EQ(solutions.count, 1);
  EXPECT_EQ(solutions.branch[0], 0);
  EXPECT_LT(solutions.q[0].cwiseAbs().maxCoeff(), 1e-6);
}

TEST(Planar3Ik, SolutionAtTheJointLimit) {
  const auto arm = test::loadArm();
  const auto ik = test::makePlugin<IkSolver>("planar3_analytic_ik", "{}", nullptr, arm.get());
  JointVector q(3);
  q << arm->joints()[0].upper, 0.3, arm->joints()[2].lower;
  IkSolutions solutions;
  ik->solve(toolPose(*arm, q), solutions);
  bool found = false;
  for (int s = 0; s < solutions.count; ++s) found |= (solutions.q[s] - q).norm() < 1e-9;
  EXPECT_TRUE(found);
}

TEST(Planar3Ik, UnreachableTargetsSayWhy) {
  const auto arm = test::loadArm();
  const auto ik = test::makePlugin<IkSolver>("planar3_analytic_ik", "{}", nullptr, arm.get());
  IkSolutions solutions;
  ik->solve({1.0, 0.0, 0.0}, solutions);
  EXPECT_EQ(solutions.count, 0);
  EXPECT_EQ(solutions.failure, IkFailure::too_far);
  ik->solve({0.0797, 0.0, 0.0}, solutions);  // the wrist would sit on the shoulder
  EXPECT_EQ(solutions.failure, IkFailure::too_close);
  ik->solve({-0.30, 0.0, M_PI}, solutions);  // behind the mast: the shoulder cannot turn that far
  EXPECT_EQ(solutions.count, 0);
  EXPECT_EQ(solutions.failure, IkFailure::joint_limits);
  ik->solve({std::nan(""), 0.0, 0.0}, solutions);
  EXPECT_EQ(solutions.failure, IkFailure::invalid_target);
}

TEST(Planar3Ik, RelaxedHeadingFindsTheNearestFeasibleHeading) {
  const auto arm = test::loadArm();
  const auto ik = test::makePlugin<IkSolver>("planar3_analytic_ik", "{}", nullptr, arm.get());
  // Near full stretch only headings close to the radial direction are reachable.
  const PlanarPose target{0.45, 0.0, 1.2};
  IkSolutions solutions;
  ik->solve(target, solutions);
  ASSERT_EQ(solutions.count, 0);
  const double step = 0.05;
  const double heading = ik->solveRelaxedHeading(target, step, M_PI, solutions);
  ASSERT_GT(solutions.count, 0);
  EXPECT_NEAR(toolPose(*arm, solutions.q[0]).heading, heading, 1e-9);
  // One step nearer the preferred heading there is no solution.
  IkSolutions nearer;
  const double closer = heading + (heading < target.heading ? step : -step);
  ik->solve({target.x, target.y, closer}, nearer);
  EXPECT_EQ(nearer.count, 0);
  // Nothing at all within a small window: the reason of the exact heading is kept.
  ik->solveRelaxedHeading({1.0, 0.0, 0.0}, step, 0.2, solutions);
  EXPECT_EQ(solutions.count, 0);
  EXPECT_EQ(solutions.failure, IkFailure::too_far);
}

// Another planar 3R arm: other lengths, a bent zero pose, one axis along -z, a tool frame
// turned against the last link, and limits wider than pi so wrapped solutions count.
const char* kOtherArm = R"(<?xml version="1.0"?>
<robot name="other">
  <link name="base"/>
  <joint name="a" type="revolute"><parent link="base"/><child link="l1"/>
    <origin xyz="0.05 -0.02 0.1" rpy="0 0 0.3"/><axis xyz="0 0 1"/>
    <limit lower="-3.6" upper="3.6" effort="1" velocity="1"/></joint>
  <link name="l1"/>
  <joint name="b" type="revolute"><parent link="l1"/><child link="l2"/>
    <origin xyz="0.3 0.05 0" rpy="0 0 -0.4"/><axis xyz="0 0 -1"/>
    <limit lower="-2.5" upper="2.5" effort="1" velocity="1"/></joint>
  <link name="l2"/>
  <joint name="c" type="revolute"><parent link="l2"/><child link="l3"/>
    <origin xyz="0.2 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-3.4" upper="3.4" effort="1" velocity="1"/></joint>
  <link name="l3"/>
  <joint name="t" type="fixed"><parent link="l3"/><child link="tool"/>
    <origin xyz="0.1 0.02 0" rpy="0 0 0.5"/></joint>
  <link name="tool"/>
</robot>
)";

TEST(Planar3Ik, AnyPlanarThreeLinkArmFromItsUrdf) {
  test::TempDir dir;
  const auto arm = test::loadArm(dir.write("other.urdf", kOtherArm), "base", "tool");
  const auto ik = test::makePlugin<IkSolver>("planar3_analytic_ik", "{}", nullptr, arm.get());
  checkRoundTrip(*arm, *ik, 3000, 11);
}

TEST(Planar3Ik, WrappedSolutionsInsideWideLimits) {
  test::TempDir dir;
  const auto arm = test::loadArm(dir.write("other.urdf", kOtherArm), "base", "tool");
  const auto ik = test::makePlugin<IkSolver>("planar3_analytic_ik", "{}", nullptr, arm.get());
  JointVector q(3);
  q << 3.0, 0.7, -1.0;
  IkSolutions solutions;
  ik->solve(toolPose(*arm, q), solutions);
  int wrapped = 0;
  for (int s = 0; s < solutions.count; ++s)
    wrapped += std::abs(solutions.q[s][0] - (3.0 - 2 * M_PI)) < 1e-9;
  EXPECT_GE(wrapped, 1) << "q1 - 2pi = " << 3.0 - 2 * M_PI << " fits the limits of +-3.6";
}

TEST(Planar3Ik, RefusesArmsThatAreNotPlanarThreeLink) {
  test::TempDir dir;
  std::string tilted = kOtherArm;
  tilted.replace(tilted.find("<axis xyz=\"0 0 -1\"/>"), 20, "<axis xyz=\"0 1 0\"/> ");
  const auto arm = test::loadArm(dir.write("tilted.urdf", tilted), "base", "tool");
  EXPECT_THROW(test::makePlugin<IkSolver>("planar3_analytic_ik", "{}", nullptr, arm.get()), Error);
  const auto two_joints = test::loadArm(dir.write("other.urdf", kOtherArm), "base", "l2");
  try {
    test::makePlugin<IkSolver>("planar3_analytic_ik", "{}", nullptr, two_joints.get());
    FAIL();
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("exactly 3 joints; this arm has 2"));
  }
}

}  // namespace
}  // namespace manip

// The kdl_ik plugin (numeric spatial IK on KDL) against independent facts: the arm model's own
// forward kinematics (urdf_arm's, which shares no code with KDL) and the joint limits. Also the
// planar3_analytic_ik plugin's 3-D goals (solvePose), checked the same way.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <kdl/chainfksolverpos_recursive.hpp>

#include <random>

#include "kdl_chain.hpp"
#include "manip/robot.hpp"
#include "manip/testing/setup.hpp"
#include "random_serial_arm.hpp"
#include "test_support.hpp"

namespace manip {
namespace {

using ::testing::HasSubstr;

constexpr double kPositionTolerance = 1e-6;     // m
constexpr double kOrientationTolerance = 1e-5;  // rad
// Bounded by attempts, not time, so that counts do not depend on the machine's speed.
const std::string kCountedSearch = "{timeout: 10, max_attempts: 60, max_solutions: 1}";

std::string sixAxisUrdf() { return (test::sourceDir() / "robots/six_axis/six_axis.urdf").string(); }

std::unique_ptr<ArmModel> sixAxis() { return test::loadArm(sixAxisUrdf(), "base_link", "tool0"); }

using testing::randomConfiguration;

PoseGoal poseOf(const Eigen::Isometry3d& tool, bool position_only = false) {
  return {tool.translation(), Eigen::Quaterniond(tool.linear()), position_only};
}

// Every solution reaches the goal under the arm model's FK and lies inside the limits.
void expectSolutionsReach(const ArmModel& arm, const PoseGoal& goal, const IkSolutions& out) {
  for (int s = 0; s < out.count; ++s) {
    const JointVector& q = out.q[s];
    ASSERT_EQ(q.size(), arm.dof());
    const Eigen::Isometry3d reached = arm.toolFrame(q);
    EXPECT_LE((reached.translation() - goal.position).norm(), kPositionTolerance);
    if (!goal.position_only) {
      EXPECT_LE(Eigen::Quaterniond(reached.linear()).angularDistance(goal.orientation),
                kOrientationTolerance);
    }
    for (int j = 0; j < arm.dof(); ++j) {
      EXPECT_GE(q[j], arm.joints()[j].lower) << "joint " << j;
      EXPECT_LE(q[j], arm.joints()[j].upper) << "joint " << j;
    }
  }
}

// Solves the FK of `samples` random configurations, each from an unrelated random seed;
// returns how many were solved.
int roundTrip(const ArmModel& arm, const IkSolver& ik, int samples, unsigned seed,
              bool position_only = false) {
  std::mt19937 rng(seed);
  IkSolutions out;
  int solved = 0;
  for (int i = 0; i < samples; ++i) {
    const PoseGoal goal = poseOf(arm.toolFrame(randomConfiguration(arm, rng)), position_only);
    ik.solvePose(goal, randomConfiguration(arm, rng), out);
    expectSolutionsReach(arm, goal, out);
    solved += out.count > 0;
    if (out.count == 0) {
      EXPECT_NE(out.failure, IkFailure::none);
    }
  }
  return solved;
}

// The KDL chain the plugin builds, against the arm model's own kinematics.
void expectChainMatchesArm(const ArmModel& arm, unsigned seed) {
  const KDL::Chain chain = kdl_ik::chainOf(arm);
  ASSERT_EQ(static_cast<int>(chain.getNrOfJoints()), arm.dof());
  KDL::ChainFkSolverPos_recursive fk(chain);
  std::mt19937 rng(seed);
  KDL::JntArray q_kdl(chain.getNrOfJoints());
  for (int i = 0; i < 200; ++i) {
    const JointVector q = randomConfiguration(arm, rng);
    for (int j = 0; j < arm.dof(); ++j) q_kdl(static_cast<unsigned>(j)) = q[j];
    KDL::Frame frame;
    ASSERT_GE(fk.JntToCart(q_kdl, frame), 0);
    const Eigen::Isometry3d expected = arm.toolFrame(q);
    for (int r = 0; r < 3; ++r) {
      EXPECT_NEAR(frame.p(r), expected.translation()[r], 1e-12);
      for (int c = 0; c < 3; ++c) EXPECT_NEAR(frame.M(r, c), expected.linear()(r, c), 1e-12);
    }
  }
}

TEST(KdlIk, ChainMatchesTheArmModelsToolFrame) {
  expectChainMatchesArm(*sixAxis(), 1);
  test::TempDir dir;
  for (unsigned seed : {1u, 2u}) {
    const std::string urdf =
        dir.write("arm" + std::to_string(seed) + ".urdf", test::randomSerialArmUrdf({7, seed}));
    expectChainMatchesArm(*test::loadArm(urdf, "base", "tool"), seed);
  }
}

TEST(KdlIk, SixAxisSolvesReachablePosesAndEveryAnswerReachesTheGoal) {
  const auto arm = sixAxis();
  const auto ik = test::makePlugin<IkSolver>("kdl_ik", kCountedSearch, nullptr, arm.get());
  EXPECT_GE(roundTrip(*arm, *ik, 1000, 11), 990);
}

TEST(KdlIk, PositionOnlyGoalsLeaveTheOrientationFree) {
  const auto arm = sixAxis();
  const auto ik = test::makePlugin<IkSolver>("kdl_ik", kCountedSearch, nullptr, arm.get());
  EXPECT_GE(roundTrip(*arm, *ik, 300, 12, true), 297);
  // A position-only goal whose orientation is not even a rotation (a zero quaternion) is reached.
  std::mt19937 rng(3);
  const JointVector q = randomConfiguration(*arm, rng);
  PoseGoal goal = poseOf(arm->toolFrame(q), true);
  goal.orientation = Eigen::Quaterniond(0.0, 0.0, 0.0, 0.0);  // ignored: position only
  IkSolutions out;
  ik->solvePose(goal, q, out);
  ASSERT_GT(out.count, 0);
  expectSolutionsReach(*arm, goal, out);
}

TEST(KdlIk, TheSeedsBranchComesFirst) {
  const auto arm = sixAxis();
  const auto ik = test::makePlugin<IkSolver>("kdl_ik", "{max_solutions: 8}", nullptr, arm.get());
  std::mt19937 rng(5);
  IkSolutions out;
  for (int i = 0; i < 100; ++i) {
    const JointVector q0 = randomConfiguration(*arm, rng);
    const PoseGoal goal = poseOf(arm->toolFrame(q0));
    ik->solvePose(goal, q0, out);
    ASSERT_GT(out.count, 0);
    EXPECT_LT((out.q[0] - q0).cwiseAbs().maxCoeff(), 1e-6) << "q0 = " << q0.transpose();
    expectSolutionsReach(*arm, goal, out);
  }
}

TEST(KdlIk, FindsDistinctSolutions) {
  const auto arm = sixAxis();
  const auto ik = test::makePlugin<IkSolver>(
      "kdl_ik", "{timeout: 10, max_attempts: 200, max_solutions: 8}", nullptr, arm.get());
  std::mt19937 rng(6);
  IkSolutions out;
  int several = 0;
  for (int i = 0; i < 20; ++i) {
    const JointVector q0 = randomConfiguration(*arm, rng);
    const PoseGoal goal = poseOf(arm->toolFrame(q0));
    ik->solvePose(goal, randomConfiguration(*arm, rng), out);
    expectSolutionsReach(*arm, goal, out);
    for (int a = 0; a < out.count; ++a)
      for (int b = a + 1; b < out.count; ++b)
        EXPECT_GT((out.q[a] - out.q[b]).cwiseAbs().maxCoeff(), 1e-4);
    several += out.count >= 4;
  }
  // A UR5 pose away from singularities has 8 solutions (each joint within one turn here).
  EXPECT_GE(several, 15);
}

TEST(KdlIk, UnreachableAndInvalidGoalsSayWhy) {
  const auto arm = sixAxis();
  const auto ik = test::makePlugin<IkSolver>("kdl_ik", "{}", nullptr, arm.get());
  const JointVector seed = JointVector::Zero(6);
  IkSolutions out;
  ik->solvePose({Eigen::Vector3d(3.0, 0.0, 0.0), Eigen::Quaterniond::Identity(), false}, seed, out);
  EXPECT_EQ(out.count, 0);
  EXPECT_EQ(out.failure, IkFailure::too_far);
  // Inside the bound of the summed link lengths, but beyond the stretched arm (its offsets
  // stand across the links): no run can converge.
  ik->solvePose({Eigen::Vector3d(0.0, 0.0, 1.10), Eigen::Quaterniond::Identity(), true}, seed, out);
  EXPECT_EQ(out.count, 0);
  EXPECT_EQ(out.failure, IkFailure::not_converged);
  const double nan = std::nan("");
  ik->solvePose({Eigen::Vector3d(nan, 0.0, 0.3), Eigen::Quaterniond::Identity(), false}, seed, out);
  EXPECT_EQ(out.count, 0);
  EXPECT_EQ(out.failure, IkFailure::invalid_target);
  ik->solvePose({Eigen::Vector3d(0.3, 0.0, 0.3), Eigen::Quaterniond(nan, 0, 0, 0), false}, seed,
                out);
  EXPECT_EQ(out.failure, IkFailure::invalid_target);
  ik->solvePose({Eigen::Vector3d(0.3, 0.0, 0.3), Eigen::Quaterniond(0, 0, 0, 0), false}, seed, out);
  EXPECT_EQ(out.failure, IkFailure::invalid_target);
  ik->solve(PlanarPose{0.3, 0.0, 0.0}, out);
  EXPECT_EQ(out.count, 0);
  EXPECT_EQ(out.failure, IkFailure::unsupported_goal);
}

TEST(KdlIk, TheSameCallGivesTheSameAnswer) {
  const auto arm = sixAxis();
  const auto ik = test::makePlugin<IkSolver>(
      "kdl_ik", "{timeout: 10, max_attempts: 40, max_solutions: 6, seed: 7}", nullptr, arm.get());
  std::mt19937 rng(8);
  for (int i = 0; i < 20; ++i) {
    const PoseGoal goal = poseOf(arm->toolFrame(randomConfiguration(*arm, rng)));
    const JointVector seed = JointVector::Zero(3);  // the wrong size: started mid-limits
    IkSolutions first, second;
    ik->solvePose(goal, seed, first);
    ik->solvePose(goal, seed, second);
    ASSERT_EQ(first.count, second.count);
    for (int s = 0; s < first.count; ++s) EXPECT_EQ(first.q[s], second.q[s]);
    expectSolutionsReach(*arm, goal, first);
  }
}

TEST(KdlIk, BadParametersNameTheKey) {
  const auto arm = sixAxis();
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"{timeout: 0}", "'timeout' must be at least"},
      {"{timeout: .nan}", "timeout"},
      {"{max_solutions: 0}", "'max_solutions' must be at least 1 and at most 16"},
      {"{max_solutions: 17}", "'max_solutions' must be at least 1 and at most 16"},
      {"{max_attempts: 0}", "'max_attempts' must be at least 1"},
      {"{max_iterations: 0}", "'max_iterations' must be at least 1"},
      {"{seed: -1}", "'seed' must not be negative"},
      {"{max_solution: 4}", "max_solution"},
  };
  for (const auto& [yaml, message] : cases) {
    SCOPED_TRACE(yaml);
    try {
      test::makePlugin<IkSolver>("kdl_ik", yaml, nullptr, arm.get());
      ADD_FAILURE() << "accepted";
    } catch (const ConfigError& e) {
      EXPECT_THAT(e.what(), HasSubstr(message));
    }
  }
  EXPECT_THROW(test::makePlugin<IkSolver>("kdl_ik", "{}"), Error);  // no arm model
}

// The shipped config names kdl_ik, with its defaults.
TEST(KdlIk, TheSixAxisConfigLoadsIt) {
  const auto robot =
      Robot::load((test::sourceDir() / "config/six_axis_sim.yaml").string(), RobotUse::planning);
  EXPECT_EQ(robot->pluginName("ik_solver"), "kdl_ik");
  std::mt19937 rng(9);
  const JointVector q0 = randomConfiguration(robot->arm(), rng);
  const PoseGoal goal = poseOf(robot->arm().toolFrame(q0));
  IkSolutions out;
  robot->ik().solvePose(goal, q0, out);
  ASSERT_GT(out.count, 0);
  expectSolutionsReach(robot->arm(), goal, out);
}

// Random 6R and 7R arms, each set up by a generated URDF and config alone.
class KdlIkRandomArm : public ::testing::TestWithParam<test::RandomArmSpec> {};

TEST_P(KdlIkRandomArm, SolvesReachablePoses) {
  test::TempDir dir;
  dir.write("arm.urdf", test::randomSerialArmUrdf(GetParam()));
  const std::string config =
      dir.write("arm.yaml",
                "robot: { urdf: arm.urdf, base_link: base, tool_link: tool }\n"
                "plugins:\n"
                "  arm_model: { plugin: urdf_arm }\n"
                "  ik_solver: { plugin: kdl_ik, timeout: 10, max_attempts: 100,"
                " max_solutions: 1 }\n"
                "  collision_world: { plugin: bullet_collision }\n"
                "  planner: { plugin: rrt_connect }\n");
  const auto robot = Robot::load(config, RobotUse::planning);
  EXPECT_GE(roundTrip(robot->arm(), robot->ik(), 300, GetParam().seed), 297);
  EXPECT_GE(roundTrip(robot->arm(), robot->ik(), 100, GetParam().seed + 100, true), 99);
}

INSTANTIATE_TEST_SUITE_P(Arms, KdlIkRandomArm,
                         ::testing::Values(test::RandomArmSpec{6, 1}, test::RandomArmSpec{6, 2},
                                           test::RandomArmSpec{6, 3}, test::RandomArmSpec{7, 4},
                                           test::RandomArmSpec{7, 5}),
                         [](const auto& info) {
                           return std::to_string(info.param.joints) + "R_seed" +
                                  std::to_string(info.param.seed);
                         });

}  // namespace
}  // namespace manip

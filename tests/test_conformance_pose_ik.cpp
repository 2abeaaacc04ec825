// The pose IK conformance suite (manip/testing/pose_ik_suite.hpp) run against the first-party
// IK solvers' 3-D goals, and shown to reject deliberately wrong implementations: each toy below
// breaks one promise, and the check for that promise must fail on it (while the suite stays
// green on the honest toys). The rest of the kit is in test_conformance.cpp.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>

#include "manip/testing/pose_ik_suite.hpp"
#include "test_support.hpp"

namespace {

using manip::Plugin;
using manip::Robot;
using manip::testing::Setup;
using manip::testing::SetupName;

std::string config(const std::string& relative) {
  return (manip::test::sourceDir() / relative).string();
}
const std::string kSim = config("config/handeye_sim.yaml");  // planar3_analytic_ik
const std::string kSixAxis = config("tests/config/six_axis_counted_ik.yaml");  // kdl_ik
const std::string kLongArm = config("tests/config/long_arm.yaml");             // another 3R arm

// An IK solver wrapping a real one, its 3-D goals with one promise broken on request.
class ToyPoseIk : public manip::IkSolver {
 public:
  enum class Flaw {
    none,
    unsorted,             // the solutions in reverse order
    drops_seed,           // the solution nearest the seed left out
    off_goal,             // solves for a goal 0.1 mm off in x
    stale,                // keeps the previous solutions when it finds none
    ignores_limits,       // adds a solution one turn further on joint 0
    flaky_position_only,  // declines every other position-only goal as unsupported_goal
    nondeterministic,     // every other call leaves out the farthest solution
  };
  ToyPoseIk(const manip::IkSolver& inner, Flaw flaw) : inner_(inner), flaw_(flaw) {}

  void solve(const manip::PlanarPose& tool, manip::IkSolutions& out) const override {
    inner_.solve(tool, out);
  }

  void solvePose(const manip::PoseGoal& goal, const manip::JointVector& seed,
                 manip::IkSolutions& out) const override {
    const bool odd_call = calls_++ % 2 == 1;
    if (flaw_ == Flaw::flaky_position_only && goal.position_only && odd_call) {
      out.count = 0;
      out.failure = manip::IkFailure::unsupported_goal;
      return;
    }
    const manip::IkSolutions before = out;
    manip::PoseGoal asked = goal;
    if (flaw_ == Flaw::off_goal) asked.position.x() += 1e-4;
    inner_.solvePose(asked, seed, out);
    if (flaw_ == Flaw::stale && out.count == 0) {
      const manip::IkFailure failure = out.failure;
      out = before;
      out.failure = failure;
    }
    if (flaw_ == Flaw::unsorted) {
      std::reverse(out.q.begin(), out.q.begin() + out.count);
      std::reverse(out.branch.begin(), out.branch.begin() + out.count);
    }
    if (flaw_ == Flaw::drops_seed && out.count > 0) {
      std::rotate(out.q.begin(), out.q.begin() + 1, out.q.begin() + out.count);
      std::rotate(out.branch.begin(), out.branch.begin() + 1, out.branch.begin() + out.count);
      if (--out.count == 0) out.failure = manip::IkFailure::not_converged;
    }
    if (flaw_ == Flaw::ignores_limits && out.count > 0 && out.count < out.kCapacity) {
      out.q[out.count] = out.q[0];  // the same pose, one turn further on joint 0
      out.q[out.count][0] += 2 * M_PI;
      out.branch[out.count] = out.branch[0];
      ++out.count;
    }
    if (flaw_ == Flaw::nondeterministic && odd_call && out.count > 1) --out.count;
  }

 private:
  const manip::IkSolver& inner_;
  Flaw flaw_;
  mutable int calls_ = 0;
};

std::function<std::unique_ptr<Plugin>(Robot&)> toyPoseIk(ToyPoseIk::Flaw flaw) {
  return [flaw](Robot& robot) { return std::make_unique<ToyPoseIk>(robot.ik(), flaw); };
}

}  // namespace

// The first-party solvers, through their configs; the prefix is in lower case so that
// `ctest -R conformance` selects these tests.
using manip::testing::PoseIkSolverConformance;
INSTANTIATE_TEST_SUITE_P(
    conformance, PoseIkSolverConformance,
    ::testing::Values(Setup{"kdl_ik_six_axis", kSixAxis}, Setup{"planar3", kSim},
                      Setup{"planar3_long_arm", kLongArm},
                      Setup{"honest_toy_pose_ik", kSim, toyPoseIk(ToyPoseIk::Flaw::none)}),
    SetupName());

namespace manip::testing {
namespace {

using ::testing::HasSubstr;

// Each toy breaks one promise; the check for it fails, with the reason in its message. The
// toys wrap the planar solver (two branches, exact) or, for position-only goals, kdl_ik.
class conformance_pose_ik_kit : public ::testing::Test {
 protected:
  using Flaw = ToyPoseIk::Flaw;
  std::unique_ptr<Robot> planar = Robot::load(kSim);
  std::unique_ptr<Robot> six_axis = Robot::load(kSixAxis);
  ToyPoseIk toy(Flaw flaw) const { return ToyPoseIk(planar->ik(), flaw); }
  ToyPoseIk toySixAxis(Flaw flaw) const { return ToyPoseIk(six_axis->ik(), flaw); }
};

TEST_F(conformance_pose_ik_kit, HonestToysPassEveryCheck) {
  for (const auto* robot : {planar.get(), six_axis.get()}) {
    const ToyPoseIk ik(robot->ik(), Flaw::none);
    EXPECT_TRUE(checkPoseIkRoundTrip(ik, robot->arm(), 50));
    EXPECT_TRUE(checkPoseIkOrdering(ik, robot->arm(), 20));
    EXPECT_TRUE(checkPoseIkPositionOnly(ik, robot->arm(), 20));
    EXPECT_TRUE(checkPoseIkUnreachable(ik, robot->arm()));
    EXPECT_TRUE(checkPoseIkNonFinite(ik, robot->arm()));
    EXPECT_TRUE(checkPoseIkDeterministic(ik, robot->arm(), 10));
  }
}

TEST_F(conformance_pose_ik_kit, RejectsAPoseIkSolverReturningSolutionsUnsorted) {
  const ::testing::AssertionResult result = checkPoseIkOrdering(toy(Flaw::unsorted), planar->arm());
  EXPECT_FALSE(result);
  EXPECT_THAT(result.message(), HasSubstr("nearer than solution 0"));
}

TEST_F(conformance_pose_ik_kit, RejectsAPoseIkSolverDroppingTheSeedsOwnSolution) {
  const ToyPoseIk ik = toy(Flaw::drops_seed);
  EXPECT_TRUE(checkPoseIkOrdering(ik, planar->arm(), 20));  // what it returns is right
  const ::testing::AssertionResult result = checkPoseIkRoundTrip(ik, planar->arm(), 50);
  EXPECT_FALSE(result);
  EXPECT_THAT(result.message(), HasSubstr("must be"));
}

TEST_F(conformance_pose_ik_kit, RejectsAPoseIkSolverOffTheGoalByATenthOfAMillimetre) {
  const ::testing::AssertionResult result =
      checkPoseIkRoundTrip(toy(Flaw::off_goal), planar->arm(), 50);
  EXPECT_FALSE(result);
  EXPECT_THAT(result.message(), HasSubstr("0.0001 m and"));
  const ::testing::AssertionResult position =
      checkPoseIkPositionOnly(toySixAxis(Flaw::off_goal), six_axis->arm(), 20);
  EXPECT_FALSE(position);
  EXPECT_THAT(position.message(), HasSubstr("rad off"));
}

TEST_F(conformance_pose_ik_kit, RejectsAPoseIkSolverKeepingStaleSolutions) {
  const ToyPoseIk ik = toy(Flaw::stale);
  EXPECT_TRUE(checkPoseIkRoundTrip(ik, planar->arm(), 50));  // right where it finds any
  const ::testing::AssertionResult far = checkPoseIkUnreachable(ik, planar->arm());
  EXPECT_FALSE(far);
  EXPECT_THAT(far.message(), HasSubstr("a goal 100 m away"));
  const ::testing::AssertionResult nan = checkPoseIkNonFinite(ik, planar->arm());
  EXPECT_FALSE(nan);
  EXPECT_THAT(nan.message(), HasSubstr("the non-finite goal"));
}

TEST_F(conformance_pose_ik_kit, RejectsAPoseIkSolverIgnoringJointLimits) {
  const ::testing::AssertionResult result =
      checkPoseIkRoundTrip(toy(Flaw::ignores_limits), planar->arm(), 50);
  EXPECT_FALSE(result);
  EXPECT_THAT(result.message(), HasSubstr("outside the joint limits"));
  EXPECT_FALSE(checkPoseIkRoundTrip(toySixAxis(Flaw::ignores_limits), six_axis->arm(), 20));
}

TEST_F(conformance_pose_ik_kit, RejectsAPoseIkSolverDecliningSomePositionOnlyGoals) {
  const ToyPoseIk ik = toySixAxis(Flaw::flaky_position_only);
  EXPECT_TRUE(checkPoseIkRoundTrip(ik, six_axis->arm(), 20));  // full poses are fine
  const ::testing::AssertionResult result = checkPoseIkPositionOnly(ik, six_axis->arm(), 20);
  EXPECT_FALSE(result);
  EXPECT_THAT(result.message(), HasSubstr("a solver takes all or none"));
}

TEST_F(conformance_pose_ik_kit, RejectsAPoseIkSolverWhoseAnswersChange) {
  const ToyPoseIk ik = toy(Flaw::nondeterministic);
  EXPECT_TRUE(checkPoseIkOrdering(ik, planar->arm(), 20));  // every answer is right
  const ::testing::AssertionResult result = checkPoseIkDeterministic(ik, planar->arm());
  EXPECT_FALSE(result);
  EXPECT_THAT(result.message(), HasSubstr("the same call for"));
}

}  // namespace
}  // namespace manip::testing

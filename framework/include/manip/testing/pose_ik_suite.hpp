// Conformance suite for the 3-D goals of the role `ik_solver` (IkSolver::solvePose in
// manip/ik_solver.hpp): what ANY IK solver offering them must do, checked through the interface
// alone, with the robot's arm model (ArmModel::toolFrame) as the reference kinematics.
//  - Round trip: for many joint vectors q within the limits (the home configuration, i.e. the
//    middle of the limits; zero where it lies within them; the corners of the limits; random
//    ones from a fixed seed), solvePose(FK(q) as a full pose, seed q) returns at most
//    IkSolutions::kCapacity solutions, every one within the joint limits and reproducing the
//    pose (position within 1e-6 m, orientation within 1e-5 rad); an empty answer names a
//    failure. At least kPoseIkMinRoundTripFraction of the poses are round-tripped: at least one
//    solution, the first within 1e-6 rad of q (q is a solution and the nearest to itself).
//  - Ordering: the solutions are sorted by their largest joint change from the seed,
//    non-decreasing, for seeds near and far from the goal's own configuration.
//  - Position-only goals (PoseGoal::position_only): every solution reaches the position within
//    1e-6 m, in any orientation, within the limits and sorted; the round-trip fraction holds. A
//    solver may decline them instead (count 0, failure unsupported_goal), but then it declines
//    every one: a solver that answers some and declines others fails.
//  - A goal far out of reach (100 m away) gives no solution and a failure other than `none`,
//    even in an IkSolutions that held solutions before.
//  - A non-finite goal (NaN or infinite position; NaN or infinite quaternion when not
//    position-only) gives no solution and a failure, and does not crash.
//  - Deterministic: the same call gives the same answer (count, failure, solutions, branches),
//    twice in a row and after a call for another goal.
// Usage (see manip/testing/setup.hpp):
//
//   #include <manip/testing/pose_ik_suite.hpp>
//   using manip::testing::PoseIkSolverConformance;
//   INSTANTIATE_TEST_SUITE_P(Mine, PoseIkSolverConformance,
//                            ::testing::Values(manip::testing::Setup{"mine", "my_robot.yaml"}),
//                            manip::testing::SetupName());
//
// A planar solver takes it too: the tool frames of its configurations are at its tool's height,
// turned only about +z, the goals its solvePose takes (it may decline position-only ones).
// Every check is also a function returning an AssertionResult.
#pragma once

#include <limits>

#include "manip/ik_solver.hpp"
#include "manip/testing/setup.hpp"

namespace manip::testing {

inline constexpr double kPoseIkPositionTolerance = 1e-6;     // m
inline constexpr double kPoseIkOrientationTolerance = 1e-5;  // rad
inline constexpr double kPoseIkSeedTolerance = 1e-6;  // rad: the first answer to FK(q) from q
// The share of round trips that must succeed. A numeric solver converges from where it starts
// and gives up after a budget of restarts, so it may miss a few poses (near singularities or
// joint limits) that are reachable; an analytic solver round-trips them all. Misses only: an
// answer that is wrong (off the pose, outside the limits) fails the check on its own.
inline constexpr double kPoseIkMinRoundTripFraction = 0.98;

// The tool frame at q as a goal: a full pose, or its position only.
inline PoseGoal poseGoalAt(const ArmModel& arm, const JointVector& q, bool position_only = false) {
  const Eigen::Isometry3d tool = arm.toolFrame(q);
  return {tool.translation(), Eigen::Quaterniond(tool.linear()), position_only};
}

inline std::string describe(const PoseGoal& goal) {
  std::ostringstream out;
  out.precision(6);
  const Eigen::Vector3d& p = goal.position;
  const Eigen::Quaterniond& o = goal.orientation;
  out << "(x " << p.x() << ", y " << p.y() << ", z " << p.z();
  if (goal.position_only)
    out << ", position only)";
  else
    out << ", quaternion w " << o.w() << " x " << o.x() << " y " << o.y() << " z " << o.z() << ")";
  return out.str();
}

// Why a solution in `out` does not answer `goal` (within the limits, reproducing the pose), or
// "" when all of them do; an empty answer must name a failure.
inline std::string poseIkAnswerProblem(const ArmModel& arm, const PoseGoal& goal,
                                       const IkSolutions& out) {
  std::ostringstream why;
  if (out.count < 0 || out.count > IkSolutions::kCapacity) {
    why << "solvePose returned " << out.count << " solutions";
  } else if (out.count == 0 && out.failure == IkFailure::none) {
    why << "solvePose returned no solution and failure 'none'";
  }
  for (int s = 0; why.str().empty() && s < out.count; ++s) {
    const JointVector& q = out.q[s];
    if (q.size() != arm.dof() || !q.allFinite()) {
      why << "solution " << s << " " << describe(q) << " is not " << arm.dof() << " finite joints";
    } else if (!withinLimits(arm, q)) {
      why << "solution " << s << " " << describe(q) << " is outside the joint limits";
    } else {
      const Eigen::Isometry3d got = arm.toolFrame(q);
      const double position = (got.translation() - goal.position).norm();
      const double turn =
          goal.position_only
              ? 0.0
              : Eigen::Quaterniond(got.linear()).angularDistance(goal.orientation.normalized());
      if (!(position <= kPoseIkPositionTolerance && turn <= kPoseIkOrientationTolerance))
        why << "solution " << s << " " << describe(q) << " reaches the goal " << position
            << " m and " << turn << " rad off";
    }
  }
  return why.str();
}

// Why the solutions in `out` are not sorted by their largest joint change from `seed`, or "".
inline std::string poseIkOrderProblem(const IkSolutions& out, const JointVector& seed) {
  std::ostringstream why;
  for (int s = 1; s < out.count; ++s) {
    const double before = maxNorm(out.q[s - 1], seed), here = maxNorm(out.q[s], seed);
    if (here < before - 1e-12) {
      why << "solution " << s << " " << describe(out.q[s]) << " is " << here
          << " rad from the seed " << describe(seed) << ", nearer than solution " << s - 1 << " at "
          << before << " rad";
      break;
    }
  }
  return why.str();
}

// Joint vectors to round-trip: home (the middle of the limits), zero where it lies within the
// limits, the corners of the limits (up to 256), `random` random ones.
inline std::vector<JointVector> poseIkSamples(const ArmModel& arm, int random, unsigned seed) {
  const int dof = arm.dof();
  std::vector<JointVector> samples{homeConfiguration(arm)};
  if (withinLimits(arm, JointVector::Zero(dof))) samples.push_back(JointVector::Zero(dof));
  if (dof <= 8)
    for (int corner = 0; corner < (1 << dof); ++corner) {
      JointVector q(dof);
      for (int j = 0; j < dof; ++j)
        q[j] = (corner >> j) & 1 ? arm.joints()[j].upper : arm.joints()[j].lower;
      samples.push_back(q);
    }
  std::mt19937 rng(seed);
  for (int s = 0; s < random; ++s) samples.push_back(randomConfiguration(arm, rng));
  return samples;
}

inline ::testing::AssertionResult checkPoseIkRoundTrip(
    const IkSolver& ik, const ArmModel& arm, int samples = 500, unsigned seed = 1,
    double min_fraction = kPoseIkMinRoundTripFraction) {
  return guarded([&]() -> ::testing::AssertionResult {
    const std::vector<JointVector> qs = poseIkSamples(arm, samples, seed);
    int round_trips = 0, solutions = 0;
    std::string first_miss;
    for (const JointVector& q : qs) {
      const PoseGoal goal = poseGoalAt(arm, q);
      IkSolutions out;
      ik.solvePose(goal, q, out);
      const std::string where = "FK" + describe(q) + " = " + describe(goal) + ": ";
      if (const std::string why = poseIkAnswerProblem(arm, goal, out); !why.empty())
        return ::testing::AssertionFailure() << where << why;
      solutions += out.count;
      std::string miss;
      if (out.count == 0)
        miss = "no solution (failure '" + std::string(toString(out.failure)) + "')";
      else if (const double off = maxNorm(out.q[0], q); off > kPoseIkSeedTolerance)
        miss = "the first of " + std::to_string(out.count) + " solutions, " + describe(out.q[0]) +
               ", is " + std::to_string(off) + " rad from the seed's own";
      if (miss.empty())
        ++round_trips;
      else if (first_miss.empty())
        first_miss = where + miss;
    }
    const int total = static_cast<int>(qs.size());
    std::ostringstream summary;
    summary << round_trips << " of " << total << " poses round-tripped, " << solutions
            << " solutions in all, each reproducing its pose";
    if (!first_miss.empty()) summary << "; first miss: " << first_miss;
    if (round_trips < min_fraction * total)
      return ::testing::AssertionFailure()
             << summary.str() << " (at least " << min_fraction * 100 << "% must be)";
    return ::testing::AssertionSuccess() << summary.str();
  });
}

inline ::testing::AssertionResult checkPoseIkOrdering(const IkSolver& ik, const ArmModel& arm,
                                                      int samples = 100, unsigned seed = 2) {
  return guarded([&]() -> ::testing::AssertionResult {
    std::mt19937 rng(seed);
    int several = 0;
    for (int s = 0; s < samples; ++s) {
      const JointVector q = randomConfiguration(arm, rng);
      const PoseGoal goal = poseGoalAt(arm, q);
      for (const JointVector& from : {randomConfiguration(arm, rng), homeConfiguration(arm), q}) {
        IkSolutions out;
        ik.solvePose(goal, from, out);
        std::string why = poseIkAnswerProblem(arm, goal, out);
        if (why.empty()) why = poseIkOrderProblem(out, from);
        if (!why.empty())
          return ::testing::AssertionFailure()
                 << "FK" << describe(q) << " from the seed " << describe(from) << ": " << why;
        several += out.count >= 2;
      }
    }
    return ::testing::AssertionSuccess()
           << 3 * samples << " answers sorted, " << several << " of them with 2 or more solutions";
  });
}

inline ::testing::AssertionResult checkPoseIkPositionOnly(
    const IkSolver& ik, const ArmModel& arm, int samples = 200, unsigned seed = 3,
    double min_fraction = kPoseIkMinRoundTripFraction) {
  return guarded([&]() -> ::testing::AssertionResult {
    std::mt19937 rng(seed);
    int reached = 0, declined = 0;
    for (int s = 0; s < samples; ++s) {
      const JointVector q = randomConfiguration(arm, rng);
      PoseGoal goal = poseGoalAt(arm, q, true);
      // Half a turn about x from the tool's own orientation: to be ignored, not reached.
      goal.orientation = goal.orientation * Eigen::Quaterniond(0.0, 1.0, 0.0, 0.0);
      const JointVector from = s % 2 ? q : randomConfiguration(arm, rng);
      IkSolutions out;
      ik.solvePose(goal, from, out);
      std::string why = poseIkAnswerProblem(arm, goal, out);
      if (why.empty()) why = poseIkOrderProblem(out, from);
      if (out.count == 0 && out.failure == IkFailure::unsupported_goal) ++declined;
      if (out.count > 0) ++reached;
      if (why.empty() && declined > 0 && reached > 0)
        why = "answered " + std::to_string(reached) + " position-only goals but declined " +
              std::to_string(declined) + " as unsupported_goal: a solver takes all or none";
      if (!why.empty())
        return ::testing::AssertionFailure()
               << "the position of FK" << describe(q) << " = " << describe(goal) << " from "
               << describe(from) << ": " << why;
    }
    if (declined == samples)
      return ::testing::AssertionSuccess()
             << "all " << samples << " position-only goals declined (unsupported_goal)";
    if (reached < min_fraction * samples)
      return ::testing::AssertionFailure()
             << "only " << reached << " of " << samples << " reachable position-only goals solved"
             << " (at least " << min_fraction * 100 << "% must be)";
    return ::testing::AssertionSuccess()
           << reached << " of " << samples << " position-only goals reached";
  });
}

// Solves `goal` into `out` after filling it with solutions (its own or, failing that, home).
inline void solveAfterSolutions(const IkSolver& ik, const ArmModel& arm, const PoseGoal& goal,
                                IkSolutions& out) {
  const JointVector home = homeConfiguration(arm);
  ik.solvePose(poseGoalAt(arm, home), home, out);
  if (out.count <= 0 || out.count > IkSolutions::kCapacity) {
    out.q[0] = home;
    out.count = 1;
    out.failure = IkFailure::none;
  }
  ik.solvePose(goal, home, out);
}

// Fails unless every goal in `goals`, solved into an IkSolutions holding solutions, gives none
// and a failure.
inline ::testing::AssertionResult expectNoPoseSolution(const IkSolver& ik, const ArmModel& arm,
                                                       const std::vector<PoseGoal>& goals,
                                                       const std::string& what) {
  for (const PoseGoal& goal : goals) {
    IkSolutions out;
    solveAfterSolutions(ik, arm, goal, out);
    if (out.count != 0 || out.failure == IkFailure::none)
      return ::testing::AssertionFailure()
             << what << " " << describe(goal) << " gave " << out.count << " solutions, failure '"
             << toString(out.failure) << "'";
  }
  return ::testing::AssertionSuccess() << goals.size() << " goals without a solution";
}

inline ::testing::AssertionResult checkPoseIkUnreachable(const IkSolver& ik, const ArmModel& arm) {
  return guarded([&]() -> ::testing::AssertionResult {
    const PoseGoal home = poseGoalAt(arm, homeConfiguration(arm));
    std::vector<PoseGoal> goals;
    for (const Eigen::Vector3d& away : {Eigen::Vector3d(100, 0, 0), Eigen::Vector3d(0, -100, 0),
                                        Eigen::Vector3d(0, 0, 100), Eigen::Vector3d(-60, 60, -60)})
      for (bool position_only : {false, true})
        goals.push_back({home.position + away, home.orientation, position_only});
    return expectNoPoseSolution(ik, arm, goals, "a goal 100 m away");
  });
}

inline ::testing::AssertionResult checkPoseIkNonFinite(const IkSolver& ik, const ArmModel& arm) {
  return guarded([&]() -> ::testing::AssertionResult {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();
    const PoseGoal home = poseGoalAt(arm, homeConfiguration(arm));
    const Eigen::Vector3d p = home.position;
    const Eigen::Quaterniond o = home.orientation;
    std::vector<PoseGoal> goals;
    for (const Eigen::Vector3d& position :
         {Eigen::Vector3d(nan, p.y(), p.z()), Eigen::Vector3d(p.x(), nan, p.z()),
          Eigen::Vector3d(p.x(), p.y(), nan), Eigen::Vector3d(inf, p.y(), p.z()),
          Eigen::Vector3d(p.x(), -inf, p.z()), Eigen::Vector3d(p.x(), p.y(), inf)})
      for (bool position_only : {false, true}) goals.push_back({position, o, position_only});
    for (const Eigen::Quaterniond& orientation :
         {Eigen::Quaterniond(nan, o.x(), o.y(), o.z()),
          Eigen::Quaterniond(o.w(), nan, o.y(), o.z()),
          Eigen::Quaterniond(o.w(), o.x(), o.y(), inf), Eigen::Quaterniond(nan, nan, nan, nan)})
      goals.push_back({p, orientation, false});
    return expectNoPoseSolution(ik, arm, goals, "the non-finite goal");
  });
}

// Why `a` and `b` differ, or "".
inline std::string poseIkDifference(const IkSolutions& a, const IkSolutions& b) {
  std::ostringstream why;
  if (a.count != b.count || (a.count == 0 && a.failure != b.failure)) {
    why << a.count << " solutions (failure '" << toString(a.failure) << "'), then " << b.count
        << " (failure '" << toString(b.failure) << "')";
  } else {
    for (int s = 0; s < a.count && why.str().empty(); ++s)
      if (a.q[s].size() != b.q[s].size() || a.q[s] != b.q[s] || a.branch[s] != b.branch[s])
        why << "solution " << s << " " << describe(a.q[s]) << " (branch " << a.branch[s]
            << "), then " << describe(b.q[s]) << " (branch " << b.branch[s] << ")";
  }
  return why.str();
}

inline ::testing::AssertionResult checkPoseIkDeterministic(const IkSolver& ik, const ArmModel& arm,
                                                           int samples = 25, unsigned seed = 4) {
  return guarded([&]() -> ::testing::AssertionResult {
    std::mt19937 rng(seed);
    const PoseGoal far{
        poseGoalAt(arm, homeConfiguration(arm)).position + Eigen::Vector3d(100, 0, 0),
        Eigen::Quaterniond::Identity(), false};
    for (int s = 0; s < samples; ++s) {
      const JointVector q = randomConfiguration(arm, rng), from = randomConfiguration(arm, rng);
      for (const PoseGoal& goal : {poseGoalAt(arm, q), poseGoalAt(arm, q, true), far}) {
        IkSolutions first, second, third;
        ik.solvePose(goal, from, first);
        ik.solvePose(goal, from, second);
        ik.solvePose(poseGoalAt(arm, from), q, third);  // another goal in between
        ik.solvePose(goal, from, third);
        std::string why = poseIkDifference(first, second);
        if (why.empty()) why = poseIkDifference(first, third);
        if (!why.empty())
          return ::testing::AssertionFailure() << "the same call for " << describe(goal) << " from "
                                               << describe(from) << " gave " << why;
      }
    }
    return ::testing::AssertionSuccess() << 3 * samples << " calls repeated, the same answers";
  });
}

class PoseIkSolverConformance : public ::testing::TestWithParam<Setup> {
 protected:
  void SetUp() override {
    robot_ = Robot::load(GetParam().config);
    ASSERT_TRUE(
        findPluginUnderTest<const IkSolver>(GetParam(), *robot_, owned_, &robot_->ik(), ik_));
  }
  const IkSolver& ik() const { return *ik_; }
  const ArmModel& arm() const { return robot_->arm(); }

 private:
  std::unique_ptr<Robot> robot_;
  std::unique_ptr<Plugin> owned_;  // made by Setup::make; goes before the robot
  const IkSolver* ik_ = nullptr;
};

TEST_P(PoseIkSolverConformance, RoundTripReproducesThePoseSeedsOwnSolutionFirst) {
  MANIP_EXPECT_CONFORMS(checkPoseIkRoundTrip(ik(), arm()));
}
TEST_P(PoseIkSolverConformance, SolutionsAreSortedByDistanceFromTheSeed) {
  MANIP_EXPECT_CONFORMS(checkPoseIkOrdering(ik(), arm()));
}
TEST_P(PoseIkSolverConformance, PositionOnlyGoalsReachThePositionOrAreAllDeclined) {
  MANIP_EXPECT_CONFORMS(checkPoseIkPositionOnly(ik(), arm()));
}
TEST_P(PoseIkSolverConformance, UnreachableGoalHasNoSolutionAndAFailure) {
  MANIP_EXPECT_CONFORMS(checkPoseIkUnreachable(ik(), arm()));
}
TEST_P(PoseIkSolverConformance, NonFiniteGoalHasNoSolution) {
  MANIP_EXPECT_CONFORMS(checkPoseIkNonFinite(ik(), arm()));
}
TEST_P(PoseIkSolverConformance, SameCallSameAnswer) {
  MANIP_EXPECT_CONFORMS(checkPoseIkDeterministic(ik(), arm()));
}
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(PoseIkSolverConformance);

}  // namespace manip::testing

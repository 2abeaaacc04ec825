// Conformance suite for the role `ik_solver` (manip/ik_solver.hpp): what ANY IK solver must do,
// checked through the interface alone, with the robot's arm model as the reference kinematics.
//  - Round trip: for many joint vectors q within the limits (random ones, the home
//    configuration and the corners of the limits), solve(FK(q)) returns at least one
//    solution, at most IkSolutions::kCapacity, and every one is within the joint limits and
//    reproduces the pose: position within 1e-6 m, heading within 1e-6 rad.
//  - A target far out of reach gives no solution and a failure other than `none`, even in an
//    IkSolutions that held solutions before.
//  - A non-finite target (NaN or infinite x, y or heading) gives no solution and a failure, and
//    does not crash.
// Usage (see manip/testing/setup.hpp):
//
//   #include <manip/testing/ik_solver_suite.hpp>
//   using manip::testing::IkSolverConformance;
//   INSTANTIATE_TEST_SUITE_P(Mine, IkSolverConformance,
//                            ::testing::Values(manip::testing::Setup{"mine", "my_robot.yaml"}),
//                            manip::testing::SetupName());
//
// Every check is also a function returning an AssertionResult.
#pragma once

#include <limits>

#include "manip/ik_solver.hpp"
#include "manip/testing/setup.hpp"

namespace manip::testing {

inline constexpr double kIkPositionTolerance = 1e-6;  // m
inline constexpr double kIkHeadingTolerance = 1e-6;   // rad

// Why `out` does not answer `target` (every solution within the limits and reproducing the
// pose, at least one of them), or "" when it does.
inline std::string ikAnswerProblem(const ArmModel& arm, const PlanarPose& target,
                                   const IkSolutions& out) {
  std::ostringstream why;
  if (out.count <= 0 || out.count > IkSolutions::kCapacity) {
    why << "solve returned " << out.count << " solutions (failure '" << toString(out.failure)
        << "')";
    return why.str();
  }
  for (int s = 0; s < out.count; ++s) {
    const JointVector& q = out.q[s];
    if (q.size() != arm.dof() || !q.allFinite()) {
      why << "solution " << s << " " << describe(q) << " is not " << arm.dof() << " finite joints";
    } else if (!withinLimits(arm, q)) {
      why << "solution " << s << " " << describe(q) << " is outside the joint limits";
    } else {
      const PlanarPose got = planarToolPose(arm, q);
      const double position = std::hypot(got.x - target.x, got.y - target.y);
      const double heading = angleBetween(got.heading, target.heading);
      if (position > kIkPositionTolerance || heading > kIkHeadingTolerance)
        why << "solution " << s << " " << describe(q) << " (branch " << out.branch[s]
            << ") reaches " << describe(got) << ": " << position << " m and " << heading
            << " rad off";
    }
    if (!why.str().empty()) return why.str();
  }
  return "";
}

// Joint vectors to round-trip: home, the corners of the limits (up to 256), random ones.
inline std::vector<JointVector> ikSamples(const ArmModel& arm, int random, unsigned seed) {
  std::vector<JointVector> samples{homeConfiguration(arm)};
  const int dof = arm.dof();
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

inline ::testing::AssertionResult checkIkRoundTrip(const IkSolver& ik, const ArmModel& arm,
                                                   int samples = 500, unsigned seed = 1) {
  return guarded([&]() -> ::testing::AssertionResult {
    int solutions = 0;
    const std::vector<JointVector> qs = ikSamples(arm, samples, seed);
    for (const JointVector& q : qs) {
      const PlanarPose target = planarToolPose(arm, q);
      IkSolutions out;
      ik.solve(target, out);
      if (const std::string why = ikAnswerProblem(arm, target, out); !why.empty())
        return ::testing::AssertionFailure()
               << "FK" << describe(q) << " = " << describe(target) << ": " << why;
      solutions += out.count;
    }
    return ::testing::AssertionSuccess()
           << qs.size() << " poses, " << solutions << " solutions, all reproducing their pose";
  });
}

inline ::testing::AssertionResult checkIkUnreachable(const IkSolver& ik, const ArmModel& arm) {
  return guarded([&]() -> ::testing::AssertionResult {
    const Eigen::Vector2d axis = firstJointAxis(arm);
    const double far = reachOf(arm) + 1.0;
    for (const PlanarPose target : {PlanarPose{axis.x() + far, axis.y(), 0.0},
                                    PlanarPose{axis.x(), axis.y() - 10 * far, 2.0}}) {
      IkSolutions out;
      ik.solve(planarToolPose(arm, homeConfiguration(arm)), out);  // leaves solutions in `out`
      ik.solve(target, out);
      if (out.count != 0 || out.failure == IkFailure::none)
        return ::testing::AssertionFailure()
               << "a target " << far << " m or more away " << describe(target) << " gave "
               << out.count << " solutions, failure '" << toString(out.failure) << "'";
    }
    return ::testing::AssertionSuccess();
  });
}

inline ::testing::AssertionResult checkIkNonFinite(const IkSolver& ik, const ArmModel& arm) {
  return guarded([&]() -> ::testing::AssertionResult {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();
    const PlanarPose reachable = planarToolPose(arm, homeConfiguration(arm));
    for (const PlanarPose target : {PlanarPose{nan, reachable.y, reachable.heading},
                                    PlanarPose{reachable.x, nan, reachable.heading},
                                    PlanarPose{reachable.x, reachable.y, nan},
                                    PlanarPose{inf, reachable.y, reachable.heading},
                                    PlanarPose{reachable.x, -inf, reachable.heading},
                                    PlanarPose{reachable.x, reachable.y, inf}}) {
      IkSolutions out;
      ik.solve(reachable, out);
      ik.solve(target, out);
      if (out.count != 0 || out.failure == IkFailure::none)
        return ::testing::AssertionFailure()
               << "the non-finite target " << describe(target) << " gave " << out.count
               << " solutions, failure '" << toString(out.failure) << "'";
    }
    return ::testing::AssertionSuccess();
  });
}

class IkSolverConformance : public ::testing::TestWithParam<Setup> {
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

TEST_P(IkSolverConformance, EverySolutionReproducesThePoseWithinTheLimits) {
  MANIP_EXPECT_CONFORMS(checkIkRoundTrip(ik(), arm()));
}
TEST_P(IkSolverConformance, UnreachableTargetHasNoSolutionAndAFailure) {
  MANIP_EXPECT_CONFORMS(checkIkUnreachable(ik(), arm()));
}
TEST_P(IkSolverConformance, NonFiniteTargetHasNoSolution) {
  MANIP_EXPECT_CONFORMS(checkIkNonFinite(ik(), arm()));
}
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(IkSolverConformance);

}  // namespace manip::testing

// Conformance suite for the role `motion_constraint` (manip/motion_constraint.hpp): what ANY
// motion constraint must do, checked through the interface alone, with the robot's arm model
// and IK solver to build targets.
//  - steer appends to `waypoints` and leaves what was there; when it reports success the last
//    waypoint is exactly the target; success or not, every piece from `from` through the
//    waypoints is admissible the way `motion` says (forward: from -> to; backward: to -> from),
//    and the same arguments give the same waypoints. A short straight push along the fingers
//    (the tool moved 3 cm the way they point) steers at least once in the samples.
//  - steerToward: the same, except that it chooses where it arrives (success: some waypoints).
//  - A zero motion, admissible(q, q), is admissible: standing still keeps the carried object.
//    Every part of an admissible straight motion (split at t = 0.37, 0.5, 0.9) is admissible.
//  - clone() answers admissible, steer and steerToward exactly as the original, and keeps
//    doing so after the copy it was made from is gone.
//  - Pulling (the tool moved 3 cm straight back, against the way the fingers point) is not
//    admissible.
// "The way the fingers point" is the tool frame's x axis. Usage (see manip/testing/setup.hpp):
//
//   #include <manip/testing/motion_constraint_suite.hpp>
//   using manip::testing::MotionConstraintConformance;
//   INSTANTIATE_TEST_SUITE_P(Mine, MotionConstraintConformance,
//                            ::testing::Values(manip::testing::Setup{"mine", "my_robot.yaml"}),
//                            manip::testing::SetupName());
//
// Every check is also a function returning an AssertionResult.
#pragma once

#include <optional>
#include <span>

#include "manip/ik_solver.hpp"
#include "manip/motion_constraint.hpp"
#include "manip/testing/setup.hpp"

namespace manip::testing {

inline const char* motionName(Motion motion) {
  return motion == Motion::forward ? "forward" : "backward";
}

// The configuration with the tool moved `ahead` metres along the fingers (negative: back) at
// the same heading: the IK solution nearest to q, if one is within 0.5 rad (max-norm).
inline std::optional<JointVector> pushedAlong(const ArmModel& arm, const IkSolver& ik,
                                              const JointVector& q, double ahead) {
  IkSolutions out;
  ik.solve(inToolFrame(arm, q, ahead, 0.0, 0.0), out);
  std::optional<JointVector> best;
  for (int s = 0; s < out.count; ++s)
    if (maxNorm(out.q[s], q) <= 0.5 && (!best || maxNorm(out.q[s], q) < maxNorm(*best, q)))
      best = out.q[s];
  return best;
}

inline bool samePath(std::span<const JointVector> a, std::span<const JointVector> b) {
  if (a.size() != b.size()) return false;
  for (size_t k = 0; k < a.size(); ++k)
    if (a[k].size() != b[k].size() || (a[k].size() > 0 && maxNorm(a[k], b[k]) != 0.0)) return false;
  return true;
}

// Why the pieces from `from` through `waypoints` are not admissible run as `motion`, or "".
inline std::string motionProblem(const MotionConstraint& constraint, const ArmModel& arm,
                                 const JointVector& from, std::span<const JointVector> waypoints,
                                 Motion motion) {
  const JointVector* previous = &from;
  for (size_t k = 0; k < waypoints.size(); ++k) {
    const JointVector& next = waypoints[k];
    if (next.size() != arm.dof() || !next.allFinite())
      return "waypoint " + std::to_string(k) + " " + describe(next) + " is not a joint vector";
    const bool ok = motion == Motion::forward ? constraint.admissible(*previous, next)
                                              : constraint.admissible(next, *previous);
    if (!ok)
      return "the piece " + describe(*previous) + " -> waypoint " + std::to_string(k) + " " +
             describe(next) + " is not admissible run " + motionName(motion);
    previous = &next;
  }
  return "";
}

// Targets from `from`: a 3 cm push along the fingers (if IK has one), and a random one.
inline std::vector<std::pair<JointVector, bool>> steeringTargets(const ArmModel& arm,
                                                                 const IkSolver& ik,
                                                                 const JointVector& from,
                                                                 std::mt19937& rng) {
  std::vector<std::pair<JointVector, bool>> targets;
  if (const auto push = pushedAlong(arm, ik, from, 0.03)) targets.emplace_back(*push, true);
  targets.emplace_back(randomConfiguration(arm, rng), false);
  return targets;
}

// One steer (exact = true) or steerToward call checked; `steered` counts successes.
inline ::testing::AssertionResult checkOneSteer(const MotionConstraint& constraint,
                                                const ArmModel& arm, const JointVector& from,
                                                const JointVector& to, Motion motion, bool exact,
                                                bool& steered) {
  const char* call = exact ? "steer" : "steerToward";
  const JointVector sentinel = JointVector::Constant(arm.dof(), 42.0);
  Path out{sentinel}, again;
  steered = exact ? constraint.steer(from, to, motion, out)
                  : constraint.steerToward(from, to, motion, out);
  const std::string what = std::string(call) + "(" + describe(from) + ", " + describe(to) + ", " +
                           motionName(motion) + ")";
  if (out.empty() || !samePath(std::span(out).first(1), std::span(&sentinel, 1)))
    return ::testing::AssertionFailure() << what << " changed what was in `waypoints` before";
  const std::span<const JointVector> appended = std::span<const JointVector>(out).subspan(1);
  if (steered && appended.empty())
    return ::testing::AssertionFailure() << what << " reported success with no waypoints";
  if (steered && exact && !samePath(appended.last(1), std::span(&to, 1)))
    return ::testing::AssertionFailure()
           << what << " reported success but ends at " << describe(appended.back());
  if (const std::string why = motionProblem(constraint, arm, from, appended, motion); !why.empty())
    return ::testing::AssertionFailure() << what << (steered ? " succeeded" : " failed") << " with "
                                         << appended.size() << " waypoints, but " << why;
  const bool repeated = exact ? constraint.steer(from, to, motion, again)
                              : constraint.steerToward(from, to, motion, again);
  if (repeated != steered || !samePath(again, appended))
    return ::testing::AssertionFailure() << what << " gave other waypoints the second time";
  return ::testing::AssertionSuccess();
}

inline ::testing::AssertionResult checkSteering(const MotionConstraint& constraint,
                                                const ArmModel& arm, const IkSolver& ik, bool exact,
                                                int samples = 30, unsigned seed = 1) {
  return guarded([&]() -> ::testing::AssertionResult {
    std::mt19937 rng(seed);
    int pushes = 0, pushes_steered = 0, steered_total = 0, calls = 0;
    for (int s = 0; s < samples; ++s) {
      const JointVector from = randomConfiguration(arm, rng);
      for (const auto& [to, push] : steeringTargets(arm, ik, from, rng))
        for (const Motion motion : {Motion::forward, Motion::backward}) {
          bool steered = false;
          MANIP_CONFORMANCE_REQUIRE(
              checkOneSteer(constraint, arm, from, to, motion, exact, steered));
          ++calls;
          steered_total += steered;
          if (push && motion == Motion::forward) {
            ++pushes;
            pushes_steered += steered;
          }
        }
    }
    if (pushes_steered == 0)
      return ::testing::AssertionFailure() << "none of " << pushes << " short straight pushes "
                                           << "along the fingers steered";
    return ::testing::AssertionSuccess() << steered_total << " of " << calls << " calls steered";
  });
}

inline ::testing::AssertionResult checkZeroMotion(const MotionConstraint& constraint,
                                                  const ArmModel& arm, int samples = 20,
                                                  unsigned seed = 2) {
  return guarded([&]() -> ::testing::AssertionResult {
    std::mt19937 rng(seed);
    for (int s = 0; s < samples; ++s) {
      const JointVector q = s == 0 ? homeConfiguration(arm) : randomConfiguration(arm, rng);
      if (!constraint.admissible(q, q))
        return ::testing::AssertionFailure()
               << "standing still at " << describe(q) << " is not admissible";
    }
    return ::testing::AssertionSuccess();
  });
}

// "Admissible all along": every part of an admissible straight motion is admissible too.
inline ::testing::AssertionResult checkPartsAdmissible(const MotionConstraint& constraint,
                                                       const ArmModel& arm, const IkSolver& ik,
                                                       int samples = 40, unsigned seed = 5) {
  return guarded([&]() -> ::testing::AssertionResult {
    std::mt19937 rng(seed);
    int motions = 0;
    for (int s = 0; s < samples; ++s) {
      const JointVector from = randomConfiguration(arm, rng);
      for (const double ahead : {0.01, 0.03, 0.06}) {
        const std::optional<JointVector> to = pushedAlong(arm, ik, from, ahead);
        if (!to || !constraint.admissible(from, *to)) continue;
        ++motions;
        for (const double t : {0.5, 0.37, 0.9}) {
          const JointVector part = from + (*to - from) * t;
          if (!constraint.admissible(from, part) || !constraint.admissible(part, *to))
            return ::testing::AssertionFailure()
                   << "the motion " << describe(from) << " -> " << describe(*to)
                   << " is admissible, but not both its parts split at t = " << t;
        }
      }
    }
    if (motions == 0)
      return ::testing::AssertionFailure() << "no straight push along the fingers was admissible";
    return ::testing::AssertionSuccess() << motions << " admissible motions split";
  });
}

inline ::testing::AssertionResult checkCloneAgrees(const MotionConstraint& constraint,
                                                   const ArmModel& arm, const IkSolver& ik,
                                                   int samples = 8, unsigned seed = 3) {
  return guarded([&]() -> ::testing::AssertionResult {
    std::unique_ptr<MotionConstraint> first = constraint.clone();
    if (!first) return ::testing::AssertionFailure() << "clone() returned null";
    std::unique_ptr<MotionConstraint> copy = first->clone();
    if (!copy) return ::testing::AssertionFailure() << "clone() of a clone returned null";
    first.reset();
    std::mt19937 rng(seed);
    for (int s = 0; s < samples; ++s) {
      const JointVector from = randomConfiguration(arm, rng);
      for (const auto& [to, push] : steeringTargets(arm, ik, from, rng)) {
        const std::string pair = describe(from) + " -> " + describe(to);
        if (constraint.admissible(from, to) != copy->admissible(from, to) ||
            constraint.admissible(to, from) != copy->admissible(to, from))
          return ::testing::AssertionFailure() << "the clone's admissible differs for " << pair;
        for (const Motion motion : {Motion::forward, Motion::backward})
          for (const bool exact : {true, false}) {
            Path mine, theirs;
            const bool a = exact ? constraint.steer(from, to, motion, mine)
                                 : constraint.steerToward(from, to, motion, mine);
            const bool b = exact ? copy->steer(from, to, motion, theirs)
                                 : copy->steerToward(from, to, motion, theirs);
            if (a != b || !samePath(mine, theirs))
              return ::testing::AssertionFailure()
                     << "the clone's " << (exact ? "steer" : "steerToward") << " differs for "
                     << pair << " " << motionName(motion);
          }
      }
    }
    return ::testing::AssertionSuccess();
  });
}

inline ::testing::AssertionResult checkPullingInadmissible(const MotionConstraint& constraint,
                                                           const ArmModel& arm, const IkSolver& ik,
                                                           int samples = 40, unsigned seed = 4) {
  return guarded([&]() -> ::testing::AssertionResult {
    std::mt19937 rng(seed);
    int pulls = 0;
    for (int s = 0; s < samples; ++s) {
      const JointVector q = randomConfiguration(arm, rng);
      const std::optional<JointVector> back = pushedAlong(arm, ik, q, -0.03);
      if (!back) continue;
      ++pulls;
      if (constraint.admissible(q, *back))
        return ::testing::AssertionFailure() << "pulling the tool 3 cm back, " << describe(q)
                                             << " -> " << describe(*back) << ", is admissible";
    }
    if (pulls == 0)
      return ::testing::AssertionFailure() << "IK found no 3 cm pull in " << samples << " tries";
    return ::testing::AssertionSuccess() << pulls << " pulls, none admissible";
  });
}

class MotionConstraintConformance : public ::testing::TestWithParam<Setup> {
 protected:
  void SetUp() override {
    robot_ = Robot::load(GetParam().config);
    ASSERT_TRUE(findPluginUnderTest<const MotionConstraint>(GetParam(), *robot_, owned_,
                                                            robot_->constraint(), constraint_));
  }
  const MotionConstraint& constraint() const { return *constraint_; }
  const ArmModel& arm() const { return robot_->arm(); }
  const IkSolver& ik() const { return robot_->ik(); }

 private:
  std::unique_ptr<Robot> robot_;
  std::unique_ptr<Plugin> owned_;  // made by Setup::make; goes before the robot
  const MotionConstraint* constraint_ = nullptr;
};

TEST_P(MotionConstraintConformance, SteerEndsAtTheTargetAlongAdmissiblePieces) {
  MANIP_EXPECT_CONFORMS(checkSteering(constraint(), arm(), ik(), true));
}
TEST_P(MotionConstraintConformance, SteerTowardGoesAlongAdmissiblePieces) {
  MANIP_EXPECT_CONFORMS(checkSteering(constraint(), arm(), ik(), false));
}
TEST_P(MotionConstraintConformance, StandingStillIsAdmissible) {
  MANIP_EXPECT_CONFORMS(checkZeroMotion(constraint(), arm()));
}
TEST_P(MotionConstraintConformance, PartsOfAnAdmissibleMotionAreAdmissible) {
  MANIP_EXPECT_CONFORMS(checkPartsAdmissible(constraint(), arm(), ik()));
}
TEST_P(MotionConstraintConformance, CloneAnswersAsTheOriginal) {
  MANIP_EXPECT_CONFORMS(checkCloneAgrees(constraint(), arm(), ik()));
}
TEST_P(MotionConstraintConformance, PullingIsNotAdmissible) {
  MANIP_EXPECT_CONFORMS(checkPullingInadmissible(constraint(), arm(), ik()));
}
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(MotionConstraintConformance);

}  // namespace manip::testing

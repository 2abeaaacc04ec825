// The c-bracket's turn in place (MotionConstraint::pivot): a turn about the carried piece with a
// short push on either side. The data sheet's walk judges chords from an anchor that lies
// wherever the motion before left it; the pivot must pass the independent checker
// (check/push_rule.hpp) after any such motion, at any walk resolution, and a bare turn in place
// (the hand-made bad case) must not.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "manip/carrying.hpp"
#include "manip/check/push_rule.hpp"
#include "manip/motion_constraint.hpp"
#include "test_support.hpp"

namespace manip {
namespace {

constexpr double kDeg = M_PI / 180.0;

struct PivotTest : ::testing::Test {
  std::unique_ptr<ArmModel> arm = test::loadArm();
  std::unique_ptr<IkSolver> ik =
      test::makePlugin<IkSolver>("planar3_analytic_ik", "{}", nullptr, arm.get());
  std::unique_ptr<MotionConstraint> constraint =
      test::makePlugin<MotionConstraint>("cbracket", "{}", nullptr, arm.get(), ik.get());

  PlanarPose bracket(const JointVector& q) const { return check::toolPoseOf(*arm)(q); }
  JointVector at(double x, double y, double heading) const {
    IkSolutions solutions;
    ik->solve({x, y, heading}, solutions);
    EXPECT_GT(solutions.count, 0);
    return solutions.count > 0 ? solutions.q[0] : JointVector::Zero(3);
  }

  // A straight push along the fingers of `length` that ends at `q`: traced back from it.
  Path pushInto(const JointVector& q, double length) const {
    const PlanarPose to = bracket(q);
    const auto pose_at = [&](double d) {
      return PlanarPose{to.x - d * std::cos(to.heading), to.y - d * std::sin(to.heading),
                        to.heading};
    };
    Path traced{q};
    JointVector p = q;
    EXPECT_TRUE(
        followCurve(*ik, *constraint, pose_at, 0.0, length, Motion::backward, 0.3, 6, p, traced));
    return Path(traced.rbegin(), traced.rend());
  }

  // A straight push of `length` along the fingers from the last waypoint, by IK every 0.5 mm
  // (judged by the constraint, as a planner's push is).
  bool push(Path& path, double length, double offset = 0.0) const {
    const PlanarPose from = bracket(path.back());
    const double direction = from.heading + offset;
    const auto pose_at = [&](double d) {
      return PlanarPose{from.x + d * std::cos(direction), from.y + d * std::sin(direction),
                        from.heading};
    };
    JointVector q = path.back();
    const int pieces = std::max(1, static_cast<int>(std::ceil(length / 0.0005)));
    for (int k = 1; k <= pieces; ++k)
      if (!followCurve(*ik, *constraint, pose_at, length * (k - 1) / pieces, length * k / pieces,
                       Motion::forward, 0.3, 6, q, path))
        return false;
    return true;
  }

  // The checker at three walk resolutions and both readings of "in place": the first failure.
  ::testing::AssertionResult passes(const Path& path) const {
    for (const double step : {0.2 * kDeg, 0.047 * kDeg, 0.011 * kDeg})
      for (const bool moves_centre : {false, true}) {
        check::PushRule rule;
        rule.walk_step = step;
        rule.turn_moves_centre = moves_centre;
        const check::PushReport report = check::checkPushRule(path, check::toolPoseOf(*arm), rule);
        if (!report.ok())
          return ::testing::AssertionFailure()
                 << "walk step " << step / kDeg << " deg: " << report.violation->describe();
      }
    return ::testing::AssertionSuccess();
  }
};

TEST_F(PivotTest, TheHandOffersItsTurnsInPlace) {
  const CarryingModel* model = constraint->carrying();
  ASSERT_NE(model, nullptr);
  // 2 (40 deg - 5 deg): the first chord after the turn is within half the turn of the heading
  // halfway, which must stay inside the 40 deg cone with room to spare.
  EXPECT_NEAR(model->max_pivot, 70 * kDeg, 1e-12);
  EXPECT_GT(model->pivot_lead_in, 0.002);  // longer than two of the rule's 1 mm chords
  EXPECT_GT(model->pivot_lead_out, 0.001);
  const auto none = test::makePlugin<MotionConstraint>("cbracket", "{max_pivot: 0}", nullptr,
                                                       arm.get(), ik.get());
  EXPECT_EQ(none->carrying()->max_pivot, 0.0);
  Path path{at(0.25, 0.05, 0.0)};
  EXPECT_FALSE(none->pivot(path[0], 10 * kDeg, Motion::forward, path));
  EXPECT_EQ(path.size(), 1u);
  EXPECT_THROW(test::makePlugin<MotionConstraint>("cbracket", "{max_pivot: 1.5}", nullptr,
                                                  arm.get(), ik.get()),
               ConfigError);
}

TEST_F(PivotTest, TurnsBeyondTheWidestAreRefusedAndLeaveTheWaypoints) {
  Path path{at(0.25, 0.05, 0.0)};
  const double widest = constraint->carrying()->max_pivot;
  EXPECT_FALSE(constraint->pivot(path[0], widest + 0.01, Motion::forward, path));
  EXPECT_FALSE(constraint->pivot(path[0], -widest - 0.01, Motion::backward, path));
  EXPECT_FALSE(constraint->pivot(path[0], std::nan(""), Motion::forward, path));
  EXPECT_FALSE(constraint->pivot(path[0], 0.0, Motion::forward, path));
  EXPECT_EQ(path.size(), 1u);
}

// The anchor the checker carries in lies anywhere up to 1 mm behind: a push of any length
// before the pivot, then a push along the new heading after it.
TEST_F(PivotTest, PivotsPassTheCheckWhereverTheMotionBeforeLeftTheAnchor) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> x(0.18, 0.32), y(-0.25, 0.25), h(-M_PI, M_PI),
      before(0.0001, 0.003), offset(-25 * kDeg, 25 * kDeg);
  const CarryingModel& model = *constraint->carrying();
  int pivoted = 0;
  for (int trial = 0; trial < 120; ++trial) {
    IkSolutions start;
    ik->solve({x(rng), y(rng), h(rng)}, start);
    if (start.empty()) continue;
    Path path{start.q[0]};
    // A push off the fingers leaves the anchor off the line the lead-in pushes along.
    if (!push(path, 0.004, offset(rng)) || !push(path, before(rng))) continue;
    const double turn = (trial % 2 ? 1 : -1) * model.max_pivot * ((trial % 4) + 1) / 4;
    const PlanarPose at = bracket(path.back());
    if (!constraint->pivot(path.back(), turn, Motion::forward, path)) continue;
    ++pivoted;
    // It ends where the model says: lead-in, turn, lead-out.
    const PlanarPose end = bracket(path.back());
    const double turned = at.heading + turn;
    EXPECT_NEAR(
        end.x,
        at.x + model.pivot_lead_in * std::cos(at.heading) + model.pivot_lead_out * std::cos(turned),
        1e-7);
    EXPECT_NEAR(
        end.y,
        at.y + model.pivot_lead_in * std::sin(at.heading) + model.pivot_lead_out * std::sin(turned),
        1e-7);
    EXPECT_NEAR(std::remainder(end.heading - turned, 2 * M_PI), 0.0, 1e-7);
    if (!push(path, 0.006)) continue;
    EXPECT_TRUE(passes(path)) << "trial " << trial << ", turn " << turn / kDeg << " deg";
  }
  EXPECT_GT(pivoted, 40);
}

// Traced back from its end, as a planner's goal tree grows: run forwards it is the same motion.
TEST_F(PivotTest, BackwardPivotsEndWhereTheyWereTracedFrom) {
  const JointVector end = at(0.26, -0.05, 0.4);
  for (const double turn : {60 * kDeg, -35 * kDeg}) {
    Path traced{end};
    ASSERT_TRUE(constraint->pivot(end, turn, Motion::backward, traced));
    Path run(traced.rbegin(), traced.rend());
    EXPECT_EQ(run.back(), end);
    const PlanarPose start = bracket(run.front());
    EXPECT_NEAR(std::remainder(bracket(end).heading - start.heading - turn, 2 * M_PI), 0.0, 1e-7);
    // Anything admissible may come before it: 4.6 mm of pushing leaves the anchor mid-chord.
    Path whole = pushInto(run.front(), 0.0046);
    whole.insert(whole.end(), run.begin() + 1, run.end());
    ASSERT_TRUE(push(whole, 0.005));
    EXPECT_TRUE(passes(whole)) << "turn " << turn / kDeg << " deg";
  }
}

// The hand-made bad case: a push 25 deg off the fingers that leaves the anchor 0.99 mm behind,
// then a bare turn of 70 deg and a push along the new heading. The first chord after the turn
// runs mostly along the old push, about 45 deg off the heading halfway: the checker catches it.
// The pivot's lead-in, after the same push, puts the anchor on its own line first.
TEST_F(PivotTest, ABareTurnInPlaceAfterAPushOffTheFingersIsCaughtAPivotIsNot) {
  const double turn = constraint->carrying()->max_pivot;
  const auto start = [&] {
    Path path{at(0.25, 0.0, 0.0)};
    EXPECT_TRUE(push(path, 0.00099, -25 * kDeg));
    return path;
  };
  Path bare = start();
  const PlanarPose here = bracket(bare.back());
  JointVector q = bare.back();
  for (int k = 1; k <= 70; ++k) {
    ASSERT_TRUE(ik->nearestSolution({here.x, here.y, here.heading + turn * k / 70}, 0.3, q));
    bare.push_back(q);
  }
  ASSERT_TRUE(push(bare, 0.005));
  // A walk fine enough to judge the chord where it first reaches 1 mm (any walk of at most
  // 0.2 deg is the data sheet's; a coarse one happens to judge this chord later, less off).
  check::PushRule fine;
  fine.walk_step = 0.011 * kDeg;
  const check::PushReport report = check::checkPushRule(bare, check::toolPoseOf(*arm), fine);
  ASSERT_FALSE(report.ok());
  EXPECT_GT(report.worst_deviation, 42 * kDeg);
  EXPECT_FALSE(passes(bare));

  Path pivoted = start();
  ASSERT_TRUE(constraint->pivot(pivoted.back(), turn, Motion::forward, pivoted));
  ASSERT_TRUE(push(pivoted, 0.005));
  EXPECT_TRUE(passes(pivoted));
}

}  // namespace
}  // namespace manip

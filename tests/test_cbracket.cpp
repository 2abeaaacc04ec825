// The c-bracket constraint: its continuous test of a straight motion (the seed's figures 16 and
// 17: along the fingers is admissible, against or across them is not, and no per-step
// allowance adds up), and its steering, whose every motion the independent checker
// (check/push_rule.hpp) must accept.
#include <gtest/gtest.h>

#include <random>

#include "manip/carrying.hpp"
#include "manip/check/push_rule.hpp"
#include "manip/dubins.hpp"
#include "manip/motion_constraint.hpp"
#include "test_support.hpp"

namespace manip {
namespace {

constexpr double kDeg = M_PI / 180.0;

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
  PlanarPose bracket(const JointVector& q) const { return check::toolPoseOf(*arm)(q); }

  // Waypoints of a straight tool line, IK every `spacing`, as a hand-made path.
  Path line(double x, double y, double heading, double dx, double dy, int points) const {
    Path path;
    for (int k = 0; k <= points; ++k)
      path.push_back(at(x + dx * k / points, y + dy * k / points, heading));
    return path;
  }
  bool admissibleAll(const Path& path) const {
    for (size_t k = 1; k < path.size(); ++k)
      if (!constraint->admissible(path[k - 1], path[k])) return false;
    return true;
  }
};

TEST_F(CBracketTest, MovingWhereTheFingersPointIsAdmissible) {  // figure 16
  const JointVector from = at(0.30, 0.00, -M_PI / 2);           // fingers point along -y
  EXPECT_TRUE(constraint->admissible(from, at(0.30, -0.01, -M_PI / 2)));
  EXPECT_TRUE(admissibleAll(line(0.30, 0.00, -M_PI / 2, 0.0, -0.05, 10)));
  // 5 deg off, well inside the cone the planner keeps to (push_deviation, 27 deg).
  EXPECT_TRUE(constraint->admissible(from, at(0.30 + 0.01 * std::tan(5 * kDeg), -0.01, -M_PI / 2)));
}

TEST_F(CBracketTest, MovingAgainstOrAcrossTheFingersIsNot) {  // figure 17
  const JointVector from = at(0.30, 0.00, -M_PI / 2);
  EXPECT_FALSE(constraint->admissible(from, at(0.30, 0.01, -M_PI / 2)));     // pulling back
  EXPECT_FALSE(constraint->admissible(from, at(0.31, 0.00, -M_PI / 2)));     // sideways
  EXPECT_FALSE(constraint->admissible(from, at(0.3092, -0.01, -M_PI / 2)));  // 42.6 deg off
}

// The old rule's flaw: sub-steps of 0.3 mm at 54 deg off each stayed within 0.25 mm of the
// cone and added up to centimetres. Every one of them, however short, is refused now.
TEST_F(CBracketTest, NoPerStepAllowanceAddsUp) {
  const double off = 54 * kDeg, heading = -M_PI / 2;
  const Path creep = line(0.30, 0.00, heading, 0.03 * std::cos(heading + off),
                          0.03 * std::sin(heading + off), 100);  // 0.3 mm each
  for (size_t k = 1; k < creep.size(); ++k)
    EXPECT_FALSE(constraint->admissible(creep[k - 1], creep[k])) << "sub-step " << k;
  EXPECT_FALSE(check::checkPushRule(creep, check::toolPoseOf(*arm)).ok());
}

// A turn on the spot cannot be judged by a step-local rule (see cbracket.cpp): the steering
// turns along tight arcs instead, and a bare rotation about the centre is refused.
TEST_F(CBracketTest, TurningOnTheSpotIsRefusedTurningAlongAnArcIsNot) {
  const JointVector from = at(0.30, 0.00, -M_PI / 2);
  EXPECT_FALSE(constraint->admissible(from, at(0.30, 0.00, -M_PI / 2 + 0.3)));
  // 30 deg to the left along an 8 mm arc, the turn_radius.
  const double r = 0.008, h = -M_PI / 2, l = 30 * kDeg;
  const JointVector to =
      at(0.30 + r * (std::sin(h + l) - std::sin(h)), -r * (std::cos(h + l) - std::cos(h)), h + l);
  Path arc{from};
  ASSERT_TRUE(constraint->steer(from, to, Motion::forward, arc));
  EXPECT_TRUE(admissibleAll(arc));
  EXPECT_TRUE(check::checkPushRule(arc, check::toolPoseOf(*arm)).ok());
  // Only as far as the arc's own length: no detour.
  double travelled = 0.0;
  for (size_t k = 1; k < arc.size(); ++k)
    travelled += std::hypot(bracket(arc[k]).x - bracket(arc[k - 1]).x,
                            bracket(arc[k]).y - bracket(arc[k - 1]).y);
  EXPECT_NEAR(travelled, r * l, 1e-4);
}

TEST_F(CBracketTest, SteeredMotionsReachTheGoalAndPassTheIndependentCheck) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> x(0.15, 0.38), y(-0.30, 0.30), h(-M_PI, M_PI);
  int steered = 0, refused = 0;
  for (int trial = 0; trial < 200; ++trial) {
    IkSolutions a, b;
    ik->solve({x(rng), y(rng), h(rng)}, a);
    ik->solve({x(rng), y(rng), h(rng)}, b);
    if (a.empty() || b.empty()) continue;
    // The same elbow branch at both ends (steering never changes branch).
    int same = -1;
    for (int s = 0; s < b.count; ++s)
      if (b.branch[s] == a.branch[0]) same = s;
    if (same < 0) continue;
    const JointVector& goal = b.q[same];
    for (const Motion motion : {Motion::forward, Motion::backward}) {
      Path path{a.q[0]};
      if (!constraint->steer(a.q[0], goal, motion, path)) {
        ++refused;  // another branch, or a joint limit on the way
        continue;
      }
      ++steered;
      ASSERT_LT((path.back() - goal).cwiseAbs().maxCoeff(), 1e-12);
      if (motion == Motion::backward) std::reverse(path.begin(), path.end());
      EXPECT_TRUE(admissibleAll(path)) << "trial " << trial;
      const check::PushReport report = check::checkPushRule(path, check::toolPoseOf(*arm));
      EXPECT_TRUE(report.ok()) << "trial " << trial << ": " << report.violation->describe();
    }
  }
  // Measured 100 of 206: the rest leave the reach, a joint limit or the branch on the way.
  EXPECT_GT(steered, 80);
  std::printf("steered %d motions, %d refused\n", steered, refused);
}

TEST_F(CBracketTest, SteeringStaysOnTheBranchItStartsOn) {
  IkSolutions solutions;
  ik->solve({0.30, -0.10, 0.5}, solutions);
  ASSERT_EQ(solutions.count, 2);
  Path path{at(0.25, 0.10, 0.0)};
  const int other = solutions.branch[0] == 1 ? 1 : 0;
  EXPECT_FALSE(constraint->steer(path[0], solutions.q[other], Motion::forward, path));
  // What it did append is still a motion the hand can make, towards the goal's pose.
  EXPECT_TRUE(admissibleAll(path));
}

TEST(Dubins, EndsAtTheGoalPoseAlongAContinuousPath) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> p(-0.3, 0.3), h(-M_PI, M_PI);
  for (int trial = 0; trial < 2000; ++trial) {
    const PlanarPose a{p(rng), p(rng), h(rng)}, b{p(rng), p(rng), h(rng)};
    const DubinsPath path(a, b, 0.004);
    const PlanarPose end = path.at(path.length());
    ASSERT_NEAR(end.x, b.x, 1e-9) << trial;
    ASSERT_NEAR(end.y, b.y, 1e-9) << trial;
    ASSERT_NEAR(wrapAngle(end.heading - b.heading), 0.0, 1e-9) << trial;
    EXPECT_GE(path.length(), std::hypot(b.x - a.x, b.y - a.y) - 1e-12);
    // Always moving along the heading: each short piece points the way the car faces.
    PlanarPose previous = a;
    for (int k = 1; k <= 2000; ++k) {
      const PlanarPose here = path.at(path.length() * k / 2000);
      const double direction = std::atan2(here.y - previous.y, here.x - previous.x);
      const double middle = previous.heading + wrapAngle(here.heading - previous.heading) / 2;
      if (std::hypot(here.y - previous.y, here.x - previous.x) > 1e-9) {
        ASSERT_LT(std::abs(wrapAngle(direction - middle)), 0.05) << trial;
      }
      previous = here;
    }
  }
  // Aligned and ahead: the straight line.
  const DubinsPath straight({0, 0, 0}, {0.1, 0, 0}, 0.004);
  EXPECT_NEAR(straight.length(), 0.1, 1e-12);
}

// The hand model the constraint offers planners comes from its own parameters, and the moves
// it describes, followed by the framework's IK follower, keep the data sheet's rule as the
// independent checker judges it.
TEST_F(CBracketTest, OffersItsMovesAsAHandModel) {
  const CarryingModel* model = constraint->carrying();
  ASSERT_NE(model, nullptr);
  ASSERT_EQ(model->push_offsets.size(), 5u);
  EXPECT_EQ(model->push_offsets[0], 0.0);
  EXPECT_NEAR(model->push_offsets[3], 25 * kDeg, 1e-12);
  EXPECT_NEAR(model->push_offsets[4], -25 * kDeg, 1e-12);
  EXPECT_GT(model->turn_radius, 0.008);  // room over the steering's own arcs
  const auto narrow = test::makePlugin<MotionConstraint>(
      "cbracket", "{max_push_offset: 0, turn_radius: 0.02, max_joint_jump: 0.2}", nullptr,
      arm.get(), ik.get());
  EXPECT_EQ(narrow->carrying()->push_offsets, std::vector<double>{0.0});
  EXPECT_GT(narrow->carrying()->turn_radius, 0.02);
  EXPECT_EQ(narrow->carrying()->max_joint_jump, 0.2);

  const JointVector start = at(0.20, 0.20, -M_PI / 2);
  const PlanarPose from = bracket(start);
  for (const double offset : model->push_offsets)
    for (const double curvature : {0.0, 1.0 / model->turn_radius, -1.0 / model->turn_radius}) {
      // A lattice's move: 1 cm pushing `offset` off the fingers, or a 15 deg arc.
      const double length = curvature == 0.0 ? 0.01 : 15 * kDeg / std::abs(curvature);
      const auto pose_at = [&](double d) {
        const double direction = from.heading + offset;
        if (curvature == 0.0)
          return PlanarPose{from.x + d * std::cos(direction), from.y + d * std::sin(direction),
                            from.heading};
        return PlanarPose{
            from.x + (std::sin(direction + curvature * d) - std::sin(direction)) / curvature,
            from.y + (std::cos(direction) - std::cos(direction + curvature * d)) / curvature,
            wrapAngle(from.heading + curvature * d)};
      };
      JointVector q = start;
      Path path{start};
      for (int k = 1; k <= 4; ++k)
        ASSERT_TRUE(followCurve(*ik, *constraint, pose_at, length * (k - 1) / 4, length * k / 4,
                                Motion::forward, model->max_joint_jump, 6, q, path))
            << "offset " << offset << " curvature " << curvature;
      const check::PushReport report = check::checkPushRule(path, check::toolPoseOf(*arm));
      EXPECT_TRUE(report.ok()) << report.violation->describe();
      const PlanarPose end = bracket(path.back());
      EXPECT_NEAR(end.x, pose_at(length).x, 1e-9);
      EXPECT_NEAR(end.y, pose_at(length).y, 1e-9);
    }
}

TEST_F(CBracketTest, ParametersAreValidated) {
  EXPECT_THROW(test::makePlugin<MotionConstraint>("cbracket", "{max_deviation: 4}", nullptr,
                                                  arm.get(), ik.get()),
               ConfigError);
  EXPECT_THROW(test::makePlugin<MotionConstraint>("cbracket", "{rotate_step: 0.1}", nullptr,
                                                  arm.get(), ik.get()),
               ConfigError);
  // Arcs so tight that chords of the rule's walk could leave the cone.
  EXPECT_THROW(test::makePlugin<MotionConstraint>("cbracket", "{turn_radius: 0.001}", nullptr,
                                                  arm.get(), ik.get()),
               ConfigError);
  const auto strict = test::makePlugin<MotionConstraint>(
      "cbracket", "{push_deviation: 0.06, max_push_offset: 0.02}", nullptr, arm.get(), ik.get());
  EXPECT_FALSE(strict->admissible(at(0.30, 0.00, -M_PI / 2),
                                  at(0.30 + 0.01 * std::tan(5 * kDeg), -0.01, -M_PI / 2)));
}

TEST_F(CBracketTest, ClonesJudgeAlike) {
  const auto copy = constraint->clone();
  const JointVector from = at(0.30, 0.00, -M_PI / 2);
  EXPECT_TRUE(copy->admissible(from, at(0.30, -0.01, -M_PI / 2)));
  EXPECT_FALSE(copy->admissible(from, at(0.30, 0.01, -M_PI / 2)));
}

}  // namespace
}  // namespace manip

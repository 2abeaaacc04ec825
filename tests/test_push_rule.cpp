// The carrying-rule checker (manip/check/push_rule.hpp) on hand-made paths whose Cartesian
// motion is known. The Hand/Eye kinematics are written here again from the data sheet (three
// revolute joints about z, links 0.217, 0.186 and 0.0797 m to the bracket centre), so that a
// shared mistake in the arm model cannot hide one here; one test ties them to the real model.
#include <gtest/gtest.h>

#include <array>
#include <functional>
#include <random>

#include "manip/check/path_recheck.hpp"
#include "manip/check/push_rule.hpp"
#include "manip/robot.hpp"
#include "path_check.hpp"
#include "test_support.hpp"

namespace manip {
namespace {

using check::PushReport;
using check::PushRule;

constexpr double kDeg = M_PI / 180.0;
constexpr double kMm = 0.001;
constexpr double kL1 = 0.217, kL2 = 0.186, kL3 = 0.0797;               // m
constexpr std::array<double, 3> kLimit = {2.18166, 2.61799, 2.61799};  // rad, either way
// A carrying pose on the table, well inside the reach, fingers pointing 11.5 deg left of +x.
constexpr PlanarPose kStart{0.30, 0.05, 0.2};

PlanarPose fk(const JointVector& q) {
  const double a1 = q[0], a2 = a1 + q[1], a3 = a2 + q[2];
  return {kL1 * std::cos(a1) + kL2 * std::cos(a2) + kL3 * std::cos(a3),
          kL1 * std::sin(a1) + kL2 * std::sin(a2) + kL3 * std::sin(a3), a3};
}

// Closed-form 3R IK on elbow branch `branch` (+1: elbow joint >= 0). Each joint is taken within
// half a turn of `near`, so that consecutive waypoints never jump by a full turn.
JointVector ik(const PlanarPose& p, int branch, const JointVector& near) {
  const double wx = p.x - kL3 * std::cos(p.heading), wy = p.y - kL3 * std::sin(p.heading);
  const double c2 = (wx * wx + wy * wy - kL1 * kL1 - kL2 * kL2) / (2 * kL1 * kL2);
  if (std::abs(c2) > 1.0) {
    ADD_FAILURE() << "unreachable: " << p.x << ", " << p.y;
    return near;
  }
  JointVector q(3);
  q[1] = branch * std::acos(c2);
  q[0] = std::atan2(wy, wx) - std::atan2(kL2 * std::sin(q[1]), kL1 + kL2 * std::cos(q[1]));
  q[2] = p.heading - q[0] - q[1];
  for (int j = 0; j < 3; ++j) {
    q[j] -= 2 * M_PI * std::round((q[j] - near[j]) / (2 * M_PI));
    if (std::abs(q[j]) > kLimit[j]) ADD_FAILURE() << "joint " << j << " out of limits: " << q[j];
  }
  return q;
}

using PoseCurve = std::function<PlanarPose(double)>;  // s in 0..1 -> bracket pose

// Appends IK waypoints at curve(i / segments) for i = 1..segments, and i = 0 on an empty path.
void appendIk(Path& path, const PoseCurve& curve, int segments, int branch = 1) {
  if (path.empty()) path.push_back(ik(curve(0.0), branch, JointVector::Zero(3)));
  for (int i = 1; i <= segments; ++i)
    path.push_back(ik(curve(static_cast<double>(i) / segments), branch, path.back()));
}

PlanarPose moved(PlanarPose p, double direction, double distance) {
  p.x += distance * std::cos(direction);
  p.y += distance * std::sin(direction);
  return p;
}

// The centre in a straight line, `off` left of the fingers, the heading held.
PoseCurve line(const PlanarPose& from, double off, double length) {
  return [=](double s) { return moved(from, from.heading + off, s * length); };
}

// The heading turned by `by`, the centre held.
PoseCurve turn(const PlanarPose& at, double by) {
  return [=](double s) { return PlanarPose{at.x, at.y, at.heading + s * by}; };
}

// The centre on a counter-clockwise circle of `radius`, always moving `off` left of the
// fingers: the heading turns with the tangent, so the drift is sideways all along.
PoseCurve arc(const PlanarPose& from, double radius, double off, double length) {
  const double phi0 = from.heading + off - M_PI / 2;  // the start, seen from the circle's centre
  const double ox = from.x - radius * std::cos(phi0), oy = from.y - radius * std::sin(phi0);
  return [=](double s) {
    const double phi = phi0 + s * length / radius;
    return PlanarPose{ox + radius * std::cos(phi), oy + radius * std::sin(phi),
                      phi + M_PI / 2 - off};
  };
}

Path path(const PoseCurve& curve, int segments, int branch = 1) {
  Path p;
  appendIk(p, curve, segments, branch);
  return p;
}

PushReport judge(const Path& p, const PushRule& rule = {}) {
  return check::checkPushRule(p, fk, rule);
}

PushRule keepingTheCentreOnTurns() {
  PushRule rule;
  rule.turn_moves_centre = false;
  return rule;
}

PushRule literalTurnClause() {
  PushRule rule;
  rule.turn_moves_centre = true;
  return rule;
}

// How far the chord from -> to points off the fingers at `from`.
double offFingers(const PlanarPose& from, const PlanarPose& to) {
  return std::abs(
      std::remainder(std::atan2(to.y - from.y, to.x - from.x) - from.heading, 2 * M_PI));
}

TEST(ReferenceKinematics, IkInvertsFk) {
  const PlanarPose target{0.28, 0.0, 0.3};
  for (int branch : {1, -1}) {
    const PlanarPose got = fk(ik(target, branch, JointVector::Zero(3)));
    EXPECT_NEAR(got.x, target.x, 1e-12);
    EXPECT_NEAR(got.y, target.y, 1e-12);
    EXPECT_NEAR(std::remainder(got.heading - target.heading, 2 * M_PI), 0.0, 1e-12);
  }
}

TEST(PushRule, AcceptsAStraightPushAlongTheFingers) {
  const PushReport report = judge(path(line(kStart, 0.0, 20 * kMm), 40));
  EXPECT_TRUE(report.ok()) << report.violation->describe();
  EXPECT_GE(report.chords, 10);  // 0.5 mm waypoints: a chord ends at 1 or 1.5 mm
  EXPECT_NEAR(report.pushed, 20 * kMm, 1 * kMm);
  EXPECT_LT(report.worst_deviation, 1 * kDeg);
}

TEST(PushRule, AcceptsAPush35DegreesOffEitherSide) {
  for (double off : {35 * kDeg, -35 * kDeg}) {
    const PushReport report = judge(path(line(kStart, off, 20 * kMm), 40));
    EXPECT_TRUE(report.ok()) << report.violation->describe();
    EXPECT_NEAR(report.worst_deviation, 35 * kDeg, 1 * kDeg);
  }
}

// 0.1 mm waypoints: only the anchor, carried from segment to segment, ever sees 1 mm.
TEST(PushRule, AcceptsManyTinySubStepsAlongTheFingers) {
  const PushReport report = judge(path(line(kStart, 0.0, 20 * kMm), 200));
  EXPECT_TRUE(report.ok()) << report.violation->describe();
  EXPECT_GE(report.chords, 18);
  EXPECT_LT(report.worst_deviation, 1 * kDeg);
}

// Turn 90 deg in place in 1 deg steps, then push 35 deg off the new heading, on the side away
// from the old one: from the old heading the halfway direction would be 80 deg off.
Path turnThenPush() {
  Path p;
  appendIk(p, turn(kStart, 90 * kDeg), 90);
  const PlanarPose turned{kStart.x, kStart.y, kStart.heading + 90 * kDeg};
  appendIk(p, line(turned, 35 * kDeg, 10 * kMm), 20);
  return p;
}

TEST(PushRule, AcceptsATurnInPlaceThenAPushJudgedFromTheNewHeading) {
  for (const PushRule& rule : {PushRule{}, keepingTheCentreOnTurns()}) {
    const PushReport report = judge(turnThenPush(), rule);
    EXPECT_TRUE(report.ok()) << report.violation->describe();
    EXPECT_NEAR(report.worst_deviation, 35 * kDeg, 1 * kDeg);
  }
  PushRule no_turns;  // the turn clause is what lets it through
  no_turns.turn_radius = 0.0;
  const PushReport report = judge(turnThenPush(), no_turns);
  ASSERT_FALSE(report.ok());
  EXPECT_NEAR(report.violation->deviation, 80 * kDeg, 2 * kDeg);
}

TEST(PushRule, RejectsPulling) {
  for (int segments : {1, 50}) {  // one joint-space segment, or 0.1 mm waypoints
    const PushReport report = judge(path(line(kStart, M_PI, 5 * kMm), segments));
    ASSERT_FALSE(report.ok()) << segments;
    EXPECT_GT(report.violation->deviation, 175 * kDeg);
  }
}

// 0.22 mm waypoints 50 deg off: the first chord reaches 1 mm at waypoint 5, the end of segment 4.
TEST(PushRule, RejectsAPush50DegreesOffAndSaysWhere) {
  const Path p = path(line(kStart, 50 * kDeg, 10 * kMm), 45);
  const PushReport report = judge(p);
  ASSERT_FALSE(report.ok());
  EXPECT_EQ(report.violation->segment, 4u);
  EXPECT_DOUBLE_EQ(report.violation->t, 1.0);
  EXPECT_NEAR(report.violation->chord_length, 1.11 * kMm, 0.01 * kMm);
  EXPECT_NEAR(report.violation->deviation, 50 * kDeg, 0.5 * kDeg);
  EXPECT_NEAR(report.worst_deviation, 50 * kDeg, 0.5 * kDeg);
  EXPECT_EQ(report.violation->describe(),
            "pushed 1.1 mm at 50.0 deg off the fingers on segment 4 at t = 1.00");
}

TEST(PushRule, LoosenedBy20DegreesAcceptsThe50DegreePush) {
  PushRule loose;
  loose.max_deviation = 60 * kDeg;
  const PushReport report = judge(path(line(kStart, 50 * kDeg, 10 * kMm), 45), loose);
  EXPECT_TRUE(report.ok()) << report.violation->describe();
  EXPECT_NEAR(report.worst_deviation, 50 * kDeg, 0.5 * kDeg);
}

// Elbow up to elbow down 20 mm ahead, as one straight joint-space segment: end to end the centre
// moves exactly along the fingers, but in between the arm swings out and back.
TEST(PushRule, RejectsASparseSegmentWhoseEndToEndChordLooksAligned) {
  const JointVector a = ik(kStart, 1, JointVector::Zero(3));
  const JointVector b = ik(moved(kStart, kStart.heading, 20 * kMm), -1, JointVector::Zero(3));
  EXPECT_GT((b - a).cwiseAbs().maxCoeff(), 30 * kDeg);  // far apart in joint space
  EXPECT_LT(offFingers(fk(a), fk(b)), 1e-9);
  const PushReport report = judge({a, b});
  ASSERT_FALSE(report.ok());
  EXPECT_EQ(report.violation->segment, 0u);
  EXPECT_GT(report.violation->t, 0.0);
  EXPECT_LT(report.violation->t, 1.0);
}

// Old per-sub-step test: the distance of one step's motion outside the 40 deg cone.
double outsideCone(const PlanarPose& from, const PlanarPose& to) {
  const double off = offFingers(from, to), excess = off - 40 * kDeg;
  const double length = std::hypot(to.x - from.x, to.y - from.y);
  return excess <= 0 ? 0.0 : excess >= M_PI / 2 ? length : length * std::sin(excess);
}

// 40 waypoints 0.3 mm apart on a 150 mm radius, each 54 deg off the fingers: every one is
// within the old 0.25 mm per-step tolerance, but together they carry the piece 12 mm sideways.
TEST(PushRule, RejectsACurvedArcThatDriftsSideways) {
  const Path p = path(arc(kStart, 0.15, 54 * kDeg, 12 * kMm), 40);
  for (size_t s = 0; s + 1 < p.size(); ++s) {
    EXPECT_LE(outsideCone(fk(p[s]), fk(p[s + 1])), 0.25 * kMm) << s;
    // Each waypoint is one walked step of 0.3 mm, more than the turn radius: the literal turn
    // clause cannot re-anchor between them (see the creep test below).
    EXPECT_LE((p[s + 1] - p[s]).cwiseAbs().maxCoeff(), PushRule{}.walk_step) << s;
  }
  for (const PushRule& rule : {PushRule{}, keepingTheCentreOnTurns()}) {
    const PushReport report = judge(p, rule);
    ASSERT_FALSE(report.ok());
    EXPECT_NEAR(report.violation->deviation, 54 * kDeg, 2 * kDeg);
  }
}

// Documents the reach of the literal reading: "the centre stays within 0.25 mm of the anchor
// while the heading changes" moves the anchor at every walked step below 0.25 mm, so a creep
// that turns even slightly is never judged. The arc here is the one above on a 100 mm radius:
// its joint steps are 3 % over walk_step, so each 0.3 mm waypoint is walked as two 0.15 mm
// steps and re-anchored. Keeping the anchor's centre through a turn (turn_moves_centre =
// false, the default) lets the creep add up to a judged chord.
TEST(PushRule, LiteralTurnClauseLetsACreepThatTurnsThrough) {
  Path pull;  // 10 mm backwards in 0.2 mm waypoints while turning 10 deg
  appendIk(
      pull,
      [](double s) {
        PlanarPose p = moved(kStart, kStart.heading + M_PI, s * 10 * kMm);
        p.heading += s * 10 * kDeg;
        return p;
      },
      50);
  const Path drift = path(arc(kStart, 0.1, 54 * kDeg, 12 * kMm), 40);
  for (const Path& p : {pull, drift}) {
    EXPECT_TRUE(judge(p, literalTurnClause()).ok());
    const PushReport strict = judge(p, keepingTheCentreOnTurns());
    ASSERT_FALSE(strict.ok());
    EXPECT_GT(strict.violation->deviation, 50 * kDeg);
  }
}

TEST(PushRule, ReportsTheWorstPastTheFirstViolation) {
  Path p = path(line(kStart, 50 * kDeg, 5 * kMm), 20);
  appendIk(p, line(fk(p.back()), M_PI, 5 * kMm), 20);
  const PushReport report = judge(p);
  ASSERT_FALSE(report.ok());
  EXPECT_NEAR(report.violation->deviation, 50 * kDeg, 1 * kDeg);
  EXPECT_GT(report.worst_deviation, 175 * kDeg);
  EXPECT_GE(report.chords, 8);
}

TEST(PushRule, LeavesATrailingChordUnder1MmUnjudged) {
  const PushReport report = judge(path(line(kStart, M_PI, 0.8 * kMm), 8));
  EXPECT_TRUE(report.ok());
  EXPECT_EQ(report.chords, 0);
}

TEST(PushRule, PathsWithoutMotionPassAndBadInputThrows) {
  EXPECT_TRUE(judge({}).ok());
  EXPECT_TRUE(judge({ik(kStart, 1, JointVector::Zero(3))}).ok());
  EXPECT_THROW(judge({JointVector::Zero(3), JointVector::Zero(2)}), Error);
  PushRule no_walk;
  no_walk.walk_step = 0.0;
  EXPECT_THROW(judge({JointVector::Zero(3), JointVector::Ones(3)}, no_walk), Error);
}

class RealArm : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    robot_ = Robot::load((test::sourceDir() / "config/handeye_sim.yaml").string());
  }
  static void TearDownTestSuite() { robot_.reset(); }

  // The robot's own IK along `curve`, staying on the elbow-up branch.
  static Path ikPath(const PoseCurve& curve, int segments) {
    Path p;
    IkSolutions solutions;
    for (int i = 0; i <= segments; ++i) {
      robot_->ik().solve(curve(static_cast<double>(i) / segments), solutions);
      for (int s = 0; s < solutions.count; ++s)
        if (solutions.branch[s] == 1) p.push_back(solutions.q[s]);
    }
    EXPECT_EQ(p.size(), static_cast<size_t>(segments + 1));
    return p;
  }

  static std::unique_ptr<Robot> robot_;
};
std::unique_ptr<Robot> RealArm::robot_;

TEST_F(RealArm, ReferenceFkAgreesWithTheArmModel) {
  const check::ToolPose tool = check::toolPoseOf(robot_->arm());
  std::mt19937 random(20240607);
  for (int n = 0; n < 1000; ++n) {
    JointVector q(3);
    for (int j = 0; j < 3; ++j)
      q[j] = std::uniform_real_distribution<double>(-kLimit[j], kLimit[j])(random);
    const PlanarPose mine = fk(q), model = tool(q);
    EXPECT_NEAR(mine.x, model.x, 1e-9);
    EXPECT_NEAR(mine.y, model.y, 1e-9);
    EXPECT_NEAR(std::remainder(mine.heading - model.heading, 2 * M_PI), 0.0, 1e-9);
  }
}

TEST_F(RealArm, AStraightPushFromTheIkPluginPassesAndAPullDoesNot) {
  const check::ToolPose tool = check::toolPoseOf(robot_->arm());
  const PushReport push = check::checkPushRule(ikPath(line(kStart, 0.0, 20 * kMm), 40), tool);
  EXPECT_TRUE(push.ok()) << push.violation->describe();
  EXPECT_LT(push.worst_deviation, 1 * kDeg);
  // 0.1 mm waypoints: the model's heading differs by rounding from one to the next, which
  // must not count as a turn in place (PushRule::heading_noise), or few chords get judged.
  const PushReport pull = check::checkPushRule(ikPath(line(kStart, M_PI, 5 * kMm), 50), tool);
  EXPECT_FALSE(pull.ok());
  EXPECT_GE(pull.chords, 4);
}

// The re-check the planner tests use reports the rule with the checker's own words.
TEST_F(RealArm, RecheckPathJudgesTheWholePath) {
  const Path push = ikPath(line(kStart, 0.0, 20 * kMm), 40);
  const Path sideways = ikPath(line(kStart, 50 * kDeg, 10 * kMm), 45);
  const auto& world = robot_->world();
  EXPECT_EQ(test::recheckPath(robot_->arm(), world, push, 0.0005, test::BracketRule{}),
            std::nullopt);
  const auto problem =
      test::recheckPath(robot_->arm(), world, sideways, 0.0005, test::BracketRule{});
  ASSERT_TRUE(problem.has_value());
  EXPECT_NE(problem->find("deg off the fingers on segment 4"), std::string::npos) << *problem;
  EXPECT_EQ(test::recheckPath(robot_->arm(), world, sideways, 0.0005), std::nullopt);
}

// The re-check of a whole result, as `tictactoe --recheck`, manip-bench and the game tests use
// it: a carry judged by the push rule with its piece attached, a phase that only moves the arm
// judged by collisions with the pieces where they stand.
TEST_F(RealArm, RecheckResultJudgesEachPhaseWhereThePiecesStand) {
  const Path push = ikPath(line(kStart, 0.0, 20 * kMm), 40);
  const Path sideways = ikPath(line(kStart, 30 * kDeg, 10 * kMm), 45);
  const PlanarPose held = fk(push.front());
  const auto empty =
      test::makePlugin<CollisionWorld>("sat2d_collision", "{}", nullptr, &robot_->arm());
  Scene table;
  table.objects.push_back(
      {{"piece", Shape::cylinder(0.0185, 0.030), {held.x, held.y, 0.0}, 0.0}, true});
  const Request request = Request::moveTo("piece", {0.0, 0.0});
  const auto judged = [&](const std::vector<Phase>& phases,
                          const std::optional<check::PushRule>& rule = check::PushRule{}) {
    GraspResult result;
    result.phases = phases;
    return check::recheckResult(robot_->arm(), *empty, table, request, result, 0.0005, rule);
  };
  EXPECT_EQ(judged({{PhaseKind::deliver, "piece", push, 0.0, {}}}), std::vector<std::string>{});
  // 30 deg off the fingers keeps the data sheet's 40 deg; a rule of 20 deg (a config's
  // tighter bound, as manip-bench passes it) rejects it.
  EXPECT_EQ(judged({{PhaseKind::deliver, "piece", sideways, 0.0, {}}}), std::vector<std::string>{});
  const auto pushed_off = judged(
      {{PhaseKind::deliver, "piece", ikPath(line(kStart, 50 * kDeg, 10 * kMm), 45), 0.0, {}}});
  ASSERT_EQ(pushed_off.size(), 1u);
  EXPECT_EQ(pushed_off[0].rfind("piece deliver: c-bracket rule broken", 0), 0u) << pushed_off[0];
  check::PushRule tight;
  tight.max_deviation = 20 * kDeg;
  const auto too_far_off = judged({{PhaseKind::deliver, "piece", sideways, 0.0, {}}}, tight);
  ASSERT_EQ(too_far_off.size(), 1u);
  EXPECT_EQ(too_far_off[0].rfind("piece deliver: c-bracket rule broken", 0), 0u) << too_far_off[0];
  // The same straight push without the piece attached: the back plate runs into it.
  const auto not_carried = judged({{PhaseKind::rest, "piece", push, 0.0, {}}});
  ASSERT_EQ(not_carried.size(), 1u);
  EXPECT_EQ(not_carried[0].rfind("piece rest: collision", 0), 0u) << not_carried[0];
  // A hand that may carry any way (no rule): only collisions count.
  EXPECT_EQ(
      judged(
          {{PhaseKind::deliver, "piece", ikPath(line(kStart, 50 * kDeg, 10 * kMm), 45), 0.0, {}}},
          std::nullopt),
      std::vector<std::string>{});
  // A sweep pushes the movable piece on purpose: neither it nor the way back counts it. A fixed
  // piece in the way is reported in both.
  const Path back(push.rbegin(), push.rend());
  const std::vector<Phase> swept = {{PhaseKind::sweep, "", push, 0.0, {}},
                                    {PhaseKind::disengage, "", back, 0.0, {}}};
  EXPECT_EQ(judged(swept), std::vector<std::string>{});
  table.objects.front().movable = false;
  const auto fixed = judged(swept);
  ASSERT_EQ(fixed.size(), 2u);
  EXPECT_EQ(fixed[0].rfind("piece sweep: collision", 0), 0u) << fixed[0];
  EXPECT_EQ(fixed[1].rfind("piece disengage: collision", 0), 0u) << fixed[1];
  table.objects.front().movable = true;
  // A carry of an object the table does not hold is named, not thrown over.
  EXPECT_EQ(judged({{PhaseKind::deliver, "ghost", push, 0.0, {}}}),
            std::vector<std::string>{"ghost deliver: the table has no object 'ghost'"});
  // A phase without waypoints is named, not read past its end.
  EXPECT_EQ(judged({{PhaseKind::deliver, "piece", {}, 0.0, {}}}),
            std::vector<std::string>{"piece deliver: the phase has no waypoints"});
  // Two phases that do not meet: the arm would jump between them.
  table.objects.clear();
  Path away = {push.back(), push.back() + JointVector::Constant(3, 0.01)};
  Path elsewhere = {push.back() + JointVector::Constant(3, 0.02), push.back()};
  const auto jumped =
      judged({{PhaseKind::rest, "", away, 0.0, {}}, {PhaseKind::rest, "", elsewhere, 0.0, {}}});
  ASSERT_EQ(jumped.size(), 1u);
  EXPECT_NE(jumped[0].find("rest: starts 0.010000 rad from where the phase before ended"),
            std::string::npos)
      << jumped[0];
  elsewhere.front() = away.back();
  EXPECT_EQ(
      judged({{PhaseKind::rest, "", away, 0.0, {}}, {PhaseKind::rest, "", elsewhere, 0.0, {}}}),
      std::vector<std::string>{});
}

}  // namespace
}  // namespace manip

// Role `motion_constraint`: the c-bracket rule of the seed thesis. The hand can only push, so a
// carried piece stays in the open bracket only while the bracket centre moves within
// `max_deviation` (40 deg) of the way the fingers point. The robot's data sheet states the rule
// on the continuous motion: walk the path finely, and every chord of 1 mm or more must lie
// within 40 deg of the heading halfway along it.
//
// Judging (admissible): a straight joint-space motion is walked in `walk_step` increments and
// every increment, however short, must (a) move the centre within `push_deviation` of the
// fingers and (b) turn the fingers by at most `max_turn_rate` per metre travelled. Nothing is
// allowed per step in absolute terms, so nothing adds up: the old rule's 0.25 mm per 0.01 rad
// sub-step let 150 sub-steps push a piece 43 mm sideways. (a) and (b) bound every chord of the
// data sheet's walk (at most 1 mm plus one 0.2 deg step, under 2.7 mm here) to push_deviation
// + 2.7 mm * max_turn_rate / 2 off its halfway heading, which the constructor checks is within
// max_deviation: admissible motions joined end to end stay admissible.
//
// Steering (steer): the two moves a pushing hand has are pushing inside the cone and turning.
// The shortest forward path of a car that turns no tighter than `turn_radius` (L. E. Dubins,
// "On curves of minimal length with a constraint on average curvature", American Journal of
// Mathematics 79, 1957; manip/dubins.hpp) never pulls and reaches any heading at any point. The
// bracket follows it with its fingers a fixed `push offset` off the direction of motion: 0
// first, then +-max_push_offset/2 and +-max_push_offset (25 deg). The offsets matter: along
// much of the board a push straight along the fingers would take the wrist past its +-150 deg
// while the same push 20-30 deg off is inside the limits. The path is mapped to joints by IK on
// the arm's branch, one waypoint every `waypoint_spacing` of travel or `waypoint_turn` of
// turning, each piece checked admissible (and halved until it is).
//
// Turning in place (pivot), the thesis's repair (CreateNewQ turns the bracket 5 deg about its
// centre), is not a step the walk above can admit: the data sheet's walk moves its anchor only
// every 1 mm, so a turn that starts up to 1 mm after the anchor is judged against the heading
// before the turn, and a push along the new heading then fails by half the turn. Where the
// anchor lies depends on the whole path and on the checker's step. pivot() therefore makes the
// turn one motion with a push on either side that fixes where the anchor can be:
//  - the lead-in, `kPivotLeadIn` straight along the fingers, is more than twice the rule's
//    1 mm chord, so a judged point lies on it whatever came before, and at the turn the anchor
//    is less than 1 mm behind the centre along the old heading;
//  - the turn keeps the centre within `kPivotDrift`; the first chord judged after it runs from
//    that anchor into the lead-out, between the old heading and the new, so it is within
//    turn / 2 (plus the drift's asin(0.02)) of the halfway heading the rule compares it with,
//    or, if the turn re-anchored (anchor within 0.25 mm), within asin(0.27) of the new heading;
//    `max_pivot`, at most 2 (max_deviation - 5 deg), keeps that inside the cone;
//  - the lead-out, `kPivotLeadOut`, is longer than one chord, so it holds a judged point too,
//    and what follows is judged from a push along the new heading, as after any admissible
//    motion. Pivots join other motions, and each other, end to end.
// Steering keeps to tight arcs: an 8 mm arc is judged correctly wherever the anchor lies.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <numbers>
#include <string>

#include "manip/arm_model.hpp"
#include "manip/carrying.hpp"
#include "manip/ik_solver.hpp"
#include "manip/motion_constraint.hpp"

namespace manip::cbracket {
namespace {

constexpr double kDegree = std::numbers::pi / 180.0;
constexpr int kMaxHalvings = 6;
constexpr double kPlannerArcMargin = 1.25;
// The longest chord the data sheet's walk judges: 1 mm, plus one walk step of 0.2 deg of the
// shoulder with the arm stretched (0.48 m * 3.5 mrad = 1.7 mm).
constexpr double kLongestJudgedChord = 0.0027;
constexpr double kMaxTurnRadius = 0.1;  // m
// The pivot's pushes and the room it leaves (see the header comment): the data sheet's chord
// is 1 mm.
constexpr double kPivotLeadIn = 0.0025;         // m, > 2 chords
constexpr double kPivotLeadOut = 0.0015;        // m, > 1 chord
constexpr double kPivotDrift = 0.00002;         // m, the centre's wander while turning
constexpr double kPivotMargin = 5.0 * kDegree;  // of max_deviation, for the drift and the IK

// Not PluginParams's numbers: tests pin turn_radius's "(got 1e+06)" in this form.
std::string shown(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", value);
  return text;
}

struct Bracket {
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  Eigen::Vector2d fingers = Eigen::Vector2d::UnitX();  // unit
  double heading() const { return std::atan2(fingers.y(), fingers.x()); }
};

class CBracket : public MotionConstraint {
 public:
  explicit CBracket(PluginContext& context) : arm_(context.arm), ik_(context.ik) {
    if (!arm_ || !ik_) throw Error("cbracket needs an arm_model and an ik_solver");
    planar_ = arm_->planarChain();
    PluginParams& params = context.params;
    max_deviation_ = params.number("max_deviation", 40.0 * kDegree);
    push_deviation_ = params.number("push_deviation", 27.0 * kDegree);
    max_push_offset_ = params.number("max_push_offset", 25.0 * kDegree);
    turn_radius_ = params.number("turn_radius", 0.008);
    max_turn_rate_ = params.number("max_turn_rate", 1.25 / turn_radius_);
    walk_step_ = params.number("walk_step", 0.1 * kDegree);
    waypoint_spacing_ = params.number("waypoint_spacing", 0.005);
    waypoint_turn_ = params.number("waypoint_turn", 1.0 * kDegree);
    max_joint_jump_ = params.number("max_joint_jump", 0.3);
    if (max_deviation_ <= 0.0 || max_deviation_ >= std::numbers::pi / 2)
      params.fail("max_deviation", "'max_deviation' must be between 0 and pi/2 radians");
    if (push_deviation_ < 0.0 || push_deviation_ >= max_deviation_)
      params.fail("push_deviation", "'push_deviation' must be between 0 and max_deviation");
    if (!(turn_radius_ > 0.0)) params.fail("turn_radius", "'turn_radius' must be positive");
    // A Dubins path is a few turns of this radius, and every metre of it is walked and followed
    // by IK: a radius beyond the arm's reach gives paths no arm can follow, kilometres long.
    if (turn_radius_ > kMaxTurnRadius)
      params.fail("turn_radius", "'turn_radius' must be at most " + shown(kMaxTurnRadius) +
                                     " m (got " + shown(turn_radius_) + ")");
    if (max_push_offset_ < 0.0 || max_push_offset_ > push_deviation_ - 2.0 * kDegree)
      params.fail("max_push_offset",
                  "'max_push_offset' must be between 0 and push_deviation - 2 deg (the rest is "
                  "room for the joint interpolation between waypoints)");
    if (max_turn_rate_ * turn_radius_ < 1.0)
      params.fail("max_turn_rate", "'max_turn_rate' must allow the arcs of 'turn_radius'");
    if (push_deviation_ + kLongestJudgedChord * max_turn_rate_ / 2 > max_deviation_)
      params.fail("max_turn_rate",
                  "push_deviation + 2.7 mm * max_turn_rate / 2 must stay within max_deviation, "
                  "or chords of the rule's walk could leave the cone (raise turn_radius or lower "
                  "max_turn_rate or push_deviation)");
    checkEffortRanges(params);
    const double widest_pivot = std::max(0.0, 2.0 * (max_deviation_ - kPivotMargin));
    max_pivot_ = params.number("max_pivot", widest_pivot);
    params.requireRange("max_pivot", max_pivot_, 0.0, widest_pivot,
                        " rad (0 for none, at most 2 (max_deviation - 5 deg))");
    cos_push_deviation_ = std::cos(push_deviation_);
    // The pushes a planner may try, straight along the fingers first.
    model_.push_offsets = {0.0};
    if (max_push_offset_ > 0.0)
      model_.push_offsets.insert(
          model_.push_offsets.end(),
          {max_push_offset_ / 2, -max_push_offset_ / 2, max_push_offset_, -max_push_offset_});
    // Planners follow their arcs by IK a few millimetres apart, whose joint interpolation
    // turns faster than the arc in places: they get a quarter more room than the steering,
    // which follows its arcs every waypoint_turn (10 mm with the default 8 mm).
    model_.turn_radius = kPlannerArcMargin * turn_radius_;
    model_.max_joint_jump = max_joint_jump_;
    model_.max_pivot = max_pivot_;
    model_.pivot_lead_in = kPivotLeadIn;
    model_.pivot_lead_out = kPivotLeadOut;
  }

  const CarryingModel* carrying() const override { return &model_; }

  std::unique_ptr<MotionConstraint> clone() const override {
    return std::make_unique<CBracket>(*this);
  }

  // No trigonometry in the walk: with unit finger directions f0, f1 at the ends of a walk
  // step, the turn is at most |f0 x f1| / (f0 . f1) (tan >= angle), and the step's direction is
  // compared with f0 + f1, the direction halfway. On a planar arm the walk's tool frames come
  // from PlanarChain::Walk, a complex multiplication per joint and step.
  bool admissible(const JointVector& from, const JointVector& to) const override {
    return walk(from, to, [this](const Bracket& previous, const Bracket& here) {
      return admissibleStep(previous, here);
    });
  }

  // Backward motions are run from `to` to `from`: they follow the Dubins path of the bracket
  // turned round (heading + pi), which is the forward path from `to` to `from` traced back.
  bool steer(const JointVector& from, const JointVector& to, Motion motion,
             Path& waypoints) const override {
    // Copies: `from` or `to` may be an element of `waypoints`, which appending moves.
    const JointVector start = from, goal = to;
    const Bracket b = bracket(goal);
    return steerTo(start, b.centre, b.heading(), false, &goal, motion, waypoints);
  }

  // Arrives at the target's position with the fingers the way a straight push from `from`
  // would point them, so the motion is a turn (an arc) and then a straight push.
  bool steerToward(const JointVector& from, const JointVector& target, Motion motion,
                   Path& waypoints) const override {
    const JointVector start = from;  // may be an element of `waypoints`
    const Eigen::Vector2d a = bracket(start).centre, b = bracket(target).centre;
    if ((b - a).norm() < 1e-9) return false;
    // Forwards or (turned round) backwards, the car drives from a towards b.
    return steerTo(start, b, std::atan2(b.y() - a.y(), b.x() - a.x()), true, nullptr, motion,
                   waypoints);
  }

  // Lead-in, the turn about the centre, lead-out; backward, the same motion traced back from
  // its end (the lead-out back, the turn undone, the lead-in back).
  bool pivot(const JointVector& from, double turn, Motion motion, Path& waypoints) const override {
    if (!(std::abs(turn) <= max_pivot_) || turn == 0.0) return false;
    const JointVector start = from;  // may be an element of `waypoints`
    const size_t first = waypoints.size();
    const Bracket b = bracket(start);
    const bool forward = motion == Motion::forward;
    const double sense = forward ? 1.0 : -1.0;
    const double lead_first = forward ? kPivotLeadIn : kPivotLeadOut;
    const double lead_second = forward ? kPivotLeadOut : kPivotLeadIn;
    const double h0 = b.heading(), h1 = wrapAngle(h0 + sense * turn);
    const Eigen::Vector2d centre = b.centre + sense * lead_first * direction(h0);
    const auto along = [sense](const Eigen::Vector2d& p, double heading, double distance) {
      const Eigen::Vector2d at = p + sense * distance * direction(heading);
      return PlanarPose{at.x(), at.y(), heading};
    };
    const auto first_lead = [&](double d) { return along(b.centre, h0, d); };
    const auto spin = [&](double a) {
      return PlanarPose{centre.x(), centre.y(), wrapAngle(h0 + sense * a)};
    };
    const auto second_lead = [&](double d) { return along(centre, h1, d); };
    const auto in_place = [this](const JointVector& p, const JointVector& q) {
      return staysInPlace(p, q);
    };
    JointVector q = start;
    bool ok = followCurve(*ik_, *this, first_lead, 0.0, lead_first, motion, max_joint_jump_,
                          kMaxHalvings, q, waypoints);
    const int pieces = std::max(1, static_cast<int>(std::ceil(std::abs(turn) / waypoint_turn_)));
    for (int k = 1; ok && k <= pieces; ++k)
      ok = followCurve(*ik_, in_place, spin, turn * (k - 1) / pieces, turn * k / pieces, motion,
                       max_joint_jump_, kMaxHalvings, q, waypoints);
    ok = ok && followCurve(*ik_, *this, second_lead, 0.0, lead_second, motion, max_joint_jump_,
                           kMaxHalvings, q, waypoints);
    if (!ok) waypoints.resize(first);
    return ok;
  }

 private:
  // The effort of judging and steering a motion: walk steps per motion, waypoints per metre or
  // radian. Finer than these bounds a single steer takes seconds; coarser, the judged points or
  // the IK points lie too far apart to mean anything for the rule.
  void checkEffortRanges(PluginParams& params) const {
    // The degrees go with the unit: these messages say them before the value, not after.
    params.requireRange("walk_step", walk_step_, 0.01 * kDegree, 0.2 * kDegree,
                        " rad (0.01 to 0.2 deg)");
    params.requireRange("waypoint_spacing", waypoint_spacing_, 0.0005, 0.05, " m");
    params.requireRange("waypoint_turn", waypoint_turn_, 0.1 * kDegree, 10.0 * kDegree,
                        " rad (0.1 to 10 deg)");
    params.requireRange("max_joint_jump", max_joint_jump_, 0.05, std::numbers::pi, " rad");
  }

  // The motion from `from` to `centre`, arriving with the fingers at `heading` (or, if
  // `car_heading`, moving that way), and at the joint configuration `to` if given. The
  // shortest Dubins word first; a longer one, or another push offset, when the shorter ones
  // leave the joint limits (the wrist's +-150 deg) or the branch.
  bool steerTo(const JointVector& from, const Eigen::Vector2d& centre, double heading,
               bool car_heading, const JointVector* to, Motion motion, Path& waypoints) const {
    const Bracket a = bracket(from);
    const PlanarPose start{a.centre.x(), a.centre.y(), a.heading()};
    const double flip = motion == Motion::backward ? std::numbers::pi : 0.0;
    const size_t first = waypoints.size();
    Path shortest_start;  // what the shortest word got through, should none get there
    for (const double offset : model_.push_offsets) {
      // The car's heading is the direction of motion: the fingers plus the offset (turned
      // round for backward motions).
      const double turn = flip + offset;
      const PlanarPose car_to{centre.x(), centre.y(),
                              car_heading ? heading : wrapAngle(heading + turn)};
      for (int rank = 0; rank < 6; ++rank) {
        const FingerDubins path(start, car_to, turn_radius_, turn, rank);
        if (!path.valid()) break;
        waypoints.resize(first);
        if (followPath(path, from, to, motion, waypoints)) return true;
        if (offset == 0.0 && rank == 0)
          shortest_start.assign(waypoints.begin() + static_cast<long>(first), waypoints.end());
      }
    }
    // None gets there: leave the shortest word's start, which a planner can still grow along.
    waypoints.resize(first);
    waypoints.insert(waypoints.end(), shortest_start.begin(), shortest_start.end());
    return false;
  }

  // The waypoints of one Dubins path from `from`, ending exactly at `to` if given. A coarse
  // pass (IK alone, every few centimetres) first: most paths that fail leave the joint limits
  // or the branch, and that is found at a fraction of the cost of the full walk.
  bool followPath(const FingerDubins& path, const JointVector& from, const JointVector* to,
                  Motion motion, Path& waypoints) const {
    if (!reachable(path, from)) return false;
    JointVector previous = from;
    const size_t first = waypoints.size();
    const auto pose_at = [&path](double distance) { return path.at(distance); };
    double done = 0.0;
    for (int segment = 0; segment < 3; ++segment) {
      const double length = path.path().segmentLength(segment);
      if (length <= 1e-12) continue;
      const int pieces = pieceCount(path.path(), segment, 1.0);
      for (int k = 1; k <= pieces; ++k)
        if (!followCurve(*ik_, *this, pose_at, done + length * (k - 1) / pieces,
                         done + length * k / pieces, motion, model_.max_joint_jump, kMaxHalvings,
                         previous, waypoints))
          return false;
      done += length;
    }
    if (!to) return waypoints.size() > first;
    // The last IK point is `to`'s pose; it must be `to` itself, not another branch's solution.
    if ((previous - *to).cwiseAbs().maxCoeff() > 1e-6) return false;
    if (waypoints.size() > first)
      waypoints.back() = *to;
    else
      waypoints.push_back(*to);
    return true;
  }

  // Pieces for one segment of `path`, `coarseness` times longer than the waypoints'.
  int pieceCount(const DubinsPath& path, int segment, double coarseness) const {
    const double length = path.segmentLength(segment);
    const bool straight = path.turn(segment) == DubinsPath::Turn::straight;
    return std::max(1, static_cast<int>(std::ceil(
                           straight ? length / (waypoint_spacing_ * coarseness)
                                    : length / turn_radius_ / (waypoint_turn_ * coarseness))));
  }

  // IK along the path every 8 waypoints' worth, each solution near the one before.
  bool reachable(const FingerDubins& path, JointVector q) const {
    double done = 0.0;
    for (int segment = 0; segment < 3; ++segment) {
      const double length = path.path().segmentLength(segment);
      if (length <= 1e-12) continue;
      const int pieces = pieceCount(path.path(), segment, 8.0);
      for (int k = 1; k <= pieces; ++k)
        if (!ik_->nearestSolution(path.at(done + length * k / pieces), 4.0 * model_.max_joint_jump,
                                  q))
          return false;
      done += length;
    }
    return true;
  }

  // Each walk step from `from` to `to`, as the brackets at its two ends, to `visit` until it
  // says false. On a planar arm the tool frames come from PlanarChain::Walk, a complex
  // multiplication per joint and step.
  template <class Visit>
  bool walk(const JointVector& from, const JointVector& to, const Visit& visit) const {
    const double longest = (to - from).cwiseAbs().maxCoeff();
    const int steps = std::max(1, static_cast<int>(std::ceil(longest / walk_step_)));
    if (planar_) {
      PlanarChain::Walk chain(*planar_, from, to, steps);
      Bracket previous = bracketAt(chain.tool());
      for (int k = 1; k <= steps; ++k) {
        chain.next();
        const Bracket here = bracketAt(chain.tool());
        if (!visit(previous, here)) return false;
        previous = here;
      }
      return true;
    }
    Bracket previous = bracket(from);
    for (int k = 1; k <= steps; ++k) {
      const Bracket here = bracket(from + (to - from) * (static_cast<double>(k) / steps));
      if (!visit(previous, here)) return false;
      previous = here;
    }
    return true;
  }

  // The straight joint motion p -> q keeps the bracket centre within kPivotDrift of p's, at
  // every walk step.
  bool staysInPlace(const JointVector& p, const JointVector& q) const {
    const Eigen::Vector2d centre = bracket(p).centre;
    return walk(p, q, [&centre](const Bracket&, const Bracket& here) {
      return (here.centre - centre).norm() <= kPivotDrift;
    });
  }

  static Eigen::Vector2d direction(double heading) {
    return {std::cos(heading), std::sin(heading)};
  }

  // One walk step from `previous` to `here`: (a) and (b) of the rule above.
  bool admissibleStep(const Bracket& previous, const Bracket& here) const {
    const Eigen::Vector2d moved = here.centre - previous.centre;
    const double length = moved.norm();
    const double along = previous.fingers.dot(here.fingers);
    const double across =
        std::abs(previous.fingers.x() * here.fingers.y() - previous.fingers.y() * here.fingers.x());
    if (along <= 0.0 || across > max_turn_rate_ * length * along) return false;
    if (length > 1e-12) {
      const Eigen::Vector2d middle = previous.fingers + here.fingers;
      if (moved.dot(middle) < cos_push_deviation_ * length * middle.norm()) return false;
    }
    return true;
  }

  static Bracket bracketAt(const planar::Frame2& tool) { return {tool.t, {tool.c, tool.s}}; }

  Bracket bracket(const JointVector& q) const {
    if (planar_) {
      PlanarChain::Frames frames;
      planar_->frames(q, frames);
      return bracketAt(frames[static_cast<size_t>(planar_->dof() + 1)]);
    }
    const Eigen::Isometry3d t = arm_->toolFrame(q);
    return {t.translation().head<2>(),
            Eigen::Vector2d(t.linear()(0, 0), t.linear()(1, 0)).normalized()};
  }

  const ArmModel* arm_;
  const IkSolver* ik_;
  const PlanarChain* planar_ = nullptr;  // the arm's closed form, if it is planar
  double max_deviation_, push_deviation_, max_push_offset_, turn_radius_, max_turn_rate_;
  double walk_step_, max_pivot_;
  double waypoint_spacing_, waypoint_turn_, max_joint_jump_, cos_push_deviation_;
  CarryingModel model_;
};

}  // namespace
}  // namespace manip::cbracket

MANIP_PLUGIN(manip::MotionConstraint, "cbracket", manip::cbracket::CBracket)

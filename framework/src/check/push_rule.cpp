// The data sheet's carrying rule, judged on the continuous motion: each straight joint-space
// segment is walked in steps of at most `walk_step`, and the bracket centre is compared with an
// anchor that carries over from one segment to the next. A chord of 1 mm or more is judged
// against the heading halfway between its ends; a turn in place re-anchors without a test.
#include "manip/check/push_rule.hpp"

#include <algorithm>
#include <iomanip>
#include <sstream>
#include <utility>

namespace manip::check {
namespace {

constexpr double kDegree = M_PI / 180.0;
// More walked points than any real path needs; beyond it the input is a mistake, and the walk
// count would no longer fit an int.
constexpr double kMaxStepsPerSegment = 1e7;

// a - b wrapped into [-pi, pi]. Written here rather than shared so that the checker has no
// code in common with what it checks.
double angleDiff(double a, double b) { return std::remainder(a - b, 2.0 * M_PI); }

void validate(const Path& path, const PushRule& rule) {
  if (!(rule.walk_step > 0.0) || !(rule.chord > 0.0))
    throw Error("push rule: walk_step and chord must be positive");
  for (size_t i = 0; i < path.size(); ++i) {
    if (path[i].size() != path.front().size()) {
      std::ostringstream what;
      what << "push rule: waypoint " << i << " has " << path[i].size() << " joints, waypoint 0 has "
           << path.front().size();
      throw Error(what.str());
    }
    if (!path[i].allFinite())
      throw Error("push rule: waypoint " + std::to_string(i) + " is not finite");
  }
}

// Equal steps along a -> b such that no joint changes by more than `step` in one.
int walkSteps(const JointVector& a, const JointVector& b, double step) {
  if (a.size() == 0) return 1;
  const double steps = std::ceil((b - a).cwiseAbs().maxCoeff() / step);
  if (steps > kMaxStepsPerSegment) throw Error("push rule: a segment too long to walk");
  return std::max(1, static_cast<int>(steps));
}

// The anchor and the running report of one continuous motion.
class ChordJudge {
 public:
  ChordJudge(const PushRule& rule, const PlanarPose& start) : rule_(rule), anchor_(start) {}

  void visit(const PlanarPose& here, size_t segment, double t) {
    const double length = std::hypot(here.x - anchor_.x, here.y - anchor_.y);
    const double turned = angleDiff(here.heading, anchor_.heading);
    if (length >= rule_.chord) {
      judge(here, length, turned, segment, t);
      anchor_ = here;
    } else if (length < rule_.turn_radius && std::abs(turned) > rule_.heading_noise) {
      // A turn in place: a push after it is judged from the new heading.
      if (rule_.turn_moves_centre)
        anchor_ = here;
      else
        anchor_.heading = here.heading;
    }
  }

  PushReport take() && { return std::move(report_); }

 private:
  void judge(const PlanarPose& here, double length, double turned, size_t segment, double t) {
    const double halfway = anchor_.heading + turned / 2.0;
    const double direction = std::atan2(here.y - anchor_.y, here.x - anchor_.x);
    const double deviation = std::abs(angleDiff(direction, halfway));
    ++report_.chords;
    report_.pushed += length;
    report_.worst_deviation = std::max(report_.worst_deviation, deviation);
    if (deviation > rule_.max_deviation + rule_.slack && !report_.violation)
      report_.violation = PushViolation{segment, t, length, deviation};
  }

  const PushRule& rule_;
  PlanarPose anchor_;
  PushReport report_;
};

}  // namespace

std::string PushViolation::describe() const {
  std::ostringstream out;
  out << std::fixed << std::setprecision(1) << "pushed " << chord_length * 1000.0 << " mm at "
      << deviation / kDegree << " deg off the fingers on segment " << segment
      << std::setprecision(2) << " at t = " << t;
  return out.str();
}

PushReport checkPushRule(const Path& path, const ToolPose& tool, const PushRule& rule) {
  validate(path, rule);
  if (path.empty()) return {};
  ChordJudge judge(rule, tool(path.front()));
  for (size_t s = 0; s + 1 < path.size(); ++s) {
    const JointVector& a = path[s];
    const JointVector& b = path[s + 1];
    const int steps = walkSteps(a, b, rule.walk_step);
    // k = 0 is the previous segment's end, already visited.
    for (int k = 1; k <= steps; ++k) {
      const double t = static_cast<double>(k) / steps;
      // The last point is the waypoint itself, free of interpolation rounding.
      const JointVector q = k == steps ? b : JointVector(a + (b - a) * t);
      judge.visit(tool(q), s, t);
    }
  }
  return std::move(judge).take();
}

ToolPose toolPoseOf(const ArmModel& arm) {
  // The general chain, not the closed form the constraint uses: the check stays independent.
  return [&arm](const JointVector& q) { return planarPose(arm.toolFrame(q)); };
}

}  // namespace manip::check

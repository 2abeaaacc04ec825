// Role `motion_constraint`: the seed thesis's c-bracket predicate. The hand can only push, so a
// carried piece stays in the open bracket only while the bracket centre moves roughly the way
// the fingers point:
//   i-iv  centre positions and the bracket's heading before the step; direction of motion;
//         the angle between the two
//   v     more than `max_deviation` (40 deg) apart: CreateNewQ, a new step that keeps the
//         centre where it is and turns the bracket by `rotate_step` (5 deg) towards the goal,
//         solved by IK on the branch of the configuration it starts from.
// Repeated repairs make the bracket turn about the object until it can push it onwards.
//
// A step whose centre stays within `position_tolerance` of the cone of admissible directions
// is admissible too: a pure rotation about the centre moves the centre a fraction of a
// millimetre when interpolated in joint space, and the bracket's clearance (2.75 mm either
// side of a 37 mm piece) absorbs far more than that.
#include <cmath>
#include <numbers>

#include "manip/arm_model.hpp"
#include "manip/ik_solver.hpp"
#include "manip/motion_constraint.hpp"

namespace manip::cbracket {
namespace {

class CBracket : public MotionConstraint {
 public:
  explicit CBracket(PluginContext& context) : arm_(context.arm), ik_(context.ik) {
    if (!arm_ || !ik_) throw Error("cbracket needs an arm_model and an ik_solver");
    max_deviation_ = context.params.number("max_deviation", 40.0 * std::numbers::pi / 180.0);
    rotate_step_ = context.params.number("rotate_step", 5.0 * std::numbers::pi / 180.0);
    tolerance_ = context.params.number("position_tolerance", 0.00025);
    max_joint_jump_ = context.params.number("max_joint_jump", 0.5);
    if (max_deviation_ <= 0.0 || max_deviation_ >= std::numbers::pi)
      context.params.fail("max_deviation", "'max_deviation' must be between 0 and pi radians");
    if (rotate_step_ <= 0.0 || rotate_step_ > std::numbers::pi / 4)
      context.params.fail("rotate_step", "'rotate_step' must be between 0 and pi/4 radians");
    if (tolerance_ < 0.0)
      context.params.fail("position_tolerance", "'position_tolerance' must not be negative");
    if (max_joint_jump_ <= 0.0)
      context.params.fail("max_joint_jump", "'max_joint_jump' must be positive");
    cos_deviation_ = std::cos(max_deviation_);
    tan_deviation_ = std::tan(max_deviation_);
  }

  // Planners check consecutive sub-steps, so one step's `to` is the next one's `from`: its
  // bracket state is kept instead of computed again.
  bool admissible(const JointVector& from, const JointVector& to) const override {
    const Centre a = from.size() == last_q_.size() && from == last_q_ ? last_ : centre(from);
    last_ = centre(to);
    last_q_ = to;
    return distanceToCone(last_.position - a.position, a.fingers) <= tolerance_;
  }

  bool repair(const JointVector& from, const JointVector& goal, Motion motion,
              JointVector& repaired) const override {
    const PlanarPose start = bracket(from), target = bracket(goal);
    // Forward, the fingers should come to point at the goal; backward (growing from the goal)
    // at the node we grew from, which lies away from the goal.
    Eigen::Vector2d wanted(target.x - start.x, target.y - start.y);
    if (motion == Motion::backward) wanted = -wanted;
    const double wanted_heading =
        wanted.squaredNorm() > 1e-18 ? std::atan2(wanted.y(), wanted.x()) : target.heading;
    const double turn = wrapAngle(wanted_heading - start.heading);
    const double step = std::copysign(std::min(rotate_step_, std::abs(turn)), turn);
    if (std::abs(step) < 1e-12) return false;
    ik_->solve({start.x, start.y, wrapAngle(start.heading + step)}, solutions_);
    double best = max_joint_jump_;
    int chosen = -1;
    for (int s = 0; s < solutions_.count; ++s) {
      const double jump = (solutions_.q[s] - from).cwiseAbs().maxCoeff();
      if (jump <= best) {
        best = jump;
        chosen = s;
      }
    }
    if (chosen < 0) return false;  // the nearest solution is on the other branch, or none
    repaired = solutions_.q[chosen];
    return true;
  }

 private:
  // The bracket centre and the unit direction its fingers point, in the plane.
  struct Centre {
    Eigen::Vector2d position = Eigen::Vector2d::Zero();
    Eigen::Vector2d fingers = Eigen::Vector2d::UnitX();
  };
  Centre centre(const JointVector& q) const {
    const Eigen::Isometry3d t = arm_->toolFrame(q);
    return {t.translation().head<2>(),
            Eigen::Vector2d(t.linear()(0, 0), t.linear()(1, 0)).normalized()};
  }

  PlanarPose bracket(const JointVector& q) const {
    const Eigen::Isometry3d t = arm_->toolFrame(q);
    return {t.translation().x(), t.translation().y(),
            std::atan2(t.linear()(1, 0), t.linear()(0, 0))};
  }

  // How far `motion` lies outside the cone of directions within max_deviation of `fingers`.
  double distanceToCone(const Eigen::Vector2d& motion, const Eigen::Vector2d& fingers) const {
    const double along = motion.dot(fingers);
    const double across = std::abs(fingers.x() * motion.y() - fingers.y() * motion.x());
    const double length = std::hypot(along, across);
    if (length <= 0.0 || along >= length * cos_deviation_) return 0.0;  // inside the cone
    // Outside: the distance to the nearer edge ray, or to the apex if behind both.
    const double edge_along = along * cos_deviation_ + across * std::sin(max_deviation_);
    if (edge_along <= 0.0) return length;
    return std::abs(across - along * tan_deviation_) * cos_deviation_;
  }

  const ArmModel* arm_;
  const IkSolver* ik_;
  double max_deviation_, rotate_step_, tolerance_, max_joint_jump_;
  double cos_deviation_, tan_deviation_;
  mutable IkSolutions solutions_;  // scratch: repairs allocate nothing
  mutable JointVector last_q_;     // the last step's end and its bracket centre
  mutable Centre last_;
};

}  // namespace
}  // namespace manip::cbracket

MANIP_PLUGIN(manip::MotionConstraint, "cbracket", manip::cbracket::CBracket)

// Role `ik_solver`: closed-form inverse kinematics of a planar 3R arm, after the four steps of
// the seed thesis (after Spong, Hutchinson and Vidyasagar, "Robot Modeling and Control"):
//   I   wrist position = tool position - L3 * (cos phi, sin phi)
//   II  elbow angle from the law of cosines, both signs (elbow-up and elbow-down)
//   III shoulder angle from the wrist direction and the elbow triangle
//   IV  wrist angle = phi - (shoulder + elbow)
// Link lengths, zero-angle offsets, axis signs and limits come from the arm model, so any
// planar 3R arm described by a URDF works. Each angle is also tried 2*pi away, since a
// solution outside (-pi, pi] may still fit wide joint limits.
#include <cmath>
#include <numbers>
#include <optional>

#include "manip/arm_model.hpp"
#include "manip/ik_solver.hpp"

namespace manip::planar3_ik {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

class Planar3AnalyticIk : public IkSolver {
 public:
  explicit Planar3AnalyticIk(PluginContext& context) {
    if (!context.arm) throw Error("planar3_analytic_ik needs an arm_model");
    const ArmModel& arm = *context.arm;
    if (arm.dof() != 3)
      throw Error("planar3_analytic_ik solves arms with exactly 3 joints; this arm has " +
                  std::to_string(arm.dof()));
    const std::optional<PlanarChain> chain = planarChainOf(arm);
    if (!chain)
      throw Error(
          "planar3_analytic_ik: the arm is not planar (every joint must turn about the base z "
          "axis)");
    PlanarChain::Frames frames;
    const JointVector zero = JointVector::Zero(chain->dof());
    chain->frames(zero, frames);
    Eigen::Vector2d p[4];
    for (int j = 0; j < 3; ++j) {
      sign_[j] = chain->joints()[static_cast<size_t>(j)].sign;
      p[j] = frames[static_cast<size_t>(j + 1)].t;
      lower_[j] = arm.joints()[j].lower;
      upper_[j] = arm.joints()[j].upper;
      wraps_[j] = lower_[j] < -std::numbers::pi || upper_[j] > std::numbers::pi;
      any_wraps_ = any_wraps_ || wraps_[j];
    }
    const planar::Frame2& tool = frames[4];
    p[3] = tool.t;
    base_ = p[0];
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector2d d = p[k + 1] - p[k];
      length_[k] = d.norm();
      direction_[k] = std::atan2(d.y(), d.x());
    }
    if (length_[0] < 1e-6 || length_[1] < 1e-6)
      throw Error("planar3_analytic_ik: the first two links must have length (got " +
                  std::to_string(length_[0]) + " m and " + std::to_string(length_[1]) + " m)");
    heading_offset_ = std::atan2(tool.s, tool.c);
    const Eigen::Isometry3d tool_at_zero = arm.toolFrame(zero);
    tool_height_ = tool_at_zero.translation().z();
    tool_rotation_at_zero_ = tool_at_zero.linear();
  }

  // A 3-D goal this arm can reach is at its tool's height, turned from the tool's orientation
  // at q = 0 only about +z: its heading is the planar one.
  void solvePose(const PoseGoal& goal, const JointVector& seed, IkSolutions& out) const override {
    out.count = 0;
    out.failure = IkFailure::unsupported_goal;
    if (!goal.position.allFinite() || !goal.orientation.coeffs().allFinite()) {
      out.failure = IkFailure::invalid_target;
      return;
    }
    if (goal.position_only || std::abs(goal.position.z() - tool_height_) > 1e-6) return;
    const Eigen::Matrix3d turn =
        goal.orientation.normalized().toRotationMatrix() * tool_rotation_at_zero_.transpose();
    if (std::abs(turn(2, 2) - 1.0) > 1e-9) return;
    solve({goal.position.x(), goal.position.y(),
           heading_offset_ + std::atan2(turn(1, 0), turn(0, 0))},
          out);
    sortNearest(out, seed);
  }

  void solve(const PlanarPose& target, IkSolutions& out) const override {
    out.count = 0;
    out.failure = IkFailure::none;
    if (!std::isfinite(target.x) || !std::isfinite(target.y) || !std::isfinite(target.heading)) {
      out.failure = IkFailure::invalid_target;
      return;
    }
    const double sum = target.heading - heading_offset_;  // sum of the geometric joint angles
    const double last = direction_[2] + sum;
    const Eigen::Vector2d wrist(target.x - length_[2] * std::cos(last) - base_.x(),
                                target.y - length_[2] * std::sin(last) - base_.y());
    if (std::abs(sum) > 100.0) {  // a heading this far from (-pi, pi] is a caller's mistake
      out.failure = IkFailure::invalid_target;
      return;
    }
    const double l1 = length_[0], l2 = length_[1];
    double cos_elbow = (wrist.squaredNorm() - l1 * l1 - l2 * l2) / (2.0 * l1 * l2);
    constexpr double kSlack = 1e-12;
    if (cos_elbow > 1.0 + kSlack) {
      out.failure = IkFailure::too_far;
      return;
    }
    if (cos_elbow < -1.0 - kSlack) {
      out.failure = IkFailure::too_close;
      return;
    }
    cos_elbow = std::clamp(cos_elbow, -1.0, 1.0);
    const double sin_elbow = std::sqrt(1.0 - cos_elbow * cos_elbow);
    const double elbow = std::acos(cos_elbow);
    const bool single = sin_elbow < 1e-12;
    // Step III for both branches with one atan2 each: the shoulder direction is the wrist
    // direction turned back by the elbow triangle's angle, atan2(l2 sin b, l1 + l2 cos b).
    const double k1 = l1 + l2 * cos_elbow;
    for (int branch : {1, -1}) {
      const double k2 = branch * l2 * sin_elbow;
      const double alpha =
          std::atan2(k1 * wrist.y() - k2 * wrist.x(), k1 * wrist.x() + k2 * wrist.y());
      const double beta = branch * elbow;  // angle between link 1 and link 2
      const double g1 = alpha - direction_[0];
      const double g2 = beta - (direction_[1] - direction_[0]);
      const double g3 = sum - g1 - g2;
      addWithinLimits({sign_[0] * g1, sign_[1] * g2, sign_[2] * g3}, single ? 0 : branch, out);
      if (single) break;
    }
    if (out.count == 0) out.failure = IkFailure::joint_limits;
  }

 private:
  // Adds every 2*pi-equivalent of `q` that lies inside the limits. Only arms whose limits
  // reach past +-pi can have more than one; the common case is one comparison per joint.
  void addWithinLimits(const std::array<double, 3>& q, int branch, IkSolutions& out) const {
    if (!any_wraps_) {
      JointVector& solution = out.q[out.count];
      solution.resize(3);
      for (int j = 0; j < 3; ++j) {
        const double wrapped = wrapNear(q[j]);
        if (wrapped < lower_[j] - 1e-12 || wrapped > upper_[j] + 1e-12) return;
        solution[j] = std::clamp(wrapped, lower_[j], upper_[j]);
      }
      out.branch[out.count++] = branch;
      return;
    }
    std::array<double, 3> options[3];
    int option_count[3] = {0, 0, 0};
    for (int j = 0; j < 3; ++j) {
      const double wrapped = wrapNear(q[j]);
      auto consider = [&](double candidate) {
        if (candidate >= lower_[j] - 1e-12 && candidate <= upper_[j] + 1e-12)
          options[j][option_count[j]++] = std::clamp(candidate, lower_[j], upper_[j]);
      };
      consider(wrapped);
      if (wraps_[j]) {
        consider(wrapped - kTwoPi);
        consider(wrapped + kTwoPi);
      }
      if (option_count[j] == 0) return;
    }
    for (int a = 0; a < option_count[0]; ++a)
      for (int b = 0; b < option_count[1]; ++b)
        for (int c = 0; c < option_count[2]; ++c) {
          if (out.count == IkSolutions::kCapacity) return;
          JointVector& solution = out.q[out.count];
          solution.resize(3);
          solution[0] = options[0][a];
          solution[1] = options[1][b];
          solution[2] = options[2][c];
          out.branch[out.count++] = branch;
        }
  }

  // Into (-pi, pi]; the angles here are within a few turns of zero, so no fmod is needed.
  static double wrapNear(double angle) {
    while (angle > std::numbers::pi) angle -= kTwoPi;
    while (angle <= -std::numbers::pi) angle += kTwoPi;
    return angle;
  }

  double length_[3] = {};     // shoulder->elbow, elbow->wrist, wrist->tool, in the plane
  double direction_[3] = {};  // direction of each link at q = 0
  double sign_[3] = {};       // +1 for an axis along +z, -1 along -z
  double lower_[3] = {}, upper_[3] = {};
  bool wraps_[3] = {};  // limits wider than (-pi, pi]: 2*pi-equivalents may fit
  bool any_wraps_ = false;
  double heading_offset_ = 0.0;  // tool heading at q = 0
  double tool_height_ = 0.0;     // m, of the tool frame above the base frame, at every q
  Eigen::Matrix3d tool_rotation_at_zero_ = Eigen::Matrix3d::Identity();
  Eigen::Vector2d base_ = Eigen::Vector2d::Zero();
};

}  // namespace
}  // namespace manip::planar3_ik

MANIP_PLUGIN(manip::IkSolver, "planar3_analytic_ik", manip::planar3_ik::Planar3AnalyticIk)

#include "manip/types.hpp"

#include <cmath>
#include <numbers>

#include "manip/actuator.hpp"
#include "manip/arm_model.hpp"
#include "manip/collision_world.hpp"
#include "manip/ik_solver.hpp"
#include "manip/motion_constraint.hpp"
#include "manip/planner.hpp"
#include "manip/plugin_loader.hpp"

namespace manip {

double wrapAngle(double angle) {
  constexpr double kTwoPi = 2.0 * std::numbers::pi;
  double wrapped = std::fmod(angle, kTwoPi);
  if (wrapped <= -std::numbers::pi) wrapped += kTwoPi;
  if (wrapped > std::numbers::pi) wrapped -= kTwoPi;
  return wrapped;
}

PlanarPose planarPose(const Eigen::Isometry3d& frame) {
  return {frame.translation().x(), frame.translation().y(),
          std::atan2(frame.linear()(1, 0), frame.linear()(0, 0))};
}

Eigen::Isometry2d toIsometry(const PlanarPose& pose) {
  Eigen::Isometry2d t = Eigen::Isometry2d::Identity();
  t.translation() = Eigen::Vector2d(pose.x, pose.y);
  t.linear() = Eigen::Rotation2Dd(pose.heading).toRotationMatrix();
  return t;
}

PlanarPose toPose(const Eigen::Isometry2d& t) {
  return {t.translation().x(), t.translation().y(), std::atan2(t.linear()(1, 0), t.linear()(0, 0))};
}

Shape Shape::box(const Eigen::Vector3d& size) {
  Shape s;
  s.kind = Kind::box;
  s.box_size = size;
  return s;
}

Shape Shape::cylinder(double radius, double height) {
  Shape s;
  s.kind = Kind::cylinder;
  s.radius = radius;
  s.height = height;
  return s;
}

Shape Shape::sphere(double radius) {
  Shape s;
  s.kind = Kind::sphere;
  s.radius = radius;
  return s;
}

const char* toString(Shape::Kind kind) {
  switch (kind) {
    case Shape::Kind::box:
      return "box";
    case Shape::Kind::cylinder:
      return "cylinder";
    case Shape::Kind::sphere:
      return "sphere";
    case Shape::Kind::mesh:
      return "mesh";
  }
  return "?";
}

const char* toString(IkFailure failure) {
  switch (failure) {
    case IkFailure::none:
      return "none";
    case IkFailure::too_far:
      return "target out of reach (too far)";
    case IkFailure::too_close:
      return "target out of reach (too close to the base)";
    case IkFailure::joint_limits:
      return "every solution violates the joint limits";
    case IkFailure::invalid_target:
      return "target is not a finite pose";
  }
  return "?";
}

const char* toString(PlanStatus status) {
  switch (status) {
    case PlanStatus::solved:
      return "solved";
    case PlanStatus::start_invalid:
      return "start_invalid";
    case PlanStatus::goals_invalid:
      return "goals_invalid";
    case PlanStatus::iteration_limit:
      return "iteration_limit";
    case PlanStatus::time_limit:
      return "time_limit";
    case PlanStatus::cancelled:
      return "cancelled";
  }
  return "?";
}

ConfigError::ConfigError(const std::string& file, int line, int column, const std::string& what)
    : Error(file + ":" + std::to_string(line) + ":" + std::to_string(column) + ": " + what),
      file_(file),
      line_(line) {}

// Out-of-line destructors give each interface one home for its vtable and type info, so
// exceptions and objects cross library boundaries safely.
Error::~Error() = default;
ConfigError::~ConfigError() = default;
PluginError::~PluginError() = default;
Plugin::~Plugin() = default;

double IkSolver::solveRelaxedHeading(const PlanarPose& tool, double step, double max_offset,
                                     IkSolutions& out) const {
  solve(tool, out);
  if (!out.empty() || step <= 0.0) return tool.heading;
  const IkFailure exact_failure = out.failure;
  for (double offset = step; offset <= max_offset + 1e-12; offset += step) {
    for (double sign : {1.0, -1.0}) {
      PlanarPose candidate = tool;
      candidate.heading = wrapAngle(tool.heading + sign * offset);
      solve(candidate, out);
      if (!out.empty()) return candidate.heading;
    }
  }
  out.count = 0;
  out.failure = exact_failure;
  return tool.heading;
}

}  // namespace manip

// An independent re-check of a returned path, written without the planners' code: every
// straight segment is walked at a finer resolution than the planner used, each configuration
// checked for joint limits and collisions, and, when asked, the c-bracket rule is applied to
// every sub-step with its own (angle-based) formula.
#pragma once

#include <cmath>
#include <optional>
#include <sstream>
#include <string>

#include "manip/arm_model.hpp"
#include "manip/collision_world.hpp"
#include "manip/types.hpp"

namespace manip::test {

struct BracketRule {
  double max_deviation = 40.0 * M_PI / 180.0;
  double position_tolerance = 0.00025;
};

// Why a path fails, or nullopt when it passes.
inline std::optional<std::string> recheckPath(const ArmModel& arm, const CollisionWorld& world,
                                              const Path& path, double resolution,
                                              const std::optional<BracketRule>& rule = {}) {
  auto fail = [](const std::string& what, size_t segment, double t) {
    std::ostringstream out;
    out << what << " on segment " << segment << " at t = " << t;
    return std::optional<std::string>(out.str());
  };
  if (path.empty()) return std::string("empty path");
  for (size_t s = 0; s + 1 < path.size(); ++s) {
    const JointVector& a = path[s];
    const JointVector& b = path[s + 1];
    const int steps =
        std::max(1, static_cast<int>(std::ceil((b - a).cwiseAbs().maxCoeff() / resolution)));
    JointVector previous = a;
    for (int k = 0; k <= steps; ++k) {
      const double t = static_cast<double>(k) / steps;
      const JointVector q = a + (b - a) * t;
      for (int j = 0; j < arm.dof(); ++j)
        if (q[j] < arm.joints()[j].lower - 1e-12 || q[j] > arm.joints()[j].upper + 1e-12)
          return fail("joint limit", s, t);
      if (world.inCollision(q))
        return fail("collision (" + world.explain(q)->describe() + ")", s, t);
      if (rule && k > 0) {
        const Eigen::Isometry3d from = arm.toolFrame(previous), to = arm.toolFrame(q);
        const Eigen::Vector2d motion = (to.translation() - from.translation()).head<2>();
        const double fingers = std::atan2(from.linear()(1, 0), from.linear()(0, 0));
        const double off =
            std::abs(std::remainder(std::atan2(motion.y(), motion.x()) - fingers, 2 * M_PI));
        // Distance of the motion from the cone of allowed directions.
        const double outside = off <= rule->max_deviation ? 0.0
                               : off >= rule->max_deviation + M_PI / 2
                                   ? motion.norm()
                                   : motion.norm() * std::sin(off - rule->max_deviation);
        if (outside > rule->position_tolerance + 1e-12) {
          std::ostringstream what;
          what << "c-bracket rule broken (motion " << motion.norm() * 1000 << " mm, "
               << off * 180 / M_PI << " deg off the fingers)";
          return fail(what.str(), s, t);
        }
      }
      previous = q;
    }
  }
  return std::nullopt;
}

}  // namespace manip::test

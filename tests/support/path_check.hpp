// An independent re-check of a returned path, written without the planners' code: every
// straight segment is walked at a finer resolution than the planner used, each configuration
// checked for joint limits and collisions, and, when asked, the whole path is judged by the
// data sheet's carrying rule (manip/check/push_rule.hpp) on its continuous motion, by 1 mm
// chords rather than a tolerance per sub-step, which adds up.
#pragma once

#include <cmath>
#include <iomanip>
#include <optional>
#include <sstream>
#include <string>

#include "manip/arm_model.hpp"
#include "manip/check/push_rule.hpp"
#include "manip/collision_world.hpp"
#include "manip/types.hpp"

namespace manip::test {

struct BracketRule {
  check::PushRule push;
};

// Why the path breaks the carrying rule, or nullopt when it keeps it.
inline std::optional<std::string> recheckBracket(const ArmModel& arm, const Path& path,
                                                 const BracketRule& rule) {
  const check::PushReport report = check::checkPushRule(path, check::toolPoseOf(arm), rule.push);
  if (report.ok()) return std::nullopt;
  std::ostringstream what;
  what << "c-bracket rule broken: " << report.violation->describe() << std::fixed
       << std::setprecision(1) << " (worst " << report.worst_deviation * 180 / M_PI << " deg over "
       << report.chords << " chords)";
  return what.str();
}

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
    for (int k = 0; k <= steps; ++k) {
      const double t = static_cast<double>(k) / steps;
      const JointVector q = a + (b - a) * t;
      for (int j = 0; j < arm.dof(); ++j)
        if (q[j] < arm.joints()[j].lower - 1e-12 || q[j] > arm.joints()[j].upper + 1e-12)
          return fail("joint limit", s, t);
      if (world.inCollision(q))
        return fail("collision (" + world.explain(q)->describe() + ")", s, t);
    }
  }
  // The carrying rule is one continuous motion: judged over the whole path, not per segment.
  if (rule) return recheckBracket(arm, path, *rule);
  return std::nullopt;
}

}  // namespace manip::test

// The tests' names for the independent re-check of a returned path (manip/check/
// path_recheck.hpp, written without the planners' code): every straight segment walked at a
// finer resolution than the planner used, each configuration checked for joint limits and
// collisions, and, when asked, the whole path judged by the data sheet's carrying rule on its
// continuous motion, by 1 mm chords rather than a tolerance per sub-step, which adds up.
#pragma once

#include <optional>
#include <string>

#include "manip/arm_model.hpp"
#include "manip/check/path_recheck.hpp"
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
  return check::recheckPushRule(arm, path, rule.push);
}

// Why a path fails, or nullopt when it passes.
inline std::optional<std::string> recheckPath(const ArmModel& arm, const CollisionWorld& world,
                                              const Path& path, double resolution,
                                              const std::optional<BracketRule>& rule = {}) {
  return check::recheckPath(arm, world, path, resolution,
                            rule ? std::optional<check::PushRule>(rule->push) : std::nullopt);
}

}  // namespace manip::test

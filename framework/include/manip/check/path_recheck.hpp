// An independent re-check of returned paths, written without the planners' code: every
// straight joint-space segment walked at a finer resolution than a planner uses, each
// configuration checked for joint limits and collisions, and a carrying path judged by a push
// rule (push_rule.hpp; the data sheet's unless told otherwise) on its continuous motion. The
// tests re-check every path they are given with it, manip-bench every run, and
// `tictactoe --recheck` every move it plays.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "manip/check/push_rule.hpp"
#include "manip/collision_world.hpp"
#include "manip/grasper.hpp"

namespace manip::check {

// Why `path` breaks `rule` ("c-bracket rule broken: ... (worst ... deg over ... chords)"), or
// nullopt when it keeps it.
MANIP_API std::optional<std::string> recheckPushRule(const ArmModel& arm, const Path& path,
                                                     const PushRule& rule);

// Why `path` leaves the joint limits or collides in `world`, walked in joint steps of at most
// `resolution` rad, or, given `rule`, breaks the push rule; nullopt when it keeps them all.
MANIP_API std::optional<std::string> recheckPath(const ArmModel& arm, const CollisionWorld& world,
                                                 const Path& path, double resolution,
                                                 const std::optional<PushRule>& rule = {});

// Every phase of `result`, a request played from `table`, re-checked in a copy of `empty` (a
// world holding no objects, unpadded) that holds the table's objects: a deliver phase with its
// object attached and judged by `rule` (none: a hand that may carry any way, only collisions
// count), every other phase collision-free among the objects where they then stand. A sweep
// pushes the movable objects on purpose: from its start they no longer count, and it is
// checked against the fixed ones. Each phase must start where the one before it ended. One
// line per phase that fails ("blue1 deliver: ...").
MANIP_API std::vector<std::string> recheckResult(const ArmModel& arm, const CollisionWorld& empty,
                                                 const Scene& table, const Request& request,
                                                 const GraspResult& result, double resolution,
                                                 const std::optional<PushRule>& rule = PushRule{});

}  // namespace manip::check

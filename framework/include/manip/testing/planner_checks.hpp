// The checks of the planner conformance suite (planner_suite.hpp), one function each, taking
// the implementation and returning an AssertionResult, for tests of their own.
#pragma once

#include <atomic>
#include <chrono>
#include <optional>
#include <tuple>
#include <utility>

#include "manip/collision_world.hpp"
#include "manip/planner.hpp"
#include "manip/testing/setup.hpp"

namespace manip::testing {

inline constexpr double kRecheckResolution = 0.005;  // rad, max-norm
inline constexpr double kTimeMargin = 5.0;           // s a planner may overrun its time limit

// The first configuration on the straight segment a -> b (walked at `resolution`) that is in
// collision, if any.
inline std::optional<JointVector> firstCollision(const CollisionWorld& world, const JointVector& a,
                                                 const JointVector& b,
                                                 double resolution = kRecheckResolution) {
  const int steps = std::max(1, static_cast<int>(std::ceil(maxNorm(a, b) / resolution)));
  for (int k = 0; k <= steps; ++k) {
    const JointVector q = a + (b - a) * (static_cast<double>(k) / steps);
    if (world.inCollision(q)) return q;
  }
  return std::nullopt;
}

// Why `path` is not a valid answer to `problem`, or "" when it is.
inline std::string pathProblem(const PlanningProblem& problem, const ArmModel& arm,
                               const Path& path) {
  std::ostringstream why;
  if (path.empty()) return "the path is empty";
  for (size_t k = 0; k < path.size(); ++k)
    if (path[k].size() != arm.dof() || !path[k].allFinite() || !withinLimits(arm, path[k])) {
      why << "waypoint " << k << " " << describe(path[k])
          << " is not a joint vector within the limits";
      return why.str();
    }
  if (maxNorm(path.front(), problem.start) > 1e-9)
    return "the path starts at " + describe(path.front()) + ", not at the start " +
           describe(problem.start);
  bool at_goal = false;
  for (const JointVector& goal : problem.goals)
    at_goal = at_goal || (goal.size() == path.back().size() && maxNorm(goal, path.back()) == 0.0);
  if (!at_goal)  // exactly: callers recognise the goal reached by the last waypoint
    return "the path ends at " + describe(path.back()) + ", which is not exactly a goal";
  for (size_t k = 0; k + 1 < path.size(); ++k)
    if (const auto hit = firstCollision(*problem.world, path[k], path[k + 1])) {
      why << "segment " << k << " collides at " << describe(*hit) << " ("
          << problem.world->explain(*hit).value_or(Contact{"?", "?"}).describe() << ")";
      return why.str();
    }
  return "";
}

inline PlanningProblem makeProblem(const CollisionWorld& world, const JointVector& start,
                                   std::vector<JointVector> goals, double time_limit = 2.0) {
  PlanningProblem problem;
  problem.start = start;
  problem.goals = std::move(goals);
  problem.world = &world;
  problem.parameters.time_limit = time_limit;
  return problem;
}

// A start and a goal, within the limits, at least 0.5 rad apart, with a free straight line.
inline std::pair<JointVector, JointVector> freePair(const ArmModel& arm,
                                                    const CollisionWorld& world,
                                                    std::mt19937& rng) {
  for (int tries = 0; tries < 5000; ++tries) {
    const JointVector start = randomConfiguration(arm, rng), goal = randomConfiguration(arm, rng);
    if (maxNorm(start, goal) >= 0.5 && !firstCollision(world, start, goal)) return {start, goal};
  }
  throw Error("the conformance suite found no start and goal with a free straight line");
}

struct Timed {
  PlanningResult result;
  double seconds = 0.0;
};

inline Timed timedPlan(Planner& planner, const PlanningProblem& problem) {
  const auto started = std::chrono::steady_clock::now();
  Timed timed{planner.plan(problem), 0.0};
  timed.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return timed;
}

inline std::string describe(const PlanningResult& result) {
  return std::string(toString(result.status)) +
         (result.message.empty() ? "" : " (" + result.message + ")");
}

// Solved, with a valid path.
inline ::testing::AssertionResult solvedValidly(const PlanningProblem& problem, const ArmModel& arm,
                                                const Timed& timed) {
  if (!timed.result.solved())
    return ::testing::AssertionFailure()
           << "a problem with a free straight line from " << describe(problem.start) << " to "
           << describe(problem.goals.back()) << " was not solved: " << describe(timed.result);
  if (const std::string why = pathProblem(problem, arm, timed.result.path); !why.empty())
    return ::testing::AssertionFailure() << "the solved path is not valid: " << why;
  return ::testing::AssertionSuccess();
}

inline ::testing::AssertionResult checkSolvesFreeProblems(Planner& planner, const ArmModel& arm,
                                                          CollisionWorld& world, int problems = 3,
                                                          unsigned seed = 1) {
  return guarded([&]() -> ::testing::AssertionResult {
    std::mt19937 rng(seed);
    for (int k = 0; k < problems; ++k) {
      const auto [start, goal] = freePair(arm, world, rng);
      const PlanningProblem problem = makeProblem(world, start, {goal});
      MANIP_CONFORMANCE_REQUIRE(solvedValidly(problem, arm, timedPlan(planner, problem)));
    }
    return ::testing::AssertionSuccess();
  });
}

// Puts an object on the tool link of `on`, keeping `free` free; false if it cannot.
inline bool blockConfiguration(CollisionWorld& world, const ArmModel& arm, const std::string& name,
                               const JointVector& on, const std::vector<JointVector>& free) {
  if (linksWithBodies(arm).empty()) return false;
  world.addObject(objectOnLink(arm, name, linksWithBodies(arm).back(), on, 0.02));
  bool ok = world.inCollision(on);
  for (const JointVector& q : free) ok = ok && !world.inCollision(q);
  if (!ok) world.removeObject(name);
  return ok;
}

inline ::testing::AssertionResult checkStartInvalid(Planner& planner, const ArmModel& arm,
                                                    CollisionWorld& world, unsigned seed = 2) {
  return guarded([&]() -> ::testing::AssertionResult {
    std::mt19937 rng(seed);
    auto [start, goal] = freePair(arm, world, rng);
    JointVector outside = start;
    outside[0] = arm.joints()[0].upper + 0.1;
    Timed timed = timedPlan(planner, makeProblem(world, outside, {goal}));
    if (timed.result.status != PlanStatus::start_invalid)
      return ::testing::AssertionFailure()
             << "a start outside the joint limits " << describe(outside) << " gave "
             << describe(timed.result);
    for (int tries = 0; !blockConfiguration(world, arm, "on_start", start, {goal}); ++tries) {
      if (tries == 200) return ::testing::AssertionFailure() << "found no start to block";
      std::tie(start, goal) = freePair(arm, world, rng);
    }
    timed = timedPlan(planner, makeProblem(world, start, {goal}));
    if (timed.result.status != PlanStatus::start_invalid)
      return ::testing::AssertionFailure()
             << "a start in collision " << describe(start) << " gave " << describe(timed.result);
    return ::testing::AssertionSuccess();
  });
}

inline ::testing::AssertionResult checkGoalsInvalid(Planner& planner, const ArmModel& arm,
                                                    CollisionWorld& world, unsigned seed = 3) {
  return guarded([&]() -> ::testing::AssertionResult {
    std::mt19937 rng(seed);
    auto [start, goal] = freePair(arm, world, rng);
    JointVector outside = goal;
    outside[0] = arm.joints()[0].lower - 0.1;
    Timed timed = timedPlan(planner, makeProblem(world, start, {outside}, 0.5));
    if (timed.result.solved())
      return ::testing::AssertionFailure()
             << "a goal outside the joint limits " << describe(outside) << " was 'solved'";
    JointVector other = randomConfiguration(arm, rng);
    for (int tries = 0; !blockConfiguration(world, arm, "on_goal", goal, {start}); ++tries) {
      if (tries == 200) return ::testing::AssertionFailure() << "found no goal to block";
      std::tie(start, goal) = freePair(arm, world, rng);
    }
    for (int tries = 0; !blockConfiguration(world, arm, "on_other_goal", other, {start}); ++tries) {
      if (tries == 200) return ::testing::AssertionFailure() << "found no second goal to block";
      other = randomConfiguration(arm, rng);
    }
    timed = timedPlan(planner, makeProblem(world, start, {goal, other}, 0.5));
    if (timed.result.solved())
      return ::testing::AssertionFailure() << "goals all in collision " << describe(goal) << ", "
                                           << describe(other) << " were 'solved'";
    return ::testing::AssertionSuccess() << describe(timed.result);
  });
}

inline ::testing::AssertionResult checkSkipsInvalidGoal(Planner& planner, const ArmModel& arm,
                                                        CollisionWorld& world, unsigned seed = 4) {
  return guarded([&]() -> ::testing::AssertionResult {
    std::mt19937 rng(seed);
    for (int tries = 0; tries < 200; ++tries) {
      const auto [start, goal] = freePair(arm, world, rng);
      const JointVector bad = randomConfiguration(arm, rng);
      if (!blockConfiguration(world, arm, "on_bad_goal", bad, {start, goal})) continue;
      if (firstCollision(world, start, goal)) {
        world.removeObject("on_bad_goal");
        continue;
      }
      const PlanningProblem problem = makeProblem(world, start, {bad, goal});
      return solvedValidly(problem, arm, timedPlan(planner, problem));
    }
    return ::testing::AssertionFailure() << "found no problem with one goal in collision";
  });
}

// Two thin walls along the arm's home direction through joint 0's axis, from just outside the
// base to out of reach: joint 0 cannot turn the arm across them. Sets `start` and `goal` on
// either side (home, joint 0 turned), or fails with the reason this arm defeats the walls.
inline ::testing::AssertionResult buildWalls(CollisionWorld& world, const ArmModel& arm,
                                             JointVector& start, JointVector& goal) {
  const JointVector home = homeConfiguration(arm);
  const Eigen::Vector2d axis = firstJointAxis(arm);
  const PlanarPose tool = planarToolPose(arm, home);
  const Eigen::Vector2d along = Eigen::Vector2d(tool.x, tool.y) - axis;
  if (along.norm() < 0.05)
    return ::testing::AssertionFailure() << "the tool is at joint 0's axis at home";
  const Eigen::Vector2d d = along.normalized();
  std::vector<Eigen::Isometry3d> frames;
  arm.linkFrames(home, frames);
  double inner = 0.0, top = 0.0;  // the base's extent around the axis, the bodies' height
  for (const CollisionBody& body : arm.links()[0].bodies) {
    const Eigen::Vector3d centre = frames[0] * body.origin.translation();
    const double size = body.shape.kind == Shape::Kind::box
                            ? std::hypot(body.shape.box_size.x(), body.shape.box_size.y()) / 2
                            : body.shape.radius;
    inner = std::max(inner, (centre.head<2>() - axis).norm() + size);
  }
  for (int link : linksWithBodies(arm)) top = std::max(top, bodyCentre(arm, link, home).z());
  inner += 0.01;
  const double outer = reachOf(arm) + 0.2, length = outer - inner;
  for (const double side : {1.0, -1.0}) {
    const Eigen::Vector2d centre = axis + side * d * (inner + length / 2);
    world.addObject({side > 0 ? "wall" : "back_wall",
                     Shape::box({length, 0.02, std::max(0.2, 2 * top + 0.1)}),
                     {centre.x(), centre.y(), std::atan2(d.y(), d.x())},
                     0.0});
  }
  start = goal = home;
  start[0] = home[0] + (arm.joints()[0].upper - home[0]) / 2;
  goal[0] = home[0] - (home[0] - arm.joints()[0].lower) / 2;
  if (world.inCollision(start) || world.inCollision(goal))
    return ::testing::AssertionFailure()
           << "the walls meet the arm at " << describe(start) << " or " << describe(goal);
  std::mt19937 rng(5);
  for (int s = 0; s < 200; ++s) {
    JointVector across = randomConfiguration(arm, rng);
    across[0] = home[0] + (s % 2 ? M_PI : 0.0);
    if (across[0] > arm.joints()[0].upper) continue;
    if (!world.inCollision(across))
      return ::testing::AssertionFailure()
             << "the arm passes the walls at " << describe(across) << ": this arm's joint 0 "
             << "does not sweep its first link across them";
  }
  return ::testing::AssertionSuccess();
}

inline ::testing::AssertionResult checkBlockedGoal(Planner& planner, const ArmModel& arm,
                                                   CollisionWorld& world, double time_limit = 0.5) {
  return guarded([&]() -> ::testing::AssertionResult {
    JointVector start, goal;
    MANIP_CONFORMANCE_REQUIRE(buildWalls(world, arm, start, goal));
    const Timed timed = timedPlan(planner, makeProblem(world, start, {goal}, time_limit));
    if (timed.result.solved())
      return ::testing::AssertionFailure()
             << "a goal behind walls " << describe(goal) << " was 'solved'; path problem: "
             << pathProblem(makeProblem(world, start, {goal}), arm, timed.result.path);
    if (timed.seconds > time_limit + kTimeMargin)
      return ::testing::AssertionFailure()
             << "took " << timed.seconds << " s with a time limit of " << time_limit << " s";
    return ::testing::AssertionSuccess() << describe(timed.result);
  });
}

// A start and a goal whose straight line an object blocks, both free.
inline bool blockedLine(CollisionWorld& world, const ArmModel& arm, std::mt19937& rng,
                        JointVector& start, JointVector& goal) {
  for (int tries = 0; tries < 200; ++tries) {
    std::tie(start, goal) = freePair(arm, world, rng);
    if (blockConfiguration(world, arm, "in_the_way", (start + goal) / 2, {start, goal}))
      return true;
  }
  return false;
}

inline ::testing::AssertionResult checkDetour(Planner& planner, const ArmModel& arm,
                                              CollisionWorld& world, unsigned seed = 6) {
  return guarded([&]() -> ::testing::AssertionResult {
    std::mt19937 rng(seed);
    JointVector start, goal;
    if (!blockedLine(world, arm, rng, start, goal))
      return ::testing::AssertionFailure() << "found no problem with its straight line blocked";
    const PlanningProblem problem = makeProblem(world, start, {goal});
    const Timed timed = timedPlan(planner, problem);
    if (!timed.result.solved()) return ::testing::AssertionSuccess() << describe(timed.result);
    if (const std::string why = pathProblem(problem, arm, timed.result.path); !why.empty())
      return ::testing::AssertionFailure()
             << "with the straight line blocked, the solved path is not valid: " << why;
    return ::testing::AssertionSuccess() << "solved";
  });
}

// docs/writing-a-plugin.md: a planner honours `seed`, "the same seed gives the same path".
inline ::testing::AssertionResult checkSameSeedSamePath(Planner& planner, const ArmModel& arm,
                                                        CollisionWorld& world, bool smooth = true,
                                                        unsigned seed = 8) {
  return guarded([&]() -> ::testing::AssertionResult {
    std::mt19937 rng(seed);
    JointVector start, goal;
    if (!blockedLine(world, arm, rng, start, goal))
      return ::testing::AssertionFailure() << "found no problem with its straight line blocked";
    PlanningProblem problem = makeProblem(world, start, {goal});
    problem.parameters.seed = 7;
    problem.parameters.smooth = smooth;
    auto differences = [&]() -> std::string {  // "" when two answers are the same
      const PlanningResult a = planner.plan(problem), b = planner.plan(problem);
      bool same = a.status == b.status && a.path.size() == b.path.size();
      for (size_t k = 0; same && k < a.path.size(); ++k)
        same = a.path[k].size() == b.path[k].size() && maxNorm(a.path[k], b.path[k]) == 0.0;
      return same ? ""
                  : describe(a) + " with " + std::to_string(a.path.size()) + " waypoints, then " +
                        describe(b) + " with " + std::to_string(b.path.size()) + " other waypoints";
    };
    if (const std::string first = differences(); !first.empty()) {
      problem.parameters.smooth = !problem.parameters.smooth;  // for the diagnosis only
      return ::testing::AssertionFailure()
             << "the same problem with the same seed (smooth = " << !problem.parameters.smooth
             << ") gave " << first << "; with smooth = " << problem.parameters.smooth
             << " the answers are " << (differences().empty() ? "the same" : "different too");
    }
    return ::testing::AssertionSuccess();
  });
}

inline ::testing::AssertionResult checkCancelled(Planner& planner, const ArmModel& arm,
                                                 CollisionWorld& world, unsigned seed = 7) {
  return guarded([&]() -> ::testing::AssertionResult {
    std::mt19937 rng(seed);
    const std::atomic<bool> cancel{true};
    const auto [free_start, free_goal] = freePair(arm, world, rng);
    PlanningProblem problem = makeProblem(world, free_start, {free_goal});
    problem.cancel = &cancel;
    Timed timed = timedPlan(planner, problem);
    if (timed.result.solved())
      if (const std::string why = pathProblem(problem, arm, timed.result.path); !why.empty())
        return ::testing::AssertionFailure() << "cancelled, the solved path is not valid: " << why;
    JointVector start, goal;
    MANIP_CONFORMANCE_REQUIRE(buildWalls(world, arm, start, goal));
    problem = makeProblem(world, start, {goal}, 30.0);
    problem.cancel = &cancel;
    timed = timedPlan(planner, problem);
    if (timed.result.solved() || timed.seconds > kTimeMargin)
      return ::testing::AssertionFailure()
             << "cancelled before it started, a 30 s search for a goal behind walls gave "
             << describe(timed.result) << " after " << timed.seconds << " s";
    return ::testing::AssertionSuccess() << describe(timed.result);
  });
}

}  // namespace manip::testing

// The robot config's optional `grasper` section: the Grasper's own parameters, read by name
// like a plugin's, so a misspelt or out-of-range key is an error at its file:line.
//
// Every number has a range in which a request finishes in reasonable time and memory: the
// Grasper samples holds every heading_step, follows tool lines every line_step, checks motions
// every check_resolution, and tries blockers, spots, directions and set-downs in nested loops,
// each of them a planner call. The bounds are about ten times finer (or more numerous) than the
// defaults; the ranges are in docs/formats.md.
#include <algorithm>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

#include "manip/grasper.hpp"
#include "manip/plugin_params.hpp"

namespace manip {
namespace {

constexpr double kDegree = std::numbers::pi / 180.0;
// Per planner call; its trees (OMPL's have no restarts) grow with the iterations.
constexpr int kMaxIterations = 1'000'000;
constexpr size_t kMaxRings = 20;  // distances in spot_distances and staging_distances

void readPlanning(PluginParams& p, PlanningParameters& planning) {
  planning.step_size = p.number("step_size", planning.step_size);
  planning.check_resolution = p.number("check_resolution", planning.check_resolution);
  planning.max_iterations = p.integer("max_iterations", planning.max_iterations);
  planning.smooth = p.flag("smooth", planning.smooth);
  if (!(planning.step_size > 0.0)) p.fail("step_size", "'step_size' must be positive");
  if (!(planning.check_resolution > 0.0))
    p.fail("check_resolution", "'check_resolution' must be positive");
  if (planning.max_iterations < 1) p.fail("max_iterations", "'max_iterations' must be at least 1");
  // A connect adds a node every step until it is trapped, with no look at the clock.
  p.requireRange("step_size", planning.step_size, 0.01, std::numbers::pi, " rad");
  // Every motion is checked at (its length / check_resolution) points; coarser, thin obstacles
  // slip between them.
  p.requireRange("check_resolution", planning.check_resolution, 0.0005, 0.05, " rad");
  p.requireRange("max_iterations", planning.max_iterations, 1, kMaxIterations, " iterations",
                 "the planner's trees grow with them");
}

// Lists of ring distances: a few, each within the arm's reach.
void checkRings(const PluginParams& p, const char* key, const std::vector<double>& distances,
                const std::string& what) {
  for (const double d : distances)
    if (!(d > 0.0)) p.fail(key, "every " + what + " distance must be positive");
  if (distances.size() > kMaxRings)
    p.fail(key, std::string("'") + key + "' must have at most " + std::to_string(kMaxRings) +
                    " distances (got " + std::to_string(distances.size()) + ")");
  for (const double d : distances)
    if (d < 0.001 || d > 0.5)
      p.fail(key, "every " + what + " distance must be at least 0.001 and at most 0.5 m (got " +
                      shownNumber(d) + ")");
}

// The counts multiply: blockers x spots x sub-moves, each sub-move a few planner calls.
void checkRelocation(const PluginParams& p, const RelocationOptions& r,
                     double placement_tolerance) {
  const auto share = [&](const char* key, double value) {
    if (!(value > 0.0 && value <= 1.0))
      p.fail(key, std::string("'") + key + "' is a share of the time: above 0, at most 1");
  };
  share("direct_share", r.direct_share);
  share("attempt_share", r.attempt_share);
  p.requireRange("max_blockers", r.max_blockers, 0, 20, " objects");
  p.requireRange("max_spots", r.max_spots, 0, 50, " spots");
  if (!(r.max_attempt_time > 0.0))
    p.fail("max_attempt_time", "'max_attempt_time' must be positive");
  p.requireRange("max_attempt_time", r.max_attempt_time, 0.01, 3600.0, " s");
  p.requireRange("clearance", r.clearance, 0.0, 0.2, " m");
  checkRings(p, "spot_distances", r.spot_distances, "spot");
  p.requireRange("spot_directions", r.spot_directions, 1, 360, " points on a ring");
  p.requireRange("max_staging_spots", r.max_staging_spots, 0, 50, " spots");
  checkRings(p, "staging_distances", r.staging_distances, "staging");
  p.requireRange("staging_directions", r.staging_directions, 1, 360, " points on a ring");
  p.requireRange("max_nudges", r.max_nudges, 0, 20, " objects");
  // A restore puts a blocker back within half the placement tolerance in the plan (5 mm by
  // default): a nudge, not put back, stays within that.
  if (!(r.nudge_distance > 0.0 && r.nudge_distance <= placement_tolerance / 2))
    p.fail("nudge_distance",
           "'nudge_distance' must be above 0 and at most half of placement_tolerance (" +
               std::to_string(placement_tolerance / 2) + " m)");
}

void readRelocation(PluginParams& p, RelocationOptions& relocation, double placement_tolerance) {
  relocation.direct_share = p.number("direct_share", relocation.direct_share);
  relocation.max_blockers = p.integer("max_blockers", relocation.max_blockers);
  relocation.max_spots = p.integer("max_spots", relocation.max_spots);
  relocation.attempt_share = p.number("attempt_share", relocation.attempt_share);
  relocation.max_attempt_time = p.number("max_attempt_time", relocation.max_attempt_time);
  relocation.clearance = p.number("clearance", relocation.clearance);
  relocation.spot_distances = p.numbers("spot_distances", relocation.spot_distances);
  relocation.spot_directions = p.integer("spot_directions", relocation.spot_directions);
  relocation.max_staging_spots = p.integer("max_staging_spots", relocation.max_staging_spots);
  relocation.staging_distances = p.numbers("staging_distances", relocation.staging_distances);
  relocation.staging_directions = p.integer("staging_directions", relocation.staging_directions);
  relocation.max_nudges = p.integer("max_nudges", relocation.max_nudges);
  relocation.nudge_distance = p.number("nudge_distance", relocation.nudge_distance);
  checkRelocation(p, relocation, placement_tolerance);
}

// Holds are sampled every heading_step (each an IK solve and collision checks, in several
// loops per blocker), tool lines followed every line_step; an executed path is timed at the
// joint speed and acceleration, and a simulator steps through all of it.
void checkTopLevel(const PluginParams& p, const GrasperOptions& o) {
  const auto positive = [&](const char* key, double value) {
    if (!(value > 0.0)) p.fail(key, std::string("'") + key + "' must be positive");
  };
  for (const auto& [key, value] : {std::pair{"heading_step", o.heading_step},
                                   {"approach_distance", o.approach_distance},
                                   {"line_step", o.line_step},
                                   {"placement_tolerance", o.placement_tolerance},
                                   {"max_joint_speed", o.max_joint_speed},
                                   {"max_joint_acceleration", o.max_joint_acceleration}})
    positive(key, value);
  if (!(o.padding >= 0.0)) p.fail("padding", "'padding' must not be negative");
  if (o.max_replans < 0) p.fail("max_replans", "'max_replans' must not be negative");
  p.requireRange("heading_step", o.heading_step, 0.5 * kDegree, 45 * kDegree, " rad",
                 "0.5 to 45 deg");
  p.requireRange("approach_distance", o.approach_distance, 0.005, 0.2, " m");
  p.requireRange("line_step", o.line_step, 0.0005, 0.05, " m");
  p.requireRange("padding", o.padding, 0.0, 0.05, " m");
  p.requireRange("placement_tolerance", o.placement_tolerance, 0.001, 0.1, " m");
  p.requireRange("max_replans", o.max_replans, 0, 10, " re-plans");
  p.requireRange("max_joint_speed", o.max_joint_speed, 0.05, 10.0, " rad/s",
                 "slower, a motion takes minutes to run");
  p.requireRange("max_joint_acceleration", o.max_joint_acceleration, 0.05, 100.0, " rad/s^2");
}

}  // namespace

GrasperOptions GrasperOptions::fromConfig(const RobotConfig& config) {
  GrasperOptions options;
  if (!config.grasper || config.grasper.IsNull()) return options;
  PluginParams p(config.grasper, config.file, "the grasper section");
  options.heading_step = p.number("heading_step", options.heading_step);
  options.approach_distance = p.number("approach_distance", options.approach_distance);
  options.line_step = p.number("line_step", options.line_step);
  options.padding = p.number("padding", options.padding);
  options.placement_tolerance = p.number("placement_tolerance", options.placement_tolerance);
  options.max_replans = p.integer("max_replans", options.max_replans);
  options.max_joint_speed = p.number("max_joint_speed", options.max_joint_speed);
  options.max_joint_acceleration =
      p.number("max_joint_acceleration", options.max_joint_acceleration);
  checkTopLevel(p, options);
  if (const YAML::Node planning = p.node("planning")) {
    PluginParams sub(planning, config.file, "grasper.planning");
    readPlanning(sub, options.planning);
    sub.rejectUnknown();
  }
  options.relocation.nudge_distance =
      std::min(options.relocation.nudge_distance, options.placement_tolerance / 2);
  if (const YAML::Node relocation = p.node("relocation")) {
    PluginParams sub(relocation, config.file, "grasper.relocation");
    readRelocation(sub, options.relocation, options.placement_tolerance);
    sub.rejectUnknown();
  }
  p.rejectUnknown();
  return options;
}

}  // namespace manip

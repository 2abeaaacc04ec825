// The robot config's optional `grasper` section: the Grasper's own parameters, read by name
// like a plugin's, so a misspelt or out-of-range key is an error at its file:line.
#include <algorithm>
#include <string>

#include "manip/grasper.hpp"
#include "manip/plugin_params.hpp"

namespace manip {
namespace {

void readPlanning(PluginParams& p, PlanningParameters& planning) {
  planning.step_size = p.number("step_size", planning.step_size);
  planning.check_resolution = p.number("check_resolution", planning.check_resolution);
  planning.max_iterations = p.integer("max_iterations", planning.max_iterations);
  planning.smooth = p.flag("smooth", planning.smooth);
  if (!(planning.step_size > 0.0)) p.fail("step_size", "'step_size' must be positive");
  if (!(planning.check_resolution > 0.0))
    p.fail("check_resolution", "'check_resolution' must be positive");
  if (planning.max_iterations < 1) p.fail("max_iterations", "'max_iterations' must be at least 1");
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
  const auto share = [&](const char* key, double value) {
    if (!(value > 0.0 && value <= 1.0))
      p.fail(key, std::string("'") + key + "' is a share of the time: above 0, at most 1");
  };
  share("direct_share", relocation.direct_share);
  share("attempt_share", relocation.attempt_share);
  if (relocation.max_blockers < 0) p.fail("max_blockers", "'max_blockers' must not be negative");
  if (relocation.max_spots < 0) p.fail("max_spots", "'max_spots' must not be negative");
  if (!(relocation.max_attempt_time > 0.0))
    p.fail("max_attempt_time", "'max_attempt_time' must be positive");
  if (!(relocation.clearance >= 0.0)) p.fail("clearance", "'clearance' must not be negative");
  for (const double d : relocation.spot_distances)
    if (!(d > 0.0)) p.fail("spot_distances", "every spot distance must be positive");
  if (relocation.spot_directions < 1)
    p.fail("spot_directions", "'spot_directions' must be at least 1");
  if (relocation.max_staging_spots < 0)
    p.fail("max_staging_spots", "'max_staging_spots' must not be negative");
  for (const double d : relocation.staging_distances)
    if (!(d > 0.0)) p.fail("staging_distances", "every staging distance must be positive");
  if (relocation.staging_directions < 1)
    p.fail("staging_directions", "'staging_directions' must be at least 1");
  if (relocation.max_nudges < 0) p.fail("max_nudges", "'max_nudges' must not be negative");
  // A restore puts a blocker back within half the placement tolerance in the plan (5 mm by
  // default): a nudge, not put back, stays within that.
  if (!(relocation.nudge_distance > 0.0 && relocation.nudge_distance <= placement_tolerance / 2))
    p.fail("nudge_distance",
           "'nudge_distance' must be above 0 and at most half of placement_tolerance (" +
               std::to_string(placement_tolerance / 2) + " m)");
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
  const auto positive = [&](const char* key, double value) {
    if (!(value > 0.0)) p.fail(key, std::string("'") + key + "' must be positive");
  };
  positive("heading_step", options.heading_step);
  positive("approach_distance", options.approach_distance);
  positive("line_step", options.line_step);
  positive("placement_tolerance", options.placement_tolerance);
  positive("max_joint_speed", options.max_joint_speed);
  positive("max_joint_acceleration", options.max_joint_acceleration);
  if (!(options.padding >= 0.0)) p.fail("padding", "'padding' must not be negative");
  if (options.max_replans < 0) p.fail("max_replans", "'max_replans' must not be negative");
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

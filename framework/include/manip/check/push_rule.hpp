// An independent judge of the carrying rule from the Hand/Eye data sheet: "the c-bracket must
// move within 40 deg of the direction its fingers point", held on the continuous motion. It is
// written from the data sheet's wording alone, not from any planner's or constraint's code, so
// that a mistake in one does not pass the other. The path is walked in small joint steps and
// judged by 1 mm chords from an anchor, never by a tolerance per sub-step (which adds up).
#pragma once

#include <cmath>
#include <cstddef>
#include <functional>
#include <optional>
#include <string>

#include "manip/arm_model.hpp"
#include "manip/types.hpp"

namespace manip::check {

struct PushRule {
  double walk_step = 0.2 * M_PI / 180.0;       // rad, largest joint change between walked points
  double chord = 0.001;                        // m, the centre travel that gets judged
  double max_deviation = 40.0 * M_PI / 180.0;  // rad, chord direction vs the fingers
  double slack = 1.0 * M_PI / 180.0;           // rad, numerical slack a checker may allow
  double turn_radius = 0.00025;                // m, "in place" for a turn
  // Heading changes below this are forward-kinematics rounding, not a turn. Without it a pure
  // translation in sub-0.25 mm steps would re-anchor on noise and never be judged.
  double heading_noise = 1e-9;  // rad
  // The data sheet's literal reading: a turn in place moves the anchor's centre with its
  // heading. That lets a slow creep re-anchor at every step as long as the heading changes at
  // all; false keeps the centre where the turn began, so a creep during a turn adds up.
  bool turn_moves_centre = false;
};

struct MANIP_API PushViolation {
  size_t segment = 0;         // index of the path segment where the offending chord ends
  double t = 0.0;             // position along that segment, 0..1
  double chord_length = 0.0;  // m
  double deviation = 0.0;     // rad between the chord and the halfway heading
  // e.g. "pushed 1.2 mm at 162.0 deg off the fingers on segment 3 at t = 0.41"
  std::string describe() const;
};

struct PushReport {
  std::optional<PushViolation> violation;  // the first one, if any
  double worst_deviation = 0.0;            // rad, over all judged chords
  double pushed = 0.0;                     // m, total length of judged chords
  int chords = 0;
  bool ok() const { return !violation; }
};

// Bracket centre (x, y) and finger heading of a configuration.
using ToolPose = std::function<PlanarPose(const JointVector&)>;

// Judges `path` (straight joint-space segments, one continuous motion) by `rule`. Goes on past
// the first violation so that worst_deviation covers the whole path. Throws manip::Error on a
// rule that cannot be walked or a path whose waypoints differ in size or are not finite.
MANIP_API PushReport checkPushRule(const Path& path, const ToolPose& tool,
                                   const PushRule& rule = {});

// The tool pose from an ArmModel's toolFrame: x, y of its translation, heading = atan2 of its
// x axis. The model must outlive the returned function.
MANIP_API ToolPose toolPoseOf(const ArmModel& arm);

}  // namespace manip::check

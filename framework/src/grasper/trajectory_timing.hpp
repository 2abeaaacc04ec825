// A trajectory through the waypoints of a path. Waypoints where the path keeps its direction
// (within 20 deg in joint space, as along the constraint's dense pushes and arcs) are passed
// without stopping; at every other one the arm stops. Between stops the slowest joint follows
// a trapezoidal speed profile (at most `max_speed`, accelerating at `max_acceleration`),
// sampled every `sample` seconds. Stopping gently matters for a pushing hand: a bracket that
// stops harder than friction can stop the piece lets the piece slide on out of it (measured in
// the simulator: 18.6 mm placement error with abrupt stops, 2-3 mm with these profiles).
#pragma once

#include "manip/actuator.hpp"
#include "manip/types.hpp"

namespace manip::grasper_detail {

Trajectory timed(const Path& path, double max_speed, double max_acceleration, double sample = 0.02);

}  // namespace manip::grasper_detail

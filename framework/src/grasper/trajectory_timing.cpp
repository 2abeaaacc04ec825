// Time parameterisation of a finished path, a step of its own after planning (as MoveIt's
// trajectory_processing is): see trajectory_timing.hpp.
#include "trajectory_timing.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

namespace manip::grasper_detail {

namespace {

bool keepsDirection(const JointVector& a, const JointVector& b, const JointVector& c) {
  const JointVector first = b - a, second = c - b;
  const double lengths = first.norm() * second.norm();
  return lengths > 0.0 && first.dot(second) >= std::cos(20.0 * std::numbers::pi / 180.0) * lengths;
}

// Appends the timed run through path[begin..end] (stopping at both ends) to `trajectory`.
void timeRun(const Path& path, size_t begin, size_t end, double max_speed, double max_acceleration,
             double sample, Trajectory& trajectory) {
  std::vector<double> at{0.0};  // max-norm arc length at each waypoint of the run
  for (size_t k = begin + 1; k <= end; ++k)
    at.push_back(at.back() + (path[k] - path[k - 1]).cwiseAbs().maxCoeff());
  const double length = at.back();
  if (length < 1e-12) return;
  // Triangular when too short to reach full speed.
  const double ramp = std::min(max_speed / max_acceleration, std::sqrt(length / max_acceleration));
  const double peak = max_acceleration * ramp;
  const double cruise = (length - peak * ramp) / peak;
  const double duration = 2 * ramp + cruise;
  const int samples = std::max(1, static_cast<int>(std::ceil(duration / sample)));
  const double start_time = trajectory.times.back();
  size_t piece = 1;
  for (int i = 1; i <= samples; ++i) {
    const double t = duration * i / samples;
    double s;  // arc length covered at t
    if (t < ramp)
      s = 0.5 * max_acceleration * t * t;
    else if (t < ramp + cruise)
      s = 0.5 * peak * ramp + peak * (t - ramp);
    else
      s = length - 0.5 * max_acceleration * (duration - t) * (duration - t);
    s = i == samples ? length : std::clamp(s, 0.0, length);
    while (piece + 1 < at.size() && at[piece] < s) ++piece;
    const double span = at[piece] - at[piece - 1];
    const double f = span > 0.0 ? std::clamp((s - at[piece - 1]) / span, 0.0, 1.0) : 1.0;
    const JointVector& a = path[begin + piece - 1];
    const JointVector& b = path[begin + piece];
    trajectory.points.push_back(a + (b - a) * f);
    trajectory.times.push_back(start_time + t);
  }
}

}  // namespace

Trajectory timed(const Path& path, double max_speed, double max_acceleration, double sample) {
  Trajectory trajectory;
  if (path.empty()) return trajectory;
  trajectory.points.push_back(path.front());
  trajectory.times.push_back(0.0);
  size_t begin = 0;
  for (size_t k = 1; k < path.size(); ++k) {
    const bool last = k + 1 == path.size();
    if (!last && keepsDirection(path[k - 1], path[k], path[k + 1])) continue;
    timeRun(path, begin, k, max_speed, max_acceleration, sample, trajectory);
    begin = k;
  }
  return trajectory;
}

}  // namespace manip::grasper_detail

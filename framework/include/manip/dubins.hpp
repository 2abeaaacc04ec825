// Shortest forward paths of a car that turns no tighter than a radius: L. E. Dubins, "On curves
// of minimal length with a constraint on average curvature" (American Journal of Mathematics
// 79, 1957). The shortest path is one of six words of arcs (L left, R right) and a straight
// (S): LSL, RSR, LSR, RSL, RLR, LRL; each word's lengths are in closed form (A. M. Shkel and
// V. Lumelsky, "Classification of the Dubins set", Robotics and Autonomous Systems 34, 2001).
//
// Written here rather than taken from OMPL: Debian's OMPL 1.5.2 is built with assertions, and
// its DubinsStateSpace aborts the process on ordinary inputs (dubinsLSL's and dubinsLSR's
// consistency checks fail for poses hundreds of turn radii apart, as a 4 mm radius across a
// 0.4 m board is). The c-bracket steers along these paths, and the ompl planner's carrying
// search measures and interpolates its pose space with them.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>

#include "manip/types.hpp"

namespace manip {

class DubinsPath {
 public:
  enum class Turn { left, straight, right };

  // The `rank`-th shortest of the six words from `from` to `to` for the turn radius `radius`
  // (> 0): rank 0 is the shortest path. valid() is false when fewer words exist.
  DubinsPath(const PlanarPose& from, const PlanarPose& to, double radius, int rank = 0)
      : start_(from), radius_(radius) {
    const double dx = (to.x - from.x) / radius, dy = (to.y - from.y) / radius;
    const double d = std::hypot(dx, dy);
    const double theta = d > 1e-12 ? std::atan2(dy, dx) : 0.0;
    const Frame f{d, mod2pi(from.heading - theta), mod2pi(to.heading - theta)};
    std::array<std::pair<double, int>, 6> words;
    std::array<std::array<double, 3>, 6> lengths;
    int found = 0;
    for (int word = 0; word < 6; ++word) {
      if (!solve(word, f, lengths[word])) continue;
      words[found++] = {lengths[word][0] + lengths[word][1] + lengths[word][2], word};
    }
    std::sort(words.begin(), words.begin() + found);
    valid_ = rank < found;
    if (!valid_) return;
    lengths_ = lengths[words[rank].second];
    turns_ = kWords[words[rank].second];
  }

  bool valid() const { return valid_; }

  // Length in metres.
  double length() const { return (lengths_[0] + lengths_[1] + lengths_[2]) * radius_; }
  Turn turn(int segment) const { return turns_[segment]; }
  double segmentLength(int segment) const { return lengths_[segment] * radius_; }

  // The pose `distance` metres along the path (clamped to it).
  PlanarPose at(double distance) const {
    double left = std::max(0.0, distance / radius_);
    PlanarPose pose = start_;
    for (int segment = 0; segment < 3; ++segment) {
      const double l = std::min(left, lengths_[segment]);
      pose = advance(pose, turns_[segment], l);
      left -= l;
      if (left <= 0.0) break;
    }
    return pose;
  }

 private:
  struct Frame {
    double d, alpha, beta;  // distance in radii; start and goal headings off the line joining them
  };
  static constexpr std::array<std::array<Turn, 3>, 6> kWords = {{
      {Turn::left, Turn::straight, Turn::left},
      {Turn::right, Turn::straight, Turn::right},
      {Turn::left, Turn::straight, Turn::right},
      {Turn::right, Turn::straight, Turn::left},
      {Turn::right, Turn::left, Turn::right},
      {Turn::left, Turn::right, Turn::left},
  }};

  // Into [0, 2 pi); a turn a rounding error short of a full circle is no turn at all.
  static double mod2pi(double angle) {
    const double two_pi = 2.0 * std::numbers::pi;
    double wrapped = std::fmod(angle, two_pi);
    if (wrapped < 0.0) wrapped += two_pi;
    return wrapped > two_pi - 1e-9 ? 0.0 : wrapped;
  }
  // A squared straight length: rounding may push a zero length just below 0.
  static bool straightLength(double p2, double& p) {
    if (p2 < -1e-12) return false;
    p = std::sqrt(std::max(p2, 0.0));
    return true;
  }

  // Segment lengths (in radii) of one word, if it exists for this frame.
  static bool solve(int word, const Frame& f, std::array<double, 3>& out) {
    const double sa = std::sin(f.alpha), sb = std::sin(f.beta);
    const double ca = std::cos(f.alpha), cb = std::cos(f.beta);
    const double cab = std::cos(f.alpha - f.beta), d = f.d;
    switch (word) {
      case 0: {  // LSL
        double p;
        if (!straightLength(2 + d * d - 2 * cab + 2 * d * (sa - sb), p)) return false;
        // One circle: the direction between the circles' centres is undefined, one arc does.
        if (p < 1e-9) return out = {mod2pi(f.beta - f.alpha), 0.0, 0.0}, true;
        const double phi = std::atan2(cb - ca, d + sa - sb);
        out = {mod2pi(phi - f.alpha), p, mod2pi(f.beta - phi)};
        return true;
      }
      case 1: {  // RSR
        double p;
        if (!straightLength(2 + d * d - 2 * cab + 2 * d * (sb - sa), p)) return false;
        if (p < 1e-9) return out = {mod2pi(f.alpha - f.beta), 0.0, 0.0}, true;
        const double phi = std::atan2(ca - cb, d - sa + sb);
        out = {mod2pi(f.alpha - phi), p, mod2pi(phi - f.beta)};
        return true;
      }
      case 2: {  // LSR
        double p;
        if (!straightLength(-2 + d * d + 2 * cab + 2 * d * (sa + sb), p)) return false;
        const double phi = std::atan2(-ca - cb, d + sa + sb) - std::atan2(-2.0, p);
        out = {mod2pi(phi - f.alpha), p, mod2pi(phi - f.beta)};
        return true;
      }
      case 3: {  // RSL
        double p;
        if (!straightLength(-2 + d * d + 2 * cab - 2 * d * (sa + sb), p)) return false;
        const double phi = std::atan2(ca + cb, d - sa - sb) - std::atan2(2.0, p);
        out = {mod2pi(f.alpha - phi), p, mod2pi(f.beta - phi)};
        return true;
      }
      case 4: {  // RLR
        const double c = (6 - d * d + 2 * cab + 2 * d * (sa - sb)) / 8;
        if (std::abs(c) > 1) return false;
        const double p = mod2pi(2 * std::numbers::pi - std::acos(c));
        const double t = mod2pi(f.alpha - std::atan2(ca - cb, d - sa + sb) + p / 2);
        out = {t, p, mod2pi(f.alpha - f.beta - t + p)};
        return true;
      }
      default: {  // LRL
        const double c = (6 - d * d + 2 * cab + 2 * d * (sb - sa)) / 8;
        if (std::abs(c) > 1) return false;
        const double p = mod2pi(2 * std::numbers::pi - std::acos(c));
        const double t = mod2pi(-f.alpha - std::atan2(ca - cb, d + sa - sb) + p / 2);
        out = {t, p, mod2pi(f.beta - f.alpha - t + p)};
        return true;
      }
    }
  }

  // Moves `pose` along one kind of segment by `l` radii.
  PlanarPose advance(const PlanarPose& pose, Turn turn, double l) const {
    const double h = pose.heading, r = radius_;
    switch (turn) {
      case Turn::left:
        return {pose.x + r * (std::sin(h + l) - std::sin(h)),
                pose.y - r * (std::cos(h + l) - std::cos(h)), wrapAngle(h + l)};
      case Turn::right:
        return {pose.x - r * (std::sin(h - l) - std::sin(h)),
                pose.y + r * (std::cos(h - l) - std::cos(h)), wrapAngle(h - l)};
      case Turn::straight:
        break;
    }
    return {pose.x + r * l * std::cos(h), pose.y + r * l * std::sin(h), h};
  }

  PlanarPose start_;
  double radius_;
  bool valid_ = false;
  std::array<double, 3> lengths_{0.0, 0.0, 0.0};
  std::array<Turn, 3> turns_{Turn::left, Turn::straight, Turn::left};
};

}  // namespace manip

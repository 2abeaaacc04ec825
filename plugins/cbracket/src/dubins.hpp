// Shortest forward paths of a car that turns no tighter than a radius: L. E. Dubins, "On curves
// of minimal length with a constraint on average curvature" (American Journal of Mathematics
// 79, 1957). The shortest path is one of six words of arcs (L left, R right) and a straight
// (S): LSL, RSR, LSR, RSL, RLR, LRL; each word's lengths are in closed form (A. M. Shkel and
// V. Lumelsky, "Classification of the Dubins set", Robotics and Autonomous Systems 34, 2001).
//
// Written here rather than taken from OMPL: Debian's OMPL 1.5.2 is built with assertions, and
// its DubinsStateSpace aborts the process on ordinary inputs (dubinsLSL's consistency check
// fails for poses hundreds of turn radii apart, as a 4 mm radius across a 0.4 m board is).
#pragma once

#include <array>
#include <cmath>
#include <limits>
#include <numbers>

#include "manip/types.hpp"

namespace manip::cbracket {

class DubinsPath {
 public:
  enum class Turn { left, straight, right };

  // The shortest path from `from` to `to` for the turn radius `radius` (> 0).
  DubinsPath(const PlanarPose& from, const PlanarPose& to, double radius)
      : start_(from), radius_(radius) {
    const double dx = (to.x - from.x) / radius, dy = (to.y - from.y) / radius;
    const double d = std::hypot(dx, dy);
    const double theta = d > 1e-12 ? std::atan2(dy, dx) : 0.0;
    const Frame f{d, mod2pi(from.heading - theta), mod2pi(to.heading - theta)};
    double best = std::numeric_limits<double>::infinity();
    for (int word = 0; word < 6; ++word) {
      std::array<double, 3> lengths;
      if (!solve(word, f, lengths)) continue;
      const double total = lengths[0] + lengths[1] + lengths[2];
      if (total < best) {
        best = total;
        lengths_ = lengths;
        turns_ = kWords[word];
      }
    }
  }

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

  static double mod2pi(double angle) {
    const double two_pi = 2.0 * std::numbers::pi;
    const double wrapped = std::fmod(angle, two_pi);
    return wrapped < 0.0 ? wrapped + two_pi : wrapped;
  }

  // Segment lengths (in radii) of one word, if it exists for this frame.
  static bool solve(int word, const Frame& f, std::array<double, 3>& out) {
    const double sa = std::sin(f.alpha), sb = std::sin(f.beta);
    const double ca = std::cos(f.alpha), cb = std::cos(f.beta);
    const double cab = std::cos(f.alpha - f.beta), d = f.d;
    switch (word) {
      case 0: {  // LSL
        const double p2 = 2 + d * d - 2 * cab + 2 * d * (sa - sb);
        if (p2 < 0) return false;
        const double phi = std::atan2(cb - ca, d + sa - sb);
        out = {mod2pi(phi - f.alpha), std::sqrt(p2), mod2pi(f.beta - phi)};
        return true;
      }
      case 1: {  // RSR
        const double p2 = 2 + d * d - 2 * cab + 2 * d * (sb - sa);
        if (p2 < 0) return false;
        const double phi = std::atan2(ca - cb, d - sa + sb);
        out = {mod2pi(f.alpha - phi), std::sqrt(p2), mod2pi(phi - f.beta)};
        return true;
      }
      case 2: {  // LSR
        const double p2 = -2 + d * d + 2 * cab + 2 * d * (sa + sb);
        if (p2 < 0) return false;
        const double p = std::sqrt(p2);
        const double phi = std::atan2(-ca - cb, d + sa + sb) - std::atan2(-2.0, p);
        out = {mod2pi(phi - f.alpha), p, mod2pi(phi - f.beta)};
        return true;
      }
      case 3: {  // RSL
        const double p2 = -2 + d * d + 2 * cab - 2 * d * (sa + sb);
        if (p2 < 0) return false;
        const double p = std::sqrt(p2);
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
  std::array<double, 3> lengths_{0.0, 0.0, 0.0};
  std::array<Turn, 3> turns_{Turn::left, Turn::straight, Turn::left};
};

}  // namespace manip::cbracket

// Closed-form kinematics of a planar arm: every joint turns about an axis parallel to the base
// z axis, so each link frame in the table plane is a sum of rotated offsets, a handful of sines
// and cosines instead of a chain of 3D transforms. An arm model offers it when its description
// is planar (ArmModel::planarChain()); the IK, the c-bracket and sat2d_collision use it.
//
// Along a straight joint-space motion every joint turns at a constant rate, so PlanarChain::Walk
// advances each frame's rotation by a fixed increment, a complex multiplication, and needs
// sines and cosines only where it starts (it re-anchors exactly every kReanchor steps, so
// rounding cannot build up). The motion checks of the constraint and of the collision world
// walk their configurations this way.
#pragma once

#include <array>
#include <cmath>
#include <optional>
#include <span>
#include <utility>
#include <vector>

#include "manip/planar_geometry.hpp"
#include "manip/types.hpp"

namespace manip {

class ArmModel;

class PlanarChain {
 public:
  // Joint j's frame in the frame of link j (the base for j = 0), at q = 0: an offset in the
  // plane and a turn about z; the joint then turns by `sign` * q[j].
  struct Joint {
    double x = 0.0, y = 0.0, angle = 0.0, sign = 1.0;
  };
  // Frames of links 0 (the base, the identity) to dof, then the tool frame: dof + 2 of them.
  static constexpr int kMaxFrames = kMaxJoints + 2;
  using Frames = std::array<planar::Frame2, kMaxFrames>;

  // `tool` is the tool frame in the last link's frame (its sign is unused).
  PlanarChain(std::vector<Joint> joints, const Joint& tool)
      : joints_(std::move(joints)),
        tool_{std::cos(tool.angle), std::sin(tool.angle), {tool.x, tool.y}},
        tool_angle_(tool.angle) {}

  const std::vector<Joint>& joints() const { return joints_; }
  int dof() const { return static_cast<int>(joints_.size()); }
  int frameCount() const { return dof() + 2; }
  const planar::Frame2& toolOffset() const { return tool_; }

  void frames(const JointVector& q, Frames& out) const {
    double heading = 0.0;
    out[0] = planar::Frame2{};
    for (size_t j = 0; j < joints_.size(); ++j) {
      heading += joints_[j].angle + joints_[j].sign * q[static_cast<int>(j)];
      out[j + 1] = {std::cos(heading), std::sin(heading),
                    out[j].apply({joints_[j].x, joints_[j].y})};
    }
    out[joints_.size() + 1] = out[joints_.size()] * tool_;
  }

  PlanarPose toolPose(const JointVector& q) const {
    double x = 0.0, y = 0.0, heading = 0.0, c = 1.0, s = 0.0;
    for (size_t j = 0; j < joints_.size(); ++j) {
      x += c * joints_[j].x - s * joints_[j].y;
      y += s * joints_[j].x + c * joints_[j].y;
      heading += joints_[j].angle + joints_[j].sign * q[static_cast<int>(j)];
      c = std::cos(heading);
      s = std::sin(heading);
    }
    return {x + c * tool_.t.x() - s * tool_.t.y(), y + s * tool_.t.x() + c * tool_.t.y(),
            wrapAngle(heading + tool_angle_)};
  }

  // The rotation each frame turns by when the joints move by `delta`: cos and sin per frame.
  using Turns = std::array<std::array<double, 2>, kMaxJoints>;

  // The frames at `steps` + 1 equally spaced configurations from `from` (step 0) to `to`.
  class Walk {
   public:
    static constexpr int kReanchor = 64;

    Walk(const PlanarChain& chain, const JointVector& from, const JointVector& to, int steps)
        : chain_(chain), from_(from), delta_((to - from) / steps), turn_(chain.turnsOf(delta_)) {
      chain_.frames(from_, frames_);
    }

    // Moves to the next configuration.
    void next() {
      if (++step_ % kReanchor == 0)
        chain_.frames(from_ + delta_ * step_, frames_);
      else
        chain_.turn(frames_, turn_);
    }

    int step() const { return step_; }
    const Frames& frames() const { return frames_; }
    const planar::Frame2& tool() const { return frames_[chain_.joints_.size() + 1]; }

   private:
    const PlanarChain& chain_;
    JointVector from_, delta_;
    Turns turn_;
    Frames frames_;
    int step_ = 0;
  };

  // Calls visit(frames) with the frames at from + (to - from) * k / steps for k = 1..steps, in
  // coarseToFine() order (collision_world.hpp), until visit returns true; returns whether it
  // did. Each level (the odd multiples of one spacing) is walked like Walk; the turns of every
  // spacing come from the one-step turn by repeated squaring, so the whole segment takes the
  // sines and cosines of three configurations.
  template <typename Visit>
  bool visitCoarseToFine(const JointVector& from, const JointVector& to, int steps,
                         Visit&& visit) const {
    if (steps < 1) return false;
    Frames frames;
    this->frames(to, frames);
    if (visit(static_cast<const Frames&>(frames))) return true;
    const JointVector delta = (to - from) / steps;
    std::array<Turns, 32> power;  // power[m]: the turn of 2^m steps
    power[0] = turnsOf(delta);
    int levels = 1;  // the spacings 2^(levels - 1) .. 1
    while ((1 << levels) < steps) ++levels;
    for (int m = 1; m <= levels; ++m) power[m] = squared(power[m - 1]);
    Frames start;
    this->frames(from, start);
    for (int m = levels - 1; m >= 0; --m) {
      const int spacing = 1 << m;
      frames = start;
      turn(frames, power[m]);
      for (int k = spacing, walked = 0; k < steps; k += 2 * spacing, ++walked) {
        if (walked > 0 && walked % Walk::kReanchor == 0)
          this->frames(from + delta * k, frames);
        else if (walked > 0)
          turn(frames, power[m + 1]);
        if (visit(static_cast<const Frames&>(frames))) return true;
      }
    }
    return false;
  }

 private:
  Turns turnsOf(const JointVector& delta) const {
    Turns turns{};
    double increment = 0.0;
    for (int j = 0; j < dof(); ++j) {
      increment += joints_[j].sign * delta[j];
      turns[j] = cosSin(increment);
    }
    return turns;
  }

  // A walk's increments are small: below 0.05 rad the Taylor series to x^10 is exact in double
  // precision (the next term is under 1e-21) and costs a few multiplications, not a libm call.
  static std::array<double, 2> cosSin(double x) {
    if (std::abs(x) >= 0.05) return {std::cos(x), std::sin(x)};
    const double x2 = x * x;
    return {1.0 - x2 / 2 * (1.0 - x2 / 12 * (1.0 - x2 / 30 * (1.0 - x2 / 56 * (1.0 - x2 / 90)))),
            x * (1.0 - x2 / 6 * (1.0 - x2 / 20 * (1.0 - x2 / 42 * (1.0 - x2 / 72))))};
  }

  Turns squared(const Turns& turns) const {
    Turns twice{};
    for (int j = 0; j < dof(); ++j)
      twice[j] = {turns[j][0] * turns[j][0] - turns[j][1] * turns[j][1],
                  2.0 * turns[j][0] * turns[j][1]};
    return twice;
  }

  // Turns every frame after the base by its turn and places them again along the chain.
  void turn(Frames& frames, const Turns& turns) const {
    const int n = dof();
    for (int j = 0; j < n; ++j) {
      planar::Frame2& f = frames[j + 1];
      const double c = f.c * turns[j][0] - f.s * turns[j][1];
      f.s = f.s * turns[j][0] + f.c * turns[j][1];
      f.c = c;
      f.t = frames[j].apply({joints_[j].x, joints_[j].y});
    }
    frames[n + 1] = frames[n] * tool_;
  }

  std::vector<Joint> joints_;
  planar::Frame2 tool_;
  double tool_angle_;
};

// The closed form of an arm: the one it offers (ArmModel::planarChain()), or else, when all its
// joints turn about the base z axis and all its frames are upright, one read off its link frames
// at q = 0; none otherwise. Plugins that need the closed form call this, so arm models that do
// not offer one still work with them.
MANIP_API std::optional<PlanarChain> planarChainOf(const ArmModel& arm);

}  // namespace manip

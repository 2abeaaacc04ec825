// Role `actuator`: executes timed joint trajectories and reports the joint state; a
// simulator also reports where the objects on the table are.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "manip/collision_world.hpp"
#include "manip/plugin.hpp"
#include "manip/types.hpp"

namespace manip {

struct Trajectory {
  Path points;
  std::vector<double> times;  // s from the start, one per point, increasing
};

struct ExecutionResult {
  bool ok = true;
  std::string message;  // for a fault: which joint or servo, and why
};

struct ObjectState {
  std::string name;
  PlanarPose pose;
};

// Called as execution goes on (a simulator: at its recording rate), for replays.
using FrameCallback =
    std::function<void(double time, const JointVector& q, const std::vector<ObjectState>& objects)>;

class MANIP_API Actuator : public Plugin {
 public:
  static constexpr const char* kRole = "actuator";

  virtual ExecutionResult execute(const Trajectory& trajectory) = 0;
  virtual JointVector jointState() = 0;

  // Only actuators that can observe the table (a simulator, a camera) override these.
  virtual bool observesObjects() const { return false; }
  virtual void resetScene(const JointVector& /*q*/, const std::vector<ObjectSpec>& /*objects*/) {}
  virtual std::vector<ObjectState> observeObjects() { return {}; }
  virtual void setFrameCallback(FrameCallback /*callback*/) {}
};

}  // namespace manip

// Role `actuator`: executes timed joint trajectories and reports the joint state. An actuator
// that can see the table is also an ObjectObserver; a simulator is also a Simulation.
#pragma once

#include <atomic>
#include <functional>
#include <string>
#include <utility>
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
  // For a fault, so that a caller can act on it without parsing the message: the servo (or
  // motor) to blame, -1 when none is (a bus that failed while addressing all of them), its
  // joint, and the last joint state read from the hardware before the fault (empty if none).
  int servo = -1;
  std::string joint;
  JointVector joint_state;
  // The motion was stopped because Actuator::requestStop() asked (Ctrl-C), not by a fault.
  bool stopped = false;

  static ExecutionResult failed(std::string message) {
    ExecutionResult result;
    result.ok = false;
    result.message = std::move(message);
    return result;
  }
};

struct ObjectState {
  std::string name;
  PlanarPose pose;
};

// Called as execution goes on (a simulator: at its recording rate), for replays.
using FrameCallback =
    std::function<void(double time, const JointVector& q, const std::vector<ObjectState>& objects)>;

// Where the objects on the table are, as an actuator's sensors see them (a simulator, a
// camera). The Grasper uses it to check that a piece arrived.
class MANIP_API ObjectObserver {
 public:
  virtual std::vector<ObjectState> observeObjects() = 0;

 protected:
  ~ObjectObserver() = default;
};

// What a simulator offers besides moving: it can be set to a scene, and it reports frames.
class MANIP_API Simulation {
 public:
  // The arm at `q` and exactly these objects on the table.
  virtual void reset(const JointVector& q, const std::vector<ObjectSpec>& objects) = 0;
  virtual void setFrameCallback(FrameCallback callback) = 0;

 protected:
  ~Simulation() = default;
};

class MANIP_API Actuator : public Plugin {
 public:
  static constexpr const char* kRole = "actuator";

  virtual ExecutionResult execute(const Trajectory& trajectory) = 0;
  virtual JointVector jointState() = 0;

  // Null unless the actuator can see the table; null unless it is a simulator.
  virtual ObjectObserver* observer() { return nullptr; }
  virtual Simulation* simulation() { return nullptr; }

  // Asks a running execute() to stop as soon as it safely can (hardware: stop, then torque
  // off, the data sheet's safe stop) and to return `stopped`; every later execute() returns at
  // once the same way. Only stores a flag: a SIGINT or SIGTERM handler may call it.
  void requestStop() noexcept { stop_requested_.store(true, std::memory_order_relaxed); }
  bool stopRequested() const noexcept { return stop_requested_.load(std::memory_order_relaxed); }

 private:
  static_assert(std::atomic<bool>::is_always_lock_free, "requestStop() must be signal-safe");
  std::atomic<bool> stop_requested_{false};
};

}  // namespace manip

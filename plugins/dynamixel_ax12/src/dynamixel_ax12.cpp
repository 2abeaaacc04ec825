// Role `actuator`: the Hand/Eye arm's three Dynamixel AX-12(A) servos on one bus.
//   start-up   ping every ID, check the model is an AX-12, read its angle limits, set the
//              return delay, enable torque
//   execute    each waypoint as one SYNC_WRITE of goal position and moving speed (never speed
//              0, which means "no limit"), at the trajectory's times, after a read of the
//              present positions (the speed is from there); the motion ends when every joint
//              is within tolerance of the last waypoint
//   stop       Actuator::requestStop() is seen within a control tick: the servos are told to
//              hold where they are and their torque goes off (the safe stop); that execute()
//              and every later one return `stopped`
//   timing     a reply is waited for as long as its bytes take at the baud rate, plus the
//              servo's return delay, plus a host latency allowance (see protocol.hpp), twice
//              that on each retry, unless `timeout` fixes it; requests are retried `retries`
//              times before a servo counts as silent (only pings, reads and writes of a value
//              go through request(), so a retry never repeats a step; goals are SYNC_WRITEs,
//              which get no reply)
//   faults     overload or overheating latch a fault for that servo; a servo that stops
//              answering, a bus that fails (the adapter unplugged) or a goal not reached in
//              time stop execution too: each is returned (never thrown) with the servo ID, the
//              error bit where there is one and the last joint state read, and torque is
//              turned off, as best it can be, so that nothing keeps driving towards old goals
//   shut-down  torque off (best effort)
// Radians <-> ticks: 0..1023 over 300 deg, 512 = 0 rad, per-joint offset and direction. No
// goal outside the joint limits (the config's, the URDF's and the servo's own) is ever sent.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>
#include <thread>

#include "manip/actuator.hpp"
#include "manip/arm_model.hpp"
#include "serial_bus.hpp"

namespace manip::ax12 {
namespace {

using Clock = std::chrono::steady_clock;
constexpr double kRadiansPerTick = 300.0 / 1023.0 * M_PI / 180.0;
constexpr double kRadPerSecondPerSpeedUnit = 0.111 * 2 * M_PI / 60.0;  // 0.111 rpm a unit
// The longest a stop request waits while the driver waits for a waypoint's time.
constexpr auto kStopPollTick = std::chrono::milliseconds(5);
using SyncData = std::vector<std::pair<std::uint8_t, Bytes>>;

// Why a read of the servos failed: the joint (index) to blame and the words.
struct Fault {
  size_t joint;
  std::string message;
};

struct Joint {
  std::string name;
  std::uint8_t id = 1;
  double offset = 0.0;              // rad: joint angle at tick 512
  double direction = 1.0;           // +1 or -1
  double lower = 0.0, upper = 0.0;  // rad, the tightest of config, URDF and servo
  bool faulted = false;
  std::string fault;
};

class Ax12Actuator : public Actuator {
 public:
  explicit Ax12Actuator(PluginContext& context) : arm_(context.arm) {
    if (!arm_) throw Error("dynamixel_ax12 needs an arm_model");
    PluginParams& p = context.params;
    BusOptions bus;
    bus.port = p.text("port", "");
    if (bus.port.empty())
      p.fail("port", "missing required parameter 'port' (the serial device, such as /dev/ttyUSB0)");
    const int baud = p.integer("baud", 1000000);
    // The AX-12's rates run from 7843 to 1,000,000 baud; the bounds below keep a silent
    // servo's report, (retries + 1) tries of at most a second each, within seconds.
    p.requireRange("baud", baud, 7843, 1000000, " bits/s");
    bus.baud = static_cast<unsigned>(baud);
    if (p.node("timeout")) {  // else 0: computed for each packet
      bus.timeout = p.number("timeout", 0.0);
      if (bus.timeout <= 0)
        p.fail("timeout", "'timeout' must be positive (leave it out to have it computed)");
      p.requireRange("timeout", bus.timeout, 0.0, 1.0, " s");
    }
    bus.host_latency = p.number("host_latency", kDefaultHostLatency);
    bus.retries = p.integer("retries", 2);
    bus.echo = p.flag("echo", false);
    return_delay_ = p.integer("return_delay", 0);
    speed_limit_ = p.number("speed_limit", 2.0);
    tolerance_ = p.number("position_tolerance", 0.02);
    move_timeout_ = p.number("move_timeout", 5.0);
    time_scale_ = p.number("time_scale", 1.0);
    if (bus.retries < 0) p.fail("retries", "'retries' must not be negative");
    if (bus.host_latency < 0) p.fail("host_latency", "'host_latency' must not be negative");
    p.requireRange("retries", bus.retries, 0, 10, "");
    p.requireRange("host_latency", bus.host_latency, 0.0, 1.0, " s");
    if (return_delay_ < 0 || return_delay_ > kMaxReturnDelay)
      p.fail("return_delay", "'return_delay' is a register value, 0..254 (2 us a unit)");
    if (speed_limit_ <= 0 || tolerance_ <= 0 || move_timeout_ <= 0 || time_scale_ <= 0)
      p.fail(
          "speed_limit",
          "'speed_limit', 'position_tolerance', 'move_timeout' and 'time_scale' must be positive");
    p.requireRange("speed_limit", speed_limit_, 0.0, 12.0, " rad/s",
                   "the AX-12 turns at most 114 rpm");
    p.requireRange("position_tolerance", tolerance_, 0.0, 0.5, " rad");
    p.requireRange("move_timeout", move_timeout_, 0.0, 600.0, " s");
    p.requireRange("time_scale", time_scale_, 0.0, 100.0, "");
    readJoints(p);
    bus_ = std::make_unique<SerialBus>(bus);
    try {
      startUp();
    } catch (...) {  // servos already enabled must not stay so
      torqueOff(true);
      throw;
    }
  }

  // After a fault or a stop, torque off was already asked for one servo at a time: a bus that
  // failed to answer then is not waited for again.
  ~Ax12Actuator() override { torqueOff(stopped_.empty() && !stop_result_); }

  ExecutionResult execute(const Trajectory& trajectory) override {
    if (stop_result_) return *stop_result_;
    if (stopRequested()) return stopOnRequest();
    for (size_t j = 0; j < joints_.size(); ++j)
      if (joints_[j].faulted)
        return failure({j, servoName(joints_[j]) + " has a latched fault: " + joints_[j].fault});
    if (!stopped_.empty())
      return failure({joints_.size(), "dynamixel_ax12 stopped after a fault (" + stopped_ +
                                          "); torque is off: restart it to go on"});
    if (trajectory.points.empty()) return {};
    for (const JointVector& q : trajectory.points)
      if (q.size() != static_cast<int>(joints_.size()))
        return ExecutionResult::failed("dynamixel_ax12: trajectory has the wrong number of joints");
    const auto started = Clock::now();
    for (size_t k = 0; k < trajectory.points.size(); ++k) {
      // Wait for this waypoint's time, see where the servos are, then command it.
      if (!waitUntil(started +
                     std::chrono::duration_cast<Clock::duration>(
                         std::chrono::duration<double>(trajectory.times[k] * time_scale_))))
        return stopOnRequest();
      if (auto fault = readPresent()) return failure(*fault);
      try {
        bus_->send(syncWritePacket(goal_position, 4, goalsAt(trajectory, k)));
      } catch (const Error& e) {
        return failure(
            {joints_.size(), std::string("the bus failed commanding every servo: ") + e.what()});
      }
    }
    return settle(trajectory.points.back());
  }

  // Never throws: after a fault this is the last state read.
  JointVector jointState() override {
    if (stopped_.empty()) readPresent();
    return lastState();
  }

 private:
  JointVector lastState() const {
    JointVector q(static_cast<int>(joints_.size()));
    for (size_t j = 0; j < joints_.size(); ++j) q[static_cast<int>(j)] = present_[j];
    return q;
  }

  // Waypoint k for a SYNC_WRITE: each servo's goal, and the speed that gets it there from
  // where it was just read to be within the segment's time. From the present position, not
  // from the previous waypoint: a servo behind (the host was late with a waypoint, or the
  // previous segment was longer than this one) catches up instead of carrying its lag to the
  // end at this segment's speed, which, for a short last segment, missed `move_timeout`.
  SyncData goalsAt(const Trajectory& trajectory, size_t k) const {
    const JointVector& q = trajectory.points[k];
    const double dt = k == 0 ? 0.0 : trajectory.times[k] - trajectory.times[k - 1];
    SyncData goals;
    for (size_t j = 0; j < joints_.size(); ++j) {
      const int i = static_cast<int>(j);
      const double distance = std::abs(clamp(joints_[j], q[i]) - present_[j]);
      const double speed = dt > 0 ? distance / (dt * time_scale_) : speed_limit_;
      const Bytes goal = word(toTicks(joints_[j], q[i])), units = word(speedUnits(speed));
      goals.emplace_back(joints_[j].id, Bytes{goal[0], goal[1], units[0], units[1]});
    }
    return goals;
  }

  // The last waypoint: waits until every joint is there.
  ExecutionResult settle(const JointVector& goal) {
    const auto deadline = Clock::now() + std::chrono::duration<double>(move_timeout_);
    for (;;) {
      if (stopRequested()) return stopOnRequest();
      std::optional<size_t> away;  // the first joint not yet within tolerance
      for (size_t j = 0; j < joints_.size() && !away; ++j)
        if (std::abs(present_[j] - clamp(joints_[j], goal[static_cast<int>(j)])) > tolerance_)
          away = j;
      if (!away) return {};
      if (Clock::now() > deadline)
        return failure({*away, servoName(joints_[*away]) + " did not reach its goal within " +
                                   std::to_string(move_timeout_) + " s"});
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
      if (auto fault = readPresent()) return failure(*fault);
    }
  }

  // Sleeps in short slices, so that a stop request is seen within a tick even between
  // waypoints far apart; false when one came.
  bool waitUntil(Clock::time_point when) const {
    for (;;) {
      if (stopRequested()) return false;
      const auto now = Clock::now();
      if (now >= when) return true;
      std::this_thread::sleep_for(std::min<Clock::duration>(when - now, kStopPollTick));
    }
  }

  // The data sheet's safe stop. Holding the last position read first means that a servo that
  // misses the torque-off writes does not go on towards the old goal.
  ExecutionResult stopOnRequest() {
    SyncData hold;
    for (size_t j = 0; j < joints_.size(); ++j)
      hold.emplace_back(joints_[j].id, word(toTicks(joints_[j], present_[j])));
    try {
      bus_->send(syncWritePacket(goal_position, 2, hold));
    } catch (const Error&) {  // the torque-off writes below say how far the bus still goes
    }
    const std::vector<std::uint8_t> off = torqueOff(true);
    std::vector<std::uint8_t> unconfirmed;
    for (const Joint& joint : joints_)
      if (std::find(off.begin(), off.end(), joint.id) == off.end()) unconfirmed.push_back(joint.id);
    std::string message = "stopped on request: ";
    if (!off.empty()) message += "torque off on " + servoList(off);
    if (!unconfirmed.empty())
      message += (off.empty() ? "" : "; ") + servoList(unconfirmed) + " did not confirm torque off";
    ExecutionResult result = ExecutionResult::failed(message);
    result.stopped = true;
    result.joint_state = lastState();
    stop_result_ = result;
    return result;
  }

  static std::string servoList(const std::vector<std::uint8_t>& ids) {
    std::string text = ids.size() == 1 ? "servo " : "servos ";
    for (size_t i = 0; i < ids.size(); ++i) text += (i ? ", " : "") + std::to_string(ids[i]);
    return text;
  }

  // "3 tries over 239 ms", for the messages about a servo that does not answer.
  std::string tries(const Bytes& packet) const {
    const int count = bus_->options().retries + 1;
    char text[64];
    std::snprintf(text, sizeof text, "%d %s over %.0f ms", count, count == 1 ? "try" : "tries",
                  bus_->silenceFor(packet) * 1000.0);
    return text;
  }

  static std::string servoName(const Joint& joint) {
    return "servo " + std::to_string(joint.id) + " (" + joint.name + ")";
  }

  // The result of a fault during execution (`fault.joint` past the end: no one servo); the
  // first such fault stops the driver and turns torque off.
  ExecutionResult failure(const Fault& fault) {
    ExecutionResult result = ExecutionResult::failed(fault.message);
    if (fault.joint < joints_.size()) {
      result.servo = joints_[fault.joint].id;
      result.joint = joints_[fault.joint].name;
    }
    result.joint_state = lastState();
    if (stopped_.empty()) {
      stopped_ = fault.message;
      torqueOff(true);
    }
    return result;
  }

  // Best effort, and quick on a bus that is gone: one SYNC_WRITE reaches every servo at once,
  // then (with `confirm`) each is written to on its own, which it acknowledges; a failure of
  // the port itself ends the attempt. Returns the servos that acknowledged.
  std::vector<std::uint8_t> torqueOff(bool confirm) noexcept {
    std::vector<std::uint8_t> confirmed;
    if (!bus_) return confirmed;
    try {
      SyncData off;
      for (const Joint& joint : joints_) off.emplace_back(joint.id, Bytes{0});
      bus_->send(syncWritePacket(torque_enable, 1, off));
      for (const Joint& joint : joints_)
        if (confirm && bus_->request(joint.id, writePacket(joint.id, torque_enable, {0})))
          confirmed.push_back(joint.id);
    } catch (...) {
    }
    return confirmed;
  }

  void readJoints(PluginParams& p) {
    const auto& arm_joints = arm_->joints();
    const YAML::Node list = p.node("joints");
    if (list && (!list.IsSequence() || list.size() != arm_joints.size()))
      p.fail("joints", "'joints' must list one entry per arm joint (" +
                           std::to_string(arm_joints.size()) + ")");
    for (size_t j = 0; j < arm_joints.size(); ++j) {
      Joint joint;
      joint.name = arm_joints[j].name;
      joint.id = static_cast<std::uint8_t>(j + 1);
      joint.lower = arm_joints[j].lower;
      joint.upper = arm_joints[j].upper;
      if (list) {
        PluginParams entry(list[j], p.file(), "dynamixel_ax12 joint " + std::to_string(j));
        const int id = entry.integer("id", static_cast<int>(j + 1));
        if (id < 0 || id > 253) entry.fail("id", "servo IDs are 0..253");
        joint.id = static_cast<std::uint8_t>(id);
        joint.offset = entry.number("offset", 0.0);
        joint.direction = entry.number("direction", 1.0);
        if (joint.direction != 1.0 && joint.direction != -1.0)
          entry.fail("direction", "'direction' must be 1 or -1");
        joint.lower = std::max(joint.lower, entry.number("lower", joint.lower));
        joint.upper = std::min(joint.upper, entry.number("upper", joint.upper));
        entry.rejectUnknown();
      }
      joints_.push_back(joint);
    }
    present_.assign(joints_.size(), 0.0);
  }

  std::optional<Status> require(const Joint& joint, const Bytes& packet, const std::string& what) {
    auto status = bus_->request(joint.id, packet);
    if (!status)
      throw Error("dynamixel_ax12: servo " + std::to_string(joint.id) + " (" + joint.name +
                  ") does not answer " + what + " on " + bus_->options().port + " at " +
                  std::to_string(bus_->options().baud) + " baud (" + tries(packet) + ")");
    return status;
  }

  void startUp() {
    for (Joint& joint : joints_) {
      require(joint, instructionPacket(joint.id, ping), "a ping");
      const auto model =
          require(joint, readPacket(joint.id, model_number, 2), "a model-number read");
      const int number = model->params.size() == 2 ? model->params[0] | model->params[1] << 8 : -1;
      if (number != kAx12Model)
        throw Error("dynamixel_ax12: servo " + std::to_string(joint.id) + " reports model " +
                    std::to_string(number) + ", not an AX-12 (12)");
      const auto limits =
          require(joint, readPacket(joint.id, cw_angle_limit, 4), "an angle-limit read");
      if (limits->params.size() == 4) {
        // The servo's own limits, in joint angles (direction may swap them).
        const double a = fromTicks(joint, limits->params[0] | limits->params[1] << 8);
        const double b = fromTicks(joint, limits->params[2] | limits->params[3] << 8);
        joint.lower = std::max(joint.lower, std::min(a, b));
        joint.upper = std::min(joint.upper, std::max(a, b));
      }
      require(joint,
              writePacket(joint.id, return_delay, {static_cast<std::uint8_t>(return_delay_)}),
              "a return-delay write");
      require(joint, writePacket(joint.id, torque_enable, {1}), "torque enable");
    }
    bus_->setReturnDelay(return_delay_ * kReturnDelayUnit);
    if (auto fault = readPresent()) throw Error("dynamixel_ax12: at start-up: " + fault->message);
  }

  // Reads every present position; silence, a failing bus or a status error bit that latches
  // is returned as the fault.
  std::optional<Fault> readPresent() {
    for (size_t j = 0; j < joints_.size(); ++j) {
      Joint& joint = joints_[j];
      const Bytes packet = readPacket(joint.id, present_position, 2);
      std::optional<Status> status;
      try {
        status = bus_->request(joint.id, packet);
      } catch (const Error& e) {
        return Fault{j, servoName(joint) + " cannot be read: " + e.what()};
      }
      if (!status) return Fault{j, servoName(joint) + " stopped answering (" + tries(packet) + ")"};
      if (status->error & (overload | overheating)) {
        joint.faulted = true;
        joint.fault = describeErrors(status->error & (overload | overheating));
        return Fault{j, servoName(joint) + " reports " + joint.fault};
      }
      if (status->params.size() == 2)
        present_[j] = fromTicks(joint, status->params[0] | status->params[1] << 8);
    }
    return std::nullopt;
  }

  static double clamp(const Joint& joint, double q) {
    return std::clamp(q, joint.lower, joint.upper);
  }

  static std::uint16_t toTicks(const Joint& joint, double q) {
    const double ticks =
        512.0 + joint.direction * (clamp(joint, q) - joint.offset) / kRadiansPerTick;
    return static_cast<std::uint16_t>(std::clamp(std::lround(ticks), 0L, 1023L));
  }
  static double fromTicks(const Joint& joint, int ticks) {
    return joint.offset + joint.direction * (ticks - 512) * kRadiansPerTick;
  }
  std::uint16_t speedUnits(double rad_per_second) const {
    const double units = std::min(rad_per_second, speed_limit_) / kRadPerSecondPerSpeedUnit;
    return static_cast<std::uint16_t>(
        std::clamp(std::lround(units), 1L, 1023L));  // 0 would mean "no limit"
  }

  const ArmModel* arm_;
  std::vector<Joint> joints_;
  std::vector<double> present_;
  std::unique_ptr<SerialBus> bus_;
  int return_delay_;
  double speed_limit_, tolerance_, move_timeout_, time_scale_;
  std::string stopped_;                         // the fault that stopped execution, if one did
  std::optional<ExecutionResult> stop_result_;  // what a stop on request returned
};

}  // namespace
}  // namespace manip::ax12

MANIP_PLUGIN(manip::Actuator, "dynamixel_ax12", manip::ax12::Ax12Actuator)

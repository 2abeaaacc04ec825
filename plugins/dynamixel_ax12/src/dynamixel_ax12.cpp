// Role `actuator`: the Hand/Eye arm's three Dynamixel AX-12(A) servos on one bus.
//   start-up   ping every ID, check the model is an AX-12, read its angle limits, set the
//              return delay, enable torque
//   execute    each waypoint as one SYNC_WRITE of goal position and moving speed (never speed
//              0, which means "no limit"), at the trajectory's times; present positions are
//              read back, and the motion ends when every joint is within tolerance
//   faults     overload or overheating latch a fault for that servo; a servo that stops
//              answering, a bus that fails (the adapter unplugged) or a goal not reached in
//              time stop execution too: each is returned (never thrown) with the servo ID, the
//              error bit where there is one and the last joint state read, and torque is
//              turned off, as best it can be, so that nothing keeps driving towards old goals
//   shut-down  torque off (best effort)
// Radians <-> ticks: 0..1023 over 300 deg, 512 = 0 rad, per-joint offset and direction. No
// goal outside the joint limits (the config's, the URDF's and the servo's own) is ever sent.
#include <chrono>
#include <cmath>
#include <memory>
#include <thread>

#include "manip/actuator.hpp"
#include "manip/arm_model.hpp"
#include "serial_bus.hpp"

namespace manip::ax12 {
namespace {

using Clock = std::chrono::steady_clock;
constexpr double kRadiansPerTick = 300.0 / 1023.0 * M_PI / 180.0;
constexpr double kRadPerSecondPerSpeedUnit = 0.111 * 2 * M_PI / 60.0;  // 0.111 rpm a unit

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
    bus.baud = static_cast<unsigned>(p.integer("baud", 1000000));
    bus.timeout = p.number("timeout", 0.02);
    bus.retries = p.integer("retries", 2);
    bus.echo = p.flag("echo", false);
    return_delay_ = p.integer("return_delay", 0);
    speed_limit_ = p.number("speed_limit", 2.0);
    tolerance_ = p.number("position_tolerance", 0.02);
    move_timeout_ = p.number("move_timeout", 5.0);
    time_scale_ = p.number("time_scale", 1.0);
    if (bus.timeout <= 0 || bus.retries < 0)
      p.fail("timeout", "'timeout' must be positive and 'retries' not negative");
    if (speed_limit_ <= 0 || tolerance_ <= 0 || move_timeout_ <= 0 || time_scale_ <= 0)
      p.fail(
          "speed_limit",
          "'speed_limit', 'position_tolerance', 'move_timeout' and 'time_scale' must be positive");
    readJoints(p);
    bus_ = std::make_unique<SerialBus>(bus);
    try {
      startUp();
    } catch (...) {  // servos already enabled must not stay so
      torqueOff();
      throw;
    }
  }

  ~Ax12Actuator() override { torqueOff(); }

  ExecutionResult execute(const Trajectory& trajectory) override {
    for (size_t j = 0; j < joints_.size(); ++j)
      if (joints_[j].faulted)
        return failure({j, servoName(joints_[j]) + " has a latched fault: " + joints_[j].fault});
    if (!stopped_.empty())
      return failure({joints_.size(), "dynamixel_ax12 stopped after a fault (" + stopped_ +
                                          "); torque is off: restart it to go on"});
    if (trajectory.points.empty()) return {};
    const auto started = Clock::now();
    for (size_t k = 0; k < trajectory.points.size(); ++k) {
      const JointVector& q = trajectory.points[k];
      if (q.size() != static_cast<int>(joints_.size()))
        return ExecutionResult::failed("dynamixel_ax12: trajectory has the wrong number of joints");
      const double dt = k == 0 ? 0.0 : trajectory.times[k] - trajectory.times[k - 1];
      std::vector<std::pair<std::uint8_t, Bytes>> goals;
      for (size_t j = 0; j < joints_.size(); ++j) {
        const double previous =
            k == 0 ? present_[j] : trajectory.points[k - 1][static_cast<int>(j)];
        const double speed = dt > 0
                                 ? std::abs(q[static_cast<int>(j)] - previous) / (dt * time_scale_)
                                 : speed_limit_;
        const std::uint16_t ticks = toTicks(joints_[j], q[static_cast<int>(j)]),
                            units = speedUnits(speed);
        const Bytes data{
            static_cast<std::uint8_t>(ticks & 0xFF), static_cast<std::uint8_t>(ticks >> 8),
            static_cast<std::uint8_t>(units & 0xFF), static_cast<std::uint8_t>(units >> 8)};
        goals.emplace_back(joints_[j].id, data);
      }
      // Wait for this waypoint's time, then command it.
      std::this_thread::sleep_until(
          started + std::chrono::duration_cast<Clock::duration>(
                        std::chrono::duration<double>(trajectory.times[k] * time_scale_)));
      try {
        bus_->send(syncWritePacket(goal_position, 4, goals));
      } catch (const Error& e) {
        return failure(
            {joints_.size(), std::string("the bus failed commanding every servo: ") + e.what()});
      }
      if (auto fault = readPresent()) return failure(*fault);
    }
    // The last waypoint: wait until every joint is there.
    const JointVector& goal = trajectory.points.back();
    const auto deadline = Clock::now() + std::chrono::duration<double>(move_timeout_);
    for (;;) {
      bool there = true;
      for (size_t j = 0; j < joints_.size(); ++j)
        there = there &&
                std::abs(present_[j] - clamp(joints_[j], goal[static_cast<int>(j)])) <= tolerance_;
      if (there) return {};
      if (Clock::now() > deadline) {
        for (size_t j = 0; j < joints_.size(); ++j)
          if (std::abs(present_[j] - clamp(joints_[j], goal[static_cast<int>(j)])) > tolerance_)
            return failure({j, servoName(joints_[j]) + " did not reach its goal within " +
                                   std::to_string(move_timeout_) + " s"});
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
      if (auto fault = readPresent()) return failure(*fault);
    }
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
      torqueOff();
    }
    return result;
  }

  // Best effort, and quick on a bus that is gone: the first servo that cannot be reached
  // because the port itself fails ends the attempt.
  void torqueOff() noexcept {
    if (!bus_) return;
    for (const Joint& joint : joints_) {
      try {
        bus_->request(joint.id, writePacket(joint.id, torque_enable, {0}));
      } catch (...) {
        return;
      }
    }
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
                  std::to_string(bus_->options().baud) + " baud (" +
                  std::to_string(bus_->options().retries + 1) + " tries)");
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
    if (auto fault = readPresent()) throw Error("dynamixel_ax12: at start-up: " + fault->message);
  }

  // Reads every present position; silence, a failing bus or a status error bit that latches
  // is returned as the fault.
  std::optional<Fault> readPresent() {
    for (size_t j = 0; j < joints_.size(); ++j) {
      Joint& joint = joints_[j];
      std::optional<Status> status;
      try {
        status = bus_->request(joint.id, readPacket(joint.id, present_position, 2));
      } catch (const Error& e) {
        return Fault{j, servoName(joint) + " cannot be read: " + e.what()};
      }
      if (!status)
        return Fault{j, servoName(joint) + " stopped answering (" +
                            std::to_string(bus_->options().retries + 1) + " tries)"};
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
  std::string stopped_;  // the fault that stopped execution, if one did
};

}  // namespace
}  // namespace manip::ax12

MANIP_PLUGIN(manip::Actuator, "dynamixel_ax12", manip::ax12::Ax12Actuator)

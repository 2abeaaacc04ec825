#include "virtual_ax12.hpp"

#include <fcntl.h>
#include <poll.h>
#include <termios.h>
#include <unistd.h>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

namespace manip::test {
using namespace manip::ax12;
using Clock = std::chrono::steady_clock;

namespace {
// 1 speed unit = 0.111 rpm; 1 tick = 300/1023 deg.
constexpr double kTicksPerSecondPerUnit = 0.111 * 360.0 / 60.0 / (300.0 / 1023.0);
}  // namespace

VirtualAx12Bus::VirtualAx12Bus(std::vector<std::uint8_t> ids, double speed_scale)
    : speed_scale_(speed_scale) {
  master_ = posix_openpt(O_RDWR | O_NOCTTY);
  if (master_ < 0 || grantpt(master_) != 0 || unlockpt(master_) != 0)
    throw std::runtime_error("cannot open a pseudo-terminal");
  // Not inherited by the processes a test starts (the driver under test among them): a copy
  // of the master there would keep the port alive after the bus dies.
  fcntl(master_, F_SETFD, FD_CLOEXEC);
  port_ = ptsname(master_);
  termios raw{};
  tcgetattr(master_, &raw);
  cfmakeraw(&raw);
  tcsetattr(master_, TCSANOW, &raw);
  for (std::uint8_t id : ids) {
    Servo servo;
    servo.table[model_number] = kAx12Model;
    servo.table[3] = id;
    servo.table[cw_angle_limit] = 0;
    servo.table[ccw_angle_limit] = 0xFF;  // 1023
    servo.table[ccw_angle_limit + 1] = 0x03;
    servo.table[status_return_level] = 2;
    servo.table[return_delay] = 250;
    servo.table[goal_position] = 0x00;
    servo.table[goal_position + 1] = 0x02;  // 512
    servo.table[present_position] = 0x00;
    servo.table[present_position + 1] = 0x02;
    servos_[id] = servo;
  }
  thread_ = std::thread([this] { run(); });
}

VirtualAx12Bus::~VirtualAx12Bus() {
  stop_ = true;
  thread_.join();
  if (master_ >= 0) close(master_);
}

void VirtualAx12Bus::dropReplies(int count) {
  std::lock_guard lock(mutex_);
  drop_ = count;
}
void VirtualAx12Bus::corruptReplies(int count) {
  std::lock_guard lock(mutex_);
  corrupt_ = count;
}
void VirtualAx12Bus::delayReplies(int count, double seconds) {
  std::lock_guard lock(mutex_);
  delay_count_ = count;
  delay_ = seconds;
}
void VirtualAx12Bus::setEcho(bool echo) {
  std::lock_guard lock(mutex_);
  echo_ = echo;
}
void VirtualAx12Bus::setErrorBits(std::uint8_t id, std::uint8_t bits) {
  std::lock_guard lock(mutex_);
  servos_.at(id).error_bits = bits;
}
void VirtualAx12Bus::silence(std::uint8_t id) {
  std::lock_guard lock(mutex_);
  servos_.at(id).silent = true;
}
void VirtualAx12Bus::setModel(std::uint8_t id, std::uint16_t model) {
  std::lock_guard lock(mutex_);
  servos_.at(id).table[model_number] = static_cast<std::uint8_t>(model & 0xFF);
  servos_.at(id).table[model_number + 1] = static_cast<std::uint8_t>(model >> 8);
}

void VirtualAx12Bus::dieAfter(int packets) {
  std::lock_guard lock(mutex_);
  die_after_ = static_cast<std::size_t>(std::max(packets, 0));
}
void VirtualAx12Bus::stopAnsweringAfter(int packets) {
  std::lock_guard lock(mutex_);
  answer_until_ = static_cast<std::size_t>(std::max(packets, 0));
}
bool VirtualAx12Bus::dead() const {
  std::lock_guard lock(mutex_);
  return master_ < 0;
}

std::vector<Bytes> VirtualAx12Bus::instructions() const {
  std::lock_guard lock(mutex_);
  return instructions_;
}

int VirtualAx12Bus::table(std::uint8_t id, std::uint8_t address, int bytes) const {
  std::lock_guard lock(mutex_);
  const auto& t = servos_.at(id).table;
  return bytes == 1 ? t[address] : t[address] | t[address + 1] << 8;
}

void VirtualAx12Bus::run() {
  PacketParser parser;  // instruction packets share the status packets' framing
  std::array<std::uint8_t, 512> buffer{};
  auto last = Clock::now();
  while (!stop_) {
    if (dead()) {
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
      continue;
    }
    pollfd fd{master_, POLLIN, 0};
    if (poll(&fd, 1, 2) > 0 && (fd.revents & POLLIN)) {
      const ssize_t n = ::read(master_, buffer.data(), buffer.size());
      if (n > 0) parser.feed(buffer.data(), static_cast<std::size_t>(n));
    }
    const auto now = Clock::now();
    std::lock_guard lock(mutex_);
    move(std::chrono::duration<double>(now - last).count());
    last = now;
    while (const auto packet = parser.next()) {
      Bytes raw =
          statusPacket(packet->id, packet->error, packet->params);  // the same bytes as sent
      instructions_.push_back(raw);
      if (echo_) ::write(master_, raw.data(), raw.size());
      handle(*packet, raw);
      if (die_after_ > 0 && instructions_.size() >= die_after_) {
        close(master_);
        master_ = -1;
        break;
      }
    }
  }
}

void VirtualAx12Bus::move(double seconds) {
  for (auto& [id, servo] : servos_) {
    auto& t = servo.table;
    if (!t[torque_enable]) continue;
    const double goal = t[goal_position] | t[goal_position + 1] << 8;
    const int units = t[moving_speed] | t[moving_speed + 1] << 8;
    // Speed 0 would mean "as fast as possible": treat it as the maximum.
    const double speed = (units == 0 ? 1023 : units) * kTicksPerSecondPerUnit * speed_scale_;
    const double step = speed * seconds;
    servo.position += std::clamp(goal - servo.position, -step, step);
    const int ticks = static_cast<int>(std::lround(servo.position));
    t[present_position] = static_cast<std::uint8_t>(ticks & 0xFF);
    t[present_position + 1] = static_cast<std::uint8_t>(ticks >> 8);
  }
}

void VirtualAx12Bus::writeTable(Servo& servo, const Bytes& params) {
  const std::uint8_t address = params[0];
  for (std::size_t i = 1; i < params.size() && address + i - 1 < servo.table.size(); ++i)
    servo.table[address + i - 1] = params[i];
}

void VirtualAx12Bus::reply(Servo& servo, std::uint8_t id, const Bytes& params) {
  if (servo.silent || (answer_until_ > 0 && instructions_.size() > answer_until_)) return;
  if (drop_ > 0) {
    --drop_;
    return;
  }
  Bytes packet = statusPacket(id, servo.error_bits, params);
  if (corrupt_ > 0) {
    --corrupt_;
    packet.back() ^= 0x5A;
  }
  if (delay_count_ > 0) {
    --delay_count_;
    std::this_thread::sleep_for(std::chrono::duration<double>(delay_));
  }
  ::write(master_, packet.data(), packet.size());
}

void VirtualAx12Bus::handle(const Status& packet, const Bytes&) {
  const std::uint8_t id = packet.id, instruction = packet.error;
  const Bytes& params = packet.params;
  if (instruction == sync_write && id == kBroadcast && params.size() >= 2) {
    const std::uint8_t address = params[0], length = params[1];
    for (std::size_t i = 2; i + length < params.size() + 1; i += length + 1) {
      auto found = servos_.find(params[i]);
      if (found == servos_.end()) continue;
      Bytes write_params{address};
      for (std::size_t k = 0; k < length; ++k) write_params.push_back(params[i + 1 + k]);
      writeTable(found->second, write_params);
    }
    return;
  }
  if (instruction == action && id == kBroadcast) {
    for (auto& [sid, servo] : servos_)
      if (!servo.registered.empty()) {
        writeTable(servo, servo.registered);
        servo.registered.clear();
      }
    return;
  }
  auto found = servos_.find(id);
  if (found == servos_.end()) return;
  Servo& servo = found->second;
  const int level = servo.table[status_return_level];
  switch (instruction) {
    case ping:
      reply(servo, id, {});
      break;
    case read: {
      if (params.size() != 2) break;
      Bytes data;
      for (int k = 0; k < params[1] && params[0] + k < static_cast<int>(servo.table.size()); ++k)
        data.push_back(servo.table[params[0] + k]);
      if (level >= 1) reply(servo, id, data);
      break;
    }
    case write:
      if (params.empty()) break;
      writeTable(servo, params);
      if (level >= 2) reply(servo, id, {});
      break;
    case reg_write:
      servo.registered = params;
      if (level >= 2) reply(servo, id, {});
      break;
    default: {
      const std::uint8_t saved = servo.error_bits;
      servo.error_bits |= instruction_error;
      reply(servo, id, {});
      servo.error_bits = saved;
    }
  }
}

}  // namespace manip::test

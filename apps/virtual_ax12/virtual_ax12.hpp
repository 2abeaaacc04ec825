// A virtual Dynamixel AX-12 bus on a pseudo-terminal: N servos' control tables (goal, speed,
// present position moving towards the goal at the set speed, torque enable, limits, status
// return level, return delay) answering PING, READ, WRITE, REG_WRITE, ACTION and SYNC_WRITE
// with correct status packets, plus fault injection.
#pragma once

#include <array>
#include <atomic>
#include <map>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "protocol.hpp"

namespace manip::test {

class VirtualAx12Bus {
 public:
  // `speed_scale` makes the servos move that many times faster than real ones.
  explicit VirtualAx12Bus(std::vector<std::uint8_t> ids, double speed_scale = 1.0);
  ~VirtualAx12Bus();
  VirtualAx12Bus(const VirtualAx12Bus&) = delete;
  VirtualAx12Bus& operator=(const VirtualAx12Bus&) = delete;

  const std::string& port() const { return port_; }

  // Fault injection; each applies to the next replies, in order.
  void dropReplies(int count);
  void corruptReplies(int count);                // a wrong checksum
  void delayReplies(int count, double seconds);  // longer than the driver waits
  void setEcho(bool echo);                       // send back every instruction, as some circuits do
  void setErrorBits(std::uint8_t id, std::uint8_t bits);  // in every status of that servo
  void silence(std::uint8_t id);                          // the servo never answers
  void setModel(std::uint8_t id, std::uint16_t model);
  // Counted in instruction packets received since start-up (0: never). Dying closes the
  // pseudo-terminal, as unplugging the adapter does: the driver's reads and writes then fail
  // with an I/O error. Stopping answering keeps the port open and silent.
  void dieAfter(int packets);
  void stopAnsweringAfter(int packets);
  bool dead() const;

  // What the bus saw and holds.
  std::vector<ax12::Bytes> instructions() const;  // every packet received, whole
  int table(std::uint8_t id, std::uint8_t address, int bytes = 2) const;

 private:
  struct Servo {
    std::array<std::uint8_t, 74> table{};
    double position = 512.0;  // ticks, as a real number while moving
    std::uint8_t error_bits = 0;
    bool silent = false;
    ax12::Bytes registered;  // REG_WRITE, applied on ACTION
  };
  void run();
  void handle(const ax12::Status& packet, const ax12::Bytes& raw);
  void reply(Servo& servo, std::uint8_t id, const ax12::Bytes& params);
  void writeTable(Servo& servo, const ax12::Bytes& params);
  void move(double seconds);

  int master_ = -1;
  std::string port_;
  double speed_scale_;
  std::map<std::uint8_t, Servo> servos_;
  mutable std::mutex mutex_;
  std::vector<ax12::Bytes> instructions_;
  int drop_ = 0, corrupt_ = 0, delay_count_ = 0;
  std::size_t die_after_ = 0, answer_until_ = 0;
  double delay_ = 0.0;
  bool echo_ = false;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace manip::test

// Dynamixel Protocol 1.0, as the AX-12(A) speaks it: packet encoding, a status-packet parser
// that resynchronises on garbage, and the meaning of the status error bits. ROBOTIS's SDK is
// not packaged for Debian, so this is written here, against the protocol's published layout:
//   instruction  FF FF ID LEN INST PARAM... CHK
//   status       FF FF ID LEN ERR  PARAM... CHK     LEN = number of params + 2
//   CHK          ~(ID + LEN + INST/ERR + sum(PARAM)) & 0xFF
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace manip::ax12 {

using Bytes = std::vector<std::uint8_t>;

inline constexpr std::uint8_t kBroadcast = 0xFE;
enum Instruction : std::uint8_t {
  ping = 0x01,
  read = 0x02,
  write = 0x03,
  reg_write = 0x04,
  action = 0x05,
  sync_write = 0x83
};

// Control table addresses of the AX-12 used here.
enum Address : std::uint8_t {
  model_number = 0,
  return_delay = 5,
  cw_angle_limit = 6,
  ccw_angle_limit = 8,
  torque_enable = 24,
  goal_position = 30,
  moving_speed = 32,
  present_position = 36,
  status_return_level = 16
};

inline constexpr std::uint16_t kAx12Model = 12;

std::uint8_t checksum(const Bytes& body);  // over ID, LEN, INST/ERR and params
Bytes instructionPacket(std::uint8_t id, std::uint8_t instruction, const Bytes& params = {});
Bytes statusPacket(std::uint8_t id, std::uint8_t error, const Bytes& params = {});
Bytes writePacket(std::uint8_t id, std::uint8_t address, const Bytes& data);
Bytes readPacket(std::uint8_t id, std::uint8_t address, std::uint8_t length);
// One SYNC_WRITE to the broadcast ID: the same `length` bytes at `address` of each servo.
Bytes syncWritePacket(std::uint8_t address, std::uint8_t length,
                      const std::vector<std::pair<std::uint8_t, Bytes>>& data);
Bytes word(std::uint16_t value);  // little endian, as the control table stores it

struct Status {
  std::uint8_t id = 0;
  std::uint8_t error = 0;
  Bytes params;
};

// Status error bits, in bit order.
enum ErrorBit : std::uint8_t {
  input_voltage = 1 << 0,
  angle_limit = 1 << 1,
  overheating = 1 << 2,
  range = 1 << 3,
  checksum_error = 1 << 4,
  overload = 1 << 5,
  instruction_error = 1 << 6
};
std::string describeErrors(std::uint8_t error);  // "overload, overheating"

// How long to wait for the status packet an instruction gets back. Every byte is 10 bits on
// the line (start, 8 data, stop); the servo waits its return delay before answering; the host
// adds its own latency (a USB adapter's buffering, the scheduler of a busy machine), which is
// by far the largest term. DynamixelSDK allows twice a 16 ms USB latency timer plus 2 ms.
inline constexpr double kReturnDelayUnit = 2e-6;  // s per unit of the return delay register
inline constexpr int kMaxReturnDelay = 254;       // the register's largest value: 0.508 ms
inline constexpr double kDefaultHostLatency = 2 * 0.016 + 0.002;
// The bytes of the status packet `instruction` is answered with (6, plus the data a READ
// asks for).
std::size_t statusSize(const Bytes& instruction);
// Seconds from handing `instruction` to the port until its whole status must have arrived.
double replyTimeout(const Bytes& instruction, unsigned baud, double return_delay,
                    double host_latency);

// Feeds on a byte stream and yields whole, checksum-valid packets. Bytes before FF FF, frames
// with a bad checksum and frames with an impossible length are dropped and counted.
class PacketParser {
 public:
  void feed(const std::uint8_t* data, std::size_t size);
  std::optional<Status> next();
  void clear() { buffer_.clear(); }

  long bad_checksums = 0;
  long dropped_bytes = 0;
  long bad_lengths = 0;

 private:
  Bytes buffer_;
};

}  // namespace manip::ax12

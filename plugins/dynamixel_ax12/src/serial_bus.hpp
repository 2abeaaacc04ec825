// One half-duplex Dynamixel bus on a serial port (Boost.Asio), with the request discipline the
// AX-12 needs: stale input flushed before each request, optional removal of the request's own
// echo, a per-packet timeout, replies matched to the request's ID, bounded retries.
#pragma once

#include <boost/asio/io_context.hpp>
#include <boost/asio/serial_port.hpp>
#include <optional>
#include <string>

#include "protocol.hpp"

namespace manip::ax12 {

struct BusOptions {
  std::string port;
  unsigned baud = 1000000;
  double timeout = 0.02;  // s per packet
  int retries = 2;        // after the first try
  bool echo = false;      // the circuit echoes what is sent
};

struct BusCounters {
  long timeouts = 0, retries = 0, bad_checksums = 0, wrong_ids = 0, servo_checksum_errors = 0,
       servo_instruction_errors = 0;
};

class SerialBus {
 public:
  explicit SerialBus(const BusOptions& options);  // throws manip::Error naming the port
  ~SerialBus();

  // Sends `packet` to servo `id` and returns its status, retrying on silence, garbage or a
  // checksum/instruction error the servo reports; nullopt when every try failed.
  std::optional<Status> request(std::uint8_t id, const Bytes& packet);
  // Sends a packet that gets no reply (broadcast, SYNC_WRITE, ACTION).
  void send(const Bytes& packet);

  const BusCounters& counters() const { return counters_; }
  const BusOptions& options() const { return options_; }

 private:
  void write(const Bytes& packet);
  bool readSome(double seconds);  // appends to the parser; false on timeout
  void flushInput();

  BusOptions options_;
  boost::asio::io_context io_;
  boost::asio::serial_port port_;
  PacketParser parser_;
  Bytes scratch_;
  BusCounters counters_;
};

}  // namespace manip::ax12

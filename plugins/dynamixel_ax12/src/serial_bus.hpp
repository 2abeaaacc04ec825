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

// The longest a retry waits is 2^kMaxDoublings times the first try: many retries must not
// add up to minutes.
inline constexpr int kMaxDoublings = 3;

struct BusOptions {
  std::string port;
  unsigned baud = 1000000;
  // s each try waits for a reply, the same for every packet and try; 0: replyTimeout() of the
  // packet for the first try, doubled for each retry up to kMaxDoublings times.
  double timeout = 0.0;
  double host_latency = kDefaultHostLatency;  // s, for replyTimeout()
  // s, the servos' return delay, for replyTimeout(); until the driver has written the
  // register, the largest it may hold.
  double return_delay = kMaxReturnDelay * kReturnDelayUnit;
  int retries = 2;    // after the first try
  bool echo = false;  // the circuit echoes what is sent
};

struct BusCounters {
  long timeouts = 0, retries = 0, bad_checksums = 0, wrong_ids = 0, stale_replies = 0,
       servo_checksum_errors = 0, servo_instruction_errors = 0;
};

class SerialBus {
 public:
  explicit SerialBus(const BusOptions& options);  // throws manip::Error naming the port
  ~SerialBus();

  // Sends `packet` to servo `id` and returns its status, retrying on silence, garbage or a
  // checksum/instruction error the servo reports; nullopt when every try failed. Only for
  // packets that are safe to send twice: pings, reads, and writes of a value (not of a step).
  // Retries wait longer and longer (see BusOptions::timeout): a lost reply is asked for again
  // soon, while a host that stalls for a while is outlasted (with both cores busy, replies
  // on a pseudo-terminal were seen to take 0.1 to 0.5 s now and then, against 0.1 ms usually).
  std::optional<Status> request(std::uint8_t id, const Bytes& packet);
  // Sends a packet that gets no reply (broadcast, SYNC_WRITE, ACTION).
  void send(const Bytes& packet);

  const BusCounters& counters() const { return counters_; }
  const BusOptions& options() const { return options_; }
  // How long try `attempt` (0: the first) of `packet` waits for its reply, and all of them.
  double timeoutFor(const Bytes& packet, int attempt) const;
  double silenceFor(const Bytes& packet) const;
  void setReturnDelay(double seconds) { options_.return_delay = seconds; }

 private:
  void write(const Bytes& packet);
  bool readSome(double seconds);  // appends to the parser; false on timeout
  void readAvailable();           // appends what has arrived already, without waiting
  std::optional<Status> awaitStatus(std::uint8_t id, std::size_t params, double seconds);
  void flushInput();

  BusOptions options_;
  boost::asio::io_context io_;
  boost::asio::serial_port port_;
  PacketParser parser_;
  Bytes scratch_;
  BusCounters counters_;
};

}  // namespace manip::ax12

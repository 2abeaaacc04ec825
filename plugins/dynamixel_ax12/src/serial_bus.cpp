#include "serial_bus.hpp"

#include <linux/serial.h>
#include <poll.h>
#include <sys/ioctl.h>
#include <termios.h>
#include <algorithm>
#include <boost/asio/read.hpp>
#include <boost/asio/write.hpp>
#include <chrono>
#include <cmath>

#include "manip/types.hpp"

namespace manip::ax12 {
namespace asio = boost::asio;
using Clock = std::chrono::steady_clock;

SerialBus::SerialBus(const BusOptions& options) : options_(options), port_(io_), scratch_(256) {
  boost::system::error_code error;
  port_.open(options.port, error);
  if (error)
    throw Error("dynamixel_ax12: cannot open serial port " + options.port + ": " + error.message());
  port_.set_option(asio::serial_port_base::baud_rate(options.baud), error);
  if (error)
    throw Error("dynamixel_ax12: " + options.port + " does not take " +
                std::to_string(options.baud) + " baud: " + error.message());
  port_.set_option(asio::serial_port_base::character_size(8));
  port_.set_option(asio::serial_port_base::parity(asio::serial_port_base::parity::none));
  port_.set_option(asio::serial_port_base::stop_bits(asio::serial_port_base::stop_bits::one));
  port_.set_option(
      asio::serial_port_base::flow_control(asio::serial_port_base::flow_control::none));
  // USB serial adapters buffer for up to 16 ms unless asked not to; ports without the
  // setting (a pseudo-terminal) simply keep their behaviour.
  serial_struct serial{};
  if (ioctl(port_.native_handle(), TIOCGSERIAL, &serial) == 0) {
    serial.flags |= ASYNC_LOW_LATENCY;
    ioctl(port_.native_handle(), TIOCSSERIAL, &serial);
  }
}

SerialBus::~SerialBus() {
  boost::system::error_code ignored;
  port_.close(ignored);
}

void SerialBus::write(const Bytes& packet) {
  boost::system::error_code error;
  asio::write(port_, asio::buffer(packet), error);
  if (error)
    throw Error("dynamixel_ax12: writing to " + options_.port + " failed: " + error.message());
}

bool SerialBus::readSome(double seconds) {
  bool done = false;
  std::size_t got = 0;
  port_.async_read_some(asio::buffer(scratch_),
                        [&](const boost::system::error_code& error, std::size_t n) {
                          done = true;
                          if (!error) got = n;
                        });
  io_.restart();
  io_.run_for(std::chrono::duration_cast<std::chrono::nanoseconds>(
      std::chrono::duration<double>(std::max(seconds, 0.0))));
  if (!done) {
    port_.cancel();
    io_.restart();
    io_.run();
  }
  if (got > 0) parser_.feed(scratch_.data(), got);
  return got > 0;
}

void SerialBus::readAvailable() {
  pollfd fd{port_.native_handle(), POLLIN, 0};
  if (::poll(&fd, 1, 0) != 1 || !(fd.revents & POLLIN)) return;
  boost::system::error_code error;
  const std::size_t n = port_.read_some(asio::buffer(scratch_), error);
  if (!error && n > 0) parser_.feed(scratch_.data(), n);
}

void SerialBus::flushInput() {
  tcflush(port_.native_handle(), TCIFLUSH);
  parser_.clear();
}

double SerialBus::timeoutFor(const Bytes& packet, int attempt) const {
  if (options_.timeout > 0) return options_.timeout;
  const double first =
      replyTimeout(packet, options_.baud, options_.return_delay, options_.host_latency);
  return std::ldexp(first, std::min(attempt, kMaxDoublings));
}

double SerialBus::silenceFor(const Bytes& packet) const {
  double total = 0.0;
  for (int attempt = 0; attempt <= options_.retries; ++attempt)
    total += timeoutFor(packet, attempt);
  return total;
}

void SerialBus::send(const Bytes& packet) {
  flushInput();
  write(packet);
  if (options_.echo) {  // read back our own bytes so they are not taken for a reply
    const auto deadline = Clock::now() + std::chrono::duration<double>(timeoutFor(packet, 0));
    Bytes echoed;
    while (echoed.size() < packet.size()) {
      // read_some blocks: wait for bytes no longer than the deadline (a circuit that does
      // not echo would otherwise hang here forever).
      const auto left =
          std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now());
      pollfd fd{port_.native_handle(), POLLIN, 0};
      if (left.count() <= 0 || ::poll(&fd, 1, static_cast<int>(left.count())) != 1) break;
      boost::system::error_code error;
      const std::size_t n =
          port_.read_some(asio::buffer(scratch_.data(), packet.size() - echoed.size()), error);
      echoed.insert(echoed.end(), scratch_.begin(), scratch_.begin() + static_cast<long>(n));
      if (error) break;
    }
    parser_.clear();
  }
}

std::optional<Status> SerialBus::request(std::uint8_t id, const Bytes& packet) {
  const std::size_t params = statusSize(packet) - 6;
  for (int attempt = 0; attempt <= options_.retries; ++attempt) {
    if (attempt > 0) ++counters_.retries;
    send(packet);
    if (auto status = awaitStatus(id, params, timeoutFor(packet, attempt))) return status;
  }
  return std::nullopt;
}

std::optional<Status> SerialBus::awaitStatus(std::uint8_t id, std::size_t params, double seconds) {
  const auto deadline = Clock::now() + std::chrono::duration<double>(seconds);
  const long checksums_before = parser_.bad_checksums;
  for (bool last_look = false;;) {
    while (auto status = parser_.next()) {
      if (status->id != id) {
        ++counters_.wrong_ids;
        continue;
      }
      // The servo saw a corrupted or unknown instruction: count it and send it again.
      if (status->error & (checksum_error | instruction_error)) {
        status->error& checksum_error ? ++counters_.servo_checksum_errors
                                      : ++counters_.servo_instruction_errors;
        return std::nullopt;
      }
      // A reply to an earlier request of this servo that a busy host delivered only now (a
      // ping's, taken for a model-number read, would be a false "wrong model").
      if (status->params.size() != params) {
        ++counters_.stale_replies;
        continue;
      }
      return status;
    }
    if (last_look) break;
    const double left = std::chrono::duration<double>(deadline - Clock::now()).count();
    if (left > 0 && readSome(left)) continue;
    // Past the deadline, a reply that has already arrived still counts: it may be the host,
    // not the servo, that was slow (descheduled between two looks at the port).
    last_look = true;
    readAvailable();
  }
  counters_.bad_checksums += parser_.bad_checksums - checksums_before;
  ++counters_.timeouts;
  return std::nullopt;
}

}  // namespace manip::ax12

#include "serial_bus.hpp"

#include <linux/serial.h>
#include <sys/ioctl.h>
#include <termios.h>
#include <boost/asio/read.hpp>
#include <boost/asio/write.hpp>
#include <chrono>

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

void SerialBus::flushInput() {
  tcflush(port_.native_handle(), TCIFLUSH);
  parser_.clear();
}

void SerialBus::send(const Bytes& packet) {
  flushInput();
  write(packet);
  if (options_.echo) {  // read back our own bytes so they are not taken for a reply
    const auto deadline = Clock::now() + std::chrono::duration<double>(options_.timeout);
    Bytes echoed;
    while (echoed.size() < packet.size() && Clock::now() < deadline) {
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
  for (int attempt = 0; attempt <= options_.retries; ++attempt) {
    if (attempt > 0) ++counters_.retries;
    send(packet);
    const auto deadline = Clock::now() + std::chrono::duration<double>(options_.timeout);
    const long checksums_before = parser_.bad_checksums;
    for (;;) {
      while (const auto status = parser_.next()) {
        if (status->id != id) {
          ++counters_.wrong_ids;
          continue;
        }
        // The servo saw a corrupted or unknown instruction: count it and send it again once.
        if (status->error & (checksum_error | instruction_error)) {
          status->error& checksum_error ? ++counters_.servo_checksum_errors
                                        : ++counters_.servo_instruction_errors;
          goto next_attempt;
        }
        return status;
      }
      const double left = std::chrono::duration<double>(deadline - Clock::now()).count();
      if (left <= 0 || !readSome(left)) break;
    }
    counters_.bad_checksums += parser_.bad_checksums - checksums_before;
    ++counters_.timeouts;
  next_attempt:;
  }
  return std::nullopt;
}

}  // namespace manip::ax12

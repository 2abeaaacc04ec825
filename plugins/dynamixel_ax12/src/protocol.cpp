#include "protocol.hpp"

namespace manip::ax12 {

std::uint8_t checksum(const Bytes& body) {
  unsigned sum = 0;
  for (std::uint8_t b : body) sum += b;
  return static_cast<std::uint8_t>(~sum & 0xFF);
}

namespace {
// (Built byte by byte: GCC 12 at -O3 misreads vector::insert of short vectors as overflows.)
Bytes frame(std::uint8_t id, std::uint8_t code, const Bytes& params) {
  Bytes packet;
  packet.reserve(params.size() + 6);
  packet.push_back(0xFF);
  packet.push_back(0xFF);
  packet.push_back(id);
  packet.push_back(static_cast<std::uint8_t>(params.size() + 2));
  packet.push_back(code);
  for (std::uint8_t b : params) packet.push_back(b);
  unsigned sum = 0;
  for (std::size_t i = 2; i < packet.size(); ++i) sum += packet[i];
  packet.push_back(static_cast<std::uint8_t>(~sum & 0xFF));
  return packet;
}
}  // namespace

Bytes instructionPacket(std::uint8_t id, std::uint8_t instruction, const Bytes& params) {
  return frame(id, instruction, params);
}
Bytes statusPacket(std::uint8_t id, std::uint8_t error, const Bytes& params) {
  return frame(id, error, params);
}

Bytes word(std::uint16_t value) {
  return {static_cast<std::uint8_t>(value & 0xFF), static_cast<std::uint8_t>(value >> 8)};
}

Bytes writePacket(std::uint8_t id, std::uint8_t address, const Bytes& data) {
  Bytes params{address};
  for (std::uint8_t b : data) params.push_back(b);
  return instructionPacket(id, write, params);
}

Bytes readPacket(std::uint8_t id, std::uint8_t address, std::uint8_t length) {
  return instructionPacket(id, read, {address, length});
}

Bytes syncWritePacket(std::uint8_t address, std::uint8_t length,
                      const std::vector<std::pair<std::uint8_t, Bytes>>& data) {
  Bytes params{address, length};
  for (const auto& [id, bytes] : data) {
    params.push_back(id);
    for (std::uint8_t b : bytes) params.push_back(b);
  }
  return instructionPacket(kBroadcast, sync_write, params);
}

std::string describeErrors(std::uint8_t error) {
  static const char* names[7] = {"input voltage", "angle limit", "overheating", "range",
                                 "checksum",      "overload",    "instruction"};
  std::string text;
  for (int bit = 0; bit < 7; ++bit)
    if (error & (1 << bit)) text += (text.empty() ? "" : ", ") + std::string(names[bit]);
  return text.empty() ? "none" : text;
}

std::size_t statusSize(const Bytes& instruction) {
  const bool is_read = instruction.size() == 8 && instruction[4] == read;
  return 6 + (is_read ? instruction[6] : 0);
}

double replyTimeout(const Bytes& instruction, unsigned baud, double return_delay,
                    double host_latency) {
  const double bits = 10.0 * static_cast<double>(instruction.size() + statusSize(instruction));
  return bits / baud + return_delay + host_latency;
}

void PacketParser::feed(const std::uint8_t* data, std::size_t size) {
  buffer_.insert(buffer_.end(), data, data + size);
}

std::optional<Status> PacketParser::next() {
  for (;;) {
    // Resynchronise: find FF FF followed by an ID that is not FF.
    std::size_t start = 0;
    while (start + 2 < buffer_.size() &&
           !(buffer_[start] == 0xFF && buffer_[start + 1] == 0xFF && buffer_[start + 2] != 0xFF))
      ++start;
    if (start + 2 >= buffer_.size()) {
      // Keep a possible beginning of a header.
      // Keep trailing FF bytes: they may be the start of the next header.
      std::size_t keep = 0;
      while (keep < 2 && keep < buffer_.size() && buffer_[buffer_.size() - 1 - keep] == 0xFF)
        ++keep;
      dropped_bytes += static_cast<long>(buffer_.size() - keep);
      buffer_.erase(buffer_.begin(), buffer_.end() - static_cast<long>(keep));
      return std::nullopt;
    }
    dropped_bytes += static_cast<long>(start);
    buffer_.erase(buffer_.begin(), buffer_.begin() + static_cast<long>(start));
    if (buffer_.size() < 4) return std::nullopt;
    const std::uint8_t length = buffer_[3];
    // An AX-12 status carries at most a 143-byte table read; anything longer is noise.
    if (length < 2 || length > 145) {
      ++bad_lengths;
      dropped_bytes += 2;
      buffer_.erase(buffer_.begin(), buffer_.begin() + 2);
      continue;
    }
    const std::size_t total = 4 + length;
    if (buffer_.size() < total) return std::nullopt;
    unsigned sum = 0;
    for (std::size_t i = 2; i + 1 < total; ++i) sum += buffer_[i];
    if (static_cast<std::uint8_t>(~sum & 0xFF) != buffer_[total - 1]) {
      ++bad_checksums;
      dropped_bytes += 2;
      buffer_.erase(buffer_.begin(), buffer_.begin() + 2);
      continue;
    }
    Status status{buffer_[2], buffer_[4], {}};
    for (std::size_t i = 5; i + 1 < total; ++i) status.params.push_back(buffer_[i]);
    buffer_.erase(buffer_.begin(), buffer_.begin() + static_cast<long>(total));
    return status;
  }
}

}  // namespace manip::ax12

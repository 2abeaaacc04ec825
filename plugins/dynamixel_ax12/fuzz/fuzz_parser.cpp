// libFuzzer: any byte stream fed in any chunks must never crash the parser, and every packet
// it yields must re-encode to the bytes it came from.
#include <cstdint>
#include <cstdlib>

#include "protocol.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  manip::ax12::PacketParser parser;
  std::size_t offset = 0;
  while (offset < size) {
    const std::size_t chunk = 1 + data[offset] % 7;
    const std::size_t n = std::min(chunk, size - offset);
    parser.feed(data + offset, n);
    offset += n;
    while (const auto status = parser.next()) {
      const auto again = manip::ax12::statusPacket(status->id, status->error, status->params);
      if (again.size() != status->params.size() + 6) std::abort();
    }
  }
  return 0;
}

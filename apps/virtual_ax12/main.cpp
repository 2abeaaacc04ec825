// virtual-ax12 [--die-after N] [--stop-answering-after N] [SPEED_SCALE]: three virtual AX-12
// servos (IDs 1, 2, 3) on a pseudo-terminal. Prints the port to put in
// config/handeye_dynamixel.yaml, then serves until interrupted. The options inject the faults
// of a bus that goes away during a motion: after N instruction packets the port is closed
// (an unplugged adapter), or stays open but no servo answers any more.
#include <csignal>
#include <cstdlib>
#include <iostream>
#include <string>
#include <thread>

#include "virtual_ax12.hpp"

namespace {
volatile std::sig_atomic_t stop = 0;
}

int main(int argc, char** argv) {
  double speed_scale = 1.0;
  int die_after = 0, silent_after = 0;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    const bool counted = arg == "--die-after" || arg == "--stop-answering-after";
    if (counted && i + 1 < argc) {
      char* end = nullptr;
      const long n = std::strtol(argv[++i], &end, 10);
      if (*end != '\0' || n < 1) {
        std::cerr << "virtual-ax12: " << arg << " needs a packet count of at least 1\n";
        return 2;
      }
      (arg == "--die-after" ? die_after : silent_after) = static_cast<int>(n);
    } else if (!counted && !arg.starts_with("-") && std::atof(arg.c_str()) > 0) {
      speed_scale = std::atof(arg.c_str());
    } else {
      std::cerr << "usage: virtual-ax12 [--die-after N] [--stop-answering-after N] "
                   "[SPEED_SCALE]\n";
      return 2;
    }
  }
  try {
    manip::test::VirtualAx12Bus bus({1, 2, 3}, speed_scale);
    bus.dieAfter(die_after);
    bus.stopAnsweringAfter(silent_after);
    std::signal(SIGINT, [](int) { stop = 1; });
    std::signal(SIGTERM, [](int) { stop = 1; });
    std::cout << bus.port() << std::endl;
    while (!stop) std::this_thread::sleep_for(std::chrono::milliseconds(50));
    return 0;
  } catch (const std::exception& e) {  // a pseudo-terminal the system refuses, say
    std::cerr << "virtual-ax12: " << e.what() << "\n";
    return 2;
  }
}

// virtual-ax12 [SPEED_SCALE]: three virtual AX-12 servos (IDs 1, 2, 3) on a pseudo-terminal.
// Prints the port to put in config/handeye_dynamixel.yaml, then serves until interrupted.
#include <csignal>
#include <cstdlib>
#include <iostream>
#include <thread>

#include "virtual_ax12.hpp"

namespace {
volatile std::sig_atomic_t stop = 0;
}

int main(int argc, char** argv) {
  const double speed_scale = argc > 1 ? std::atof(argv[1]) : 1.0;
  manip::test::VirtualAx12Bus bus({1, 2, 3}, speed_scale > 0 ? speed_scale : 1.0);
  std::signal(SIGINT, [](int) { stop = 1; });
  std::signal(SIGTERM, [](int) { stop = 1; });
  std::cout << bus.port() << std::endl;
  while (!stop) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  return 0;
}

// `manip-vision COMMAND ...`: the image commands, run by `manip COMMAND ...` as well.
#include <iostream>
#include <new>
#include <string>
#include <vector>

#include "manip/types.hpp"
#include "tools.hpp"

int main(int argc, char** argv) {
  const char* usage =
      "usage: manip read-board IMAGE|FOLDER... --calibration FILE [--json] [--annotate DIR]\n"
      "       manip calibrate-camera ... (see manip calibrate-camera --help)\n";
  if (argc < 2) {
    std::cerr << usage;
    return 2;
  }
  const std::string command = argv[1];
  const std::vector<std::string> args(argv + 2, argv + argc);
  try {
    if (command == "read-board") return manip::vision_tools::readBoard(args);
    if (command == "calibrate-camera") return manip::vision_tools::calibrateCamera(args);
    if (command == "--help" || command == "-h") {
      std::cout << usage;
      return 0;
    }
    std::cerr << "manip-vision: unknown command '" << command << "'\n" << usage;
    return 2;
  } catch (const std::bad_alloc&) {
    std::cerr << "error: out of memory\n";
    return 3;
  } catch (const manip::Error& e) {
    std::cerr << "manip " << command << ": " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "internal error in manip " << command << ": " << e.what()
              << " (please report it, with the command)\n";
    return 3;
  }
}

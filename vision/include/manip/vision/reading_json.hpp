// A board reading as one line of JSON, the form `manip read-board --json` prints and the game's
// recording keeps (docs/formats.md#manip-read-board): image, ok, board (9 of "", "blue",
// "green", "unknown"), pieces (colour, position [x, y] m, square or -1), confidence, failure,
// notes.
#pragma once

#include <string>

#include "manip/vision/board_reader.hpp"

namespace manip::vision {

std::string readingJson(const std::string& image, const BoardReading& reading);

}  // namespace manip::vision

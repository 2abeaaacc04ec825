#include "manip/vision/reading_json.hpp"

#include <nlohmann/json.hpp>

namespace manip::vision {

std::string readingJson(const std::string& image, const BoardReading& reading) {
  nlohmann::json board = nlohmann::json::array(), pieces = nlohmann::json::array();
  for (PieceColour square : reading.squares)
    board.push_back(square == PieceColour::none ? "" : toString(square));
  for (const PieceReading& piece : reading.pieces)
    pieces.push_back({{"colour", toString(piece.colour)},
                      {"position", {piece.position.x(), piece.position.y()}},
                      {"square", piece.square}});
  const nlohmann::json out = {{"image", image},
                              {"ok", reading.ok},
                              {"board", board},
                              {"pieces", pieces},
                              {"confidence", reading.confidence},
                              {"failure", reading.failure},
                              {"notes", reading.notes}};
  return out.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

}  // namespace manip::vision

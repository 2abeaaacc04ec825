// The pieces not yet played: laid out on the table at the start, and the candidates for a
// square among them.
#include <algorithm>
#include <cmath>

#include "match.hpp"

namespace tictactoe {

// Laid out: every piece of the game within reach at the start, in two rows between the board
// and the +y axis (the seed found the Grasper "would rarely find a path" among them). The rows
// keep clear of the arm's rest pose along +x (at least 14 deg off it) and of the sweep's start
// pose along +y (at most 76 deg), so neither starts in collision; pieces beyond +y were carried
// to the board only rarely (a carry half-way around the base).
void Match::layOutPieces(Colour first) {
  struct Spot {
    double radius, degrees;
  };
  // First player's five, then the other's four: each colour has pieces in both rows and near
  // the board.
  static constexpr Spot kSpots[9] = {{0.25, 16}, {0.36, 29}, {0.25, 56}, {0.36, 59}, {0.36, 74},
                                     {0.36, 14}, {0.25, 36}, {0.36, 44}, {0.25, 76}};
  for (int k = 0; k < 9; ++k) {
    const Colour colour = k < 5 ? first : other(first);
    const double angle = kSpots[k].degrees * M_PI / 180.0;
    scene_.objects.push_back(makePiece(layout_, nextPieceName(colour),
                                       kSpots[k].radius * std::cos(angle),
                                       kSpots[k].radius * std::sin(angle)));
    ++pieces_made_;
  }
}

// Pieces of `colour` not yet on the board, the nearest to `square` first.
std::vector<std::string> Match::candidatesFor(Colour colour, int square) const {
  std::vector<std::pair<double, std::string>> found;
  const Board board = tictactoe::parseBoard(layout_, [&] {
    std::vector<manip::ObjectState> seen;
    for (const auto& o : scene_.objects) seen.push_back({o.spec.name, o.spec.pose});
    return seen;
  }());
  for (const auto& o : scene_.objects) {
    if (colourOf(o.spec.name) != colour) continue;
    bool on_board = false;
    for (int i = 0; i < 9; ++i)
      on_board |= board[i] != Colour::none &&
                  std::hypot(o.spec.pose.x - layout_.x[i], o.spec.pose.y - layout_.y[i]) <=
                      layout_.square_tolerance;
    if (!on_board)
      found.emplace_back(
          std::hypot(o.spec.pose.x - layout_.x[square], o.spec.pose.y - layout_.y[square]),
          o.spec.name);
  }
  std::sort(found.begin(), found.end());
  std::vector<std::string> names;
  for (auto& [distance, name] : found) names.push_back(name);
  return names;
}

}  // namespace tictactoe

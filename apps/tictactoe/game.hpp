// Tic-tac-toe for the Hand/Eye robot: the rules, the players, and reading the board from where
// the pieces are. The robot plays both colours; the players only choose squares.
#pragma once

#include <array>
#include <functional>
#include <iosfwd>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "manip/actuator.hpp"

namespace tictactoe {

enum class Colour { none, blue, green };
const char* toString(Colour colour);
Colour other(Colour colour);

using Board = std::array<Colour, 9>;

// The winner, if a line of three is complete.
Colour winner(const Board& board);
bool full(const Board& board);
std::vector<int> emptySquares(const Board& board);

// Where things are on the table (the Hand/Eye data sheet: docs/architecture.md), metres.
struct Layout {
  std::array<double, 9> x = {0.336, 0.280, 0.230, 0.280, 0.230, 0.175, 0.230, 0.175, 0.124};
  std::array<double, 9> y = {-0.230, -0.280, -0.336, -0.175, -0.230,
                             -0.280, -0.125, -0.175, -0.230};
  double spawn_x = 0.200, spawn_y = 0.200;
  double piece_radius = 0.0185, piece_height = 0.030;
  double square_tolerance = 0.025;  // how far from a square's centre a piece still counts as on it

  static Layout load(const std::string& file);  // throws manip::ConfigError
};

// Which square each observed piece is on. Piece names start with their colour ("blue3").
Board parseBoard(const Layout& layout, const std::vector<manip::ObjectState>& pieces);
Colour colourOf(const std::string& piece);

// A player chooses an empty square for `colour`.
using Player = std::function<int(const Board& board, Colour colour)>;
Player randomPlayer(std::mt19937& rng);   // the seed's: any empty square
Player perfectPlayer(std::mt19937& rng);  // minimax; among equal moves, any
Player humanPlayer(std::istream& in, std::ostream& out);
// The best score for `colour` to move: +1 win, 0 draw, -1 loss.
int minimax(Board& board, Colour to_move, Colour me);

}  // namespace tictactoe

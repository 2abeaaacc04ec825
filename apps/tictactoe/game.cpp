#include "game.hpp"

#include <iostream>
#include <limits>

#include "manip/config.hpp"
#include "manip/plugin_params.hpp"

namespace tictactoe {

const char* toString(Colour colour) {
  switch (colour) {
    case Colour::blue:
      return "blue";
    case Colour::green:
      return "green";
    case Colour::none:
      break;
  }
  return "none";
}

Colour other(Colour colour) { return colour == Colour::blue ? Colour::green : Colour::blue; }

Colour winner(const Board& b) {
  static constexpr int lines[8][3] = {{0, 1, 2}, {3, 4, 5}, {6, 7, 8}, {0, 3, 6},
                                      {1, 4, 7}, {2, 5, 8}, {0, 4, 8}, {2, 4, 6}};
  for (const auto& line : lines)
    if (b[line[0]] != Colour::none && b[line[0]] == b[line[1]] && b[line[1]] == b[line[2]])
      return b[line[0]];
  return Colour::none;
}

bool full(const Board& board) {
  for (Colour c : board)
    if (c == Colour::none) return false;
  return true;
}

std::vector<int> emptySquares(const Board& board) {
  std::vector<int> empty;
  for (int i = 0; i < 9; ++i)
    if (board[i] == Colour::none) empty.push_back(i);
  return empty;
}

Colour colourOf(const std::string& piece) {
  if (piece.rfind("blue", 0) == 0) return Colour::blue;
  if (piece.rfind("green", 0) == 0) return Colour::green;
  return Colour::none;
}

Board parseBoard(const Layout& layout, const std::vector<manip::ObjectState>& pieces) {
  Board board{};
  board.fill(Colour::none);
  for (const auto& piece : pieces) {
    for (int i = 0; i < 9; ++i)
      if (std::hypot(piece.pose.x - layout.x[i], piece.pose.y - layout.y[i]) <=
          layout.square_tolerance)
        board[i] = colourOf(piece.name);
  }
  return board;
}

Layout Layout::load(const std::string& file) {
  const YAML::Node root = manip::loadYamlFile(file);
  manip::PluginParams params(root, file, "tic-tac-toe layout");
  Layout layout;
  const auto xs = params.numbers("square_x", {layout.x.begin(), layout.x.end()});
  const auto ys = params.numbers("square_y", {layout.y.begin(), layout.y.end()});
  if (xs.size() != 9) params.fail("square_x", "'square_x' needs 9 numbers");
  if (ys.size() != 9) params.fail("square_y", "'square_y' needs 9 numbers");
  std::copy(xs.begin(), xs.end(), layout.x.begin());
  std::copy(ys.begin(), ys.end(), layout.y.begin());
  const auto spawn = params.numbers("spawn", {layout.spawn_x, layout.spawn_y});
  if (spawn.size() != 2) params.fail("spawn", "'spawn' needs [x, y]");
  layout.spawn_x = spawn[0];
  layout.spawn_y = spawn[1];
  layout.piece_radius = params.number("piece_radius", layout.piece_radius);
  layout.piece_height = params.number("piece_height", layout.piece_height);
  layout.square_tolerance = params.number("square_tolerance", layout.square_tolerance);
  if (layout.piece_radius <= 0 || layout.piece_height <= 0)
    params.fail("piece_radius", "piece sizes must be positive");
  params.rejectUnknown();
  return layout;
}

namespace {

// Negamax over all 3^9 boards, memoised: the score for the player to move.
int negamax(Board& board, Colour to_move, std::array<signed char, 19683 * 2>& memo) {
  int key = 0;
  for (Colour c : board) key = key * 3 + static_cast<int>(c);
  signed char& known = memo[static_cast<size_t>(key * 2 + (to_move == Colour::blue ? 0 : 1))];
  if (known != 2) return known;
  const Colour won = winner(board);
  int best;
  if (won != Colour::none) {
    best = won == to_move ? 1 : -1;
  } else if (full(board)) {
    best = 0;
  } else {
    best = -2;
    for (int square : emptySquares(board)) {
      board[square] = to_move;
      best = std::max(best, -negamax(board, other(to_move), memo));
      board[square] = Colour::none;
    }
  }
  known = static_cast<signed char>(best);
  return best;
}

}  // namespace

int minimax(Board& board, Colour to_move, Colour me) {
  static thread_local std::array<signed char, 19683 * 2> memo = [] {
    std::array<signed char, 19683 * 2> m;
    m.fill(2);  // not yet known
    return m;
  }();
  const int score = negamax(board, to_move, memo);
  return to_move == me ? score : -score;
}

Player randomPlayer(std::mt19937& rng) {
  return [&rng](const Board& board, Colour) {
    const auto empty = emptySquares(board);
    return empty[std::uniform_int_distribution<size_t>(0, empty.size() - 1)(rng)];
  };
}

Player perfectPlayer(std::mt19937& rng) {
  return [&rng](const Board& board, Colour colour) {
    std::vector<int> best_squares;
    int best = -2;
    Board scratch = board;
    for (int square : emptySquares(board)) {
      scratch[square] = colour;
      const int score = minimax(scratch, other(colour), colour);
      scratch[square] = Colour::none;
      if (score > best) best_squares.clear();
      if (score >= best) {
        best = score;
        best_squares.push_back(square);
      }
    }
    return best_squares[std::uniform_int_distribution<size_t>(0, best_squares.size() - 1)(rng)];
  };
}

Player humanPlayer(std::istream& in, std::ostream& out) {
  return [&in, &out](const Board& board, Colour colour) {
    for (;;) {
      out << "Your move (" << toString(colour) << "): which square, 0-8? " << std::flush;
      int square = -1;
      if (!(in >> square)) {
        if (in.eof()) throw std::runtime_error("no more input: the human player left");
        in.clear();
        in.ignore(std::numeric_limits<std::streamsize>::max(), '\n');
        out << "Please type a number from 0 to 8.\n";
        continue;
      }
      if (square < 0 || square > 8)
        out << "Square " << square << " is not on the board (0-8).\n";
      else if (board[square] != Colour::none)
        out << "Square " << square << " is taken.\n";
      else
        return square;
    }
  };
}

}  // namespace tictactoe

// One session of games: the seed's state machine, driving the Grasper.
#pragma once

#include <functional>
#include <map>
#include <optional>
#include <ostream>
#include <random>

#include "board_source.hpp"
#include "game.hpp"
#include "manip/grasper.hpp"
#include "replay.hpp"

namespace tictactoe {

enum class Supply { spawn, laid_out };

struct MatchOptions {
  Supply supply = Supply::spawn;
  std::string first = "blue";  // blue | green | ask
  unsigned seed = 1;
  double move_time_limit = 30.0;  // s, for planning each move (the Grasper's request budget)
  int supply_pieces_tried = 2;    // laid out: pieces tried for a square, in the order taken
  int max_shifts = 2;  // a walled-in square filled by a chain of up to this many same-colour pushes
  BoardSource* board = nullptr;  // where the board is read from; null: the world (worldBoard)
  // Every request that succeeded without a re-plan re-checked independently (recheckWorld), its
  // problems in the report.
  bool recheck = false;
  // The Grasper's options for every move; unset: those of the robot's config.
  std::optional<manip::GrasperOptions> grasper;
  // Called after each move is run, with the table before it, the request and the result.
  std::function<void(const manip::Scene&, const manip::Request&, const manip::GraspResult&)>
      on_move;
};

struct MoveRecord {
  Colour colour = Colour::none;
  int square = -1;
  bool ok = false;
  std::string error;             // error kind when not ok
  double planning_time = 0.0;    // s
  double placement_error = 0.0;  // m, where the piece ended from the square's centre
  int relocations = 0;  // pieces pushed out of the way (and back), or set down, for this move
};

struct GameReport {
  bool completed = false;  // played to a win or a draw and swept
  Colour winner = Colour::none;
  Board board{};  // as parsed before the sweep
  std::vector<MoveRecord> moves;
  std::string failure;     // why an uncompleted game stopped
  bool arm_fault = false;  // the actuator stopped with a fault: no further game can be played
  bool board_cleared = false;
  int squares_refused = 0;     // squares the robot could not reach when a player chose them
  bool stuck = false;          // no empty square could be reached: the board was swept early
  int requests_rechecked = 0;  // with MatchOptions::recheck
  // What the re-check found ("blue1 to square 2, blue1 deliver: c-bracket rule broken: ...").
  std::vector<std::string> recheck_problems;
};

// The empty world a move is re-checked in (manip::check::recheckResult, independent of the
// planners): the plane checker with no padding and no objects, whatever the robot plans with
// (a path that touches nothing passes). Loaded once a game, not per request.
std::unique_ptr<manip::CollisionWorld> recheckWorld(const manip::Robot& robot);

// A movable game piece named `name`, standing at (x, y).
manip::SceneObject makePiece(const Layout& layout, const std::string& name, double x, double y);

class Match {
 public:
  Match(manip::Robot& robot, Layout layout, Player blue, Player green, MatchOptions options,
        std::ostream& say, std::ostream& progress, manip::Replay* replay);
  GameReport play(std::istream& in);

 private:
  enum class State {
    who_goes_first,
    read_board,
    parse_board,
    choose_square,
    put_down_next_piece,
    find_pieces,
    move_piece,
    sweep,
    done
  };

  // The states, one a method, each returning the next (the seed's state machine).
  State whoGoesFirst(std::istream& in);
  State parseBoard(GameReport& report);
  State chooseSquare(GameReport& report);
  State putDownNextPiece();
  State movePiece(GameReport& report);
  State sweep(GameReport& report);

  void announce(const std::string& message);
  // The board as the board source sees it. While squares are unknown (the camera cannot see
  // them), the arm goes to its rest state, then stretched away from the board, and the board is
  // read again each time; a square still unknown makes the read fail (unknown_square), so the
  // game never acts on it.
  BoardRead readBoard(manip::Scene& scene, const manip::GraspResult* last);
  manip::JointVector clearViewState() const;
  // Moves the arm to `state` (a rest request) and takes where it went into `scene`.
  bool moveArmTo(manip::Scene& scene, const manip::JointVector& state, manip::GraspResult& result);
  // Says why the game stops after the failed `result` (report.failure already set).
  void stopFor(GameReport& report, const manip::GraspResult& result, const std::string& apology);
  // The request that moves `object` to `square`, checking only: feasibility and the move make
  // the same request, so a square found reachable is planned the same way when it is played.
  // `part` tells a move's requests apart (their seeds): 0 a piece to its square; with shifts,
  // 1, 3, 5... the neighbours pushed on, in turn, and 2 the new piece where the last stood.
  manip::Request moveRequest(const std::string& object, int square, unsigned part = 0) const;
  std::string nextPieceName(Colour colour) const;
  bool feasible(Colour colour, int square);
  // Pieces of `colour` on `table` on squares next to `square`, the nearest first: (square,
  // piece).
  std::vector<std::pair<int, std::string>> sameColourNeighbours(const manip::Scene& table,
                                                                Colour colour, int square) const;
  struct Shift;
  // Fills `square` on `table` by exactly `pushes` more pushes after those in shifts_ (which it
  // appends to): a neighbour of `colour` into the square, then, while pushes are left, a
  // neighbour of its own into the square it left; the last square left gets one of `pieces`.
  // True with shifts_, piece_ and planned_ set.
  bool fillByShifts(const manip::Scene& table, Colour colour, int square,
                    const std::vector<std::string>& pieces, int pushes);
  // The plan of `neighbour` pushed into `square` on `table` after the pushes in shifts_, planned
  // once per square chosen (shift_plans_).
  const manip::GraspResult& shiftPlan(const manip::Scene& table, const std::string& neighbour,
                                      int square, unsigned part);
  // moveRequest's part of the k-th push of a chain (k from 0).
  static unsigned shiftPart(size_t k) { return static_cast<unsigned>(1 + 2 * k); }
  // A request of the move as feasibility planned it, and the table it was planned on.
  struct Planned {
    manip::Scene table;
    manip::GraspResult result;
  };
  // Keeps `planned` (for `request`) as the plan for the table as it is when it still holds
  // there (Grasper::revalidate); true when it does or the table is the one it was made on.
  bool keptOnTableAsSeen(Planned& planned, const manip::Request& request);
  // After the shifts, when the new piece's plan does not hold on the table as it is, plans it
  // again: the chosen piece and, laid out, up to supply_pieces_tried others. The plan that
  // works, or else the last failure, becomes the move's plan on the table as it is.
  void replanAfterShift(MoveRecord& move);
  // Runs the pushes of shifts_ in turn, then has the new piece's plan ready for the square the
  // last one left (replanAfterShift, or extendChain when that finds none). False, with the
  // report filled, when a push fails.
  bool runShifts(MoveRecord& move, GameReport& report);
  // When the new piece has no plan to the square the last push left (replanAfterShift), fills
  // that square by a further chain of pushes, as many as max_shifts leaves (fillByShifts on the
  // table as it is, appending to shifts_). True with the chain and the new piece's plan set;
  // false with planned_ as it was.
  bool extendChain(MoveRecord& move);
  // The pieces tried for the square a chain leaves: the new piece, and laid out, up to
  // supply_pieces_tried others.
  std::vector<std::string> newPieces(int square) const;
  // Runs one request of the move (see moveRequest), executing `planned` when the table is still
  // the one it was planned on and planning again otherwise; updates the scene from what is
  // seen. False, with the report filled, when the game must stop.
  bool runMove(const std::string& piece, int square, unsigned part, const Planned& planned,
               MoveRecord& move, GameReport& report);
  void layOutPieces(Colour first);
  // Pieces of `colour` in the laid-out supply, in the order they are tried for `square`.
  std::vector<std::string> candidatesFor(Colour colour, int square) const;

  manip::Robot& robot_;
  manip::Grasper grasper_;
  manip::Grasper sweeper_;  // the grasper_'s options, with the sweep's own search budget
  Layout layout_;
  Player blue_, green_;
  MatchOptions options_;
  std::ostream& say_;
  std::ostream& progress_;
  manip::Replay* replay_;
  manip::Scene scene_;
  std::unique_ptr<BoardSource> own_board_;  // when the options name none
  BoardSource* board_;
  std::unique_ptr<manip::CollisionWorld> recheck_world_;  // with options_.recheck
  int pieces_made_ = 0;
  unsigned move_number_ = 0;  // moves tried this game: each plans with its own seed
  // This game's state between the states.
  Colour turn_ = Colour::blue;
  int square_ = -1;
  std::string piece_;
  // A square filled from a neighbour: `piece` pushed from square `from` into square `into`.
  struct Shift {
    std::string piece;
    int from = -1, into = -1;
    Planned in;  // the neighbour into the square
  };
  // The chosen square filled by pushes: the first into it, each next into the square the one
  // before left; piece_ goes where the last stood.
  std::vector<Shift> shifts_;
  std::map<std::string, manip::GraspResult> shift_plans_;  // by the chain of pushes they end
  Planned planned_;                // piece_ to its square (or, with shifts, to shifts_.back().from)
  double feasibility_time_ = 0.0;  // s, planning spent choosing the square of the coming move
};

}  // namespace tictactoe

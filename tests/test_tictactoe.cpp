// The tic-tac-toe app: rules, board parsing, minimax, and seeded games in the simulator.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <memory>
#include <sstream>
#include <thread>

#include "match.hpp"
#include "result_check.hpp"
#include "test_support.hpp"
#include "workers.hpp"

namespace tictactoe {
namespace {

// Each worker builds a whole robot: more than the games or the cores only queue (the issue's
// --jobs 500 took the machine's load past 50).
TEST(Workers, JobsAreCutToTheGamesAndTheCores) {
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  std::ostringstream notes;
  EXPECT_EQ(workerCount(500, 2, notes), std::min(2, cores));
  EXPECT_THAT(notes.str(), ::testing::HasSubstr("--jobs 500 cut to"));
  std::ostringstream quiet;
  EXPECT_EQ(workerCount(1, 5, quiet), 1);
  EXPECT_EQ(workerCount(cores, 1000, quiet), cores);
  EXPECT_TRUE(quiet.str().empty());
  EXPECT_THROW(workerCount(0, 5, quiet), manip::Error);
}

Board board(const std::string& cells) {  // "bg.b..g.." : blue, green, empty
  Board b{};
  for (int i = 0; i < 9; ++i)
    b[i] = cells[i] == 'b' ? Colour::blue : cells[i] == 'g' ? Colour::green : Colour::none;
  return b;
}

TEST(TicTacToe, WinsAndDraws) {
  EXPECT_EQ(winner(board("bbb......")), Colour::blue);
  EXPECT_EQ(winner(board("g..g..g..")), Colour::green);
  EXPECT_EQ(winner(board("b...b...b")), Colour::blue);
  EXPECT_EQ(winner(board("..g.g.g..")), Colour::green);
  EXPECT_EQ(winner(board("bb.gg....")), Colour::none);
  const Board draw = board("bgbbgggbb");
  EXPECT_EQ(winner(draw), Colour::none);
  EXPECT_TRUE(full(draw));
  EXPECT_EQ(emptySquares(board("b.g......")).size(), 7u);
}

TEST(TicTacToe, ParsesTheBoardFromPiecePoses) {
  const Layout layout;
  std::vector<manip::ObjectState> seen;
  for (int i = 0; i < 9; ++i)
    seen.push_back(
        {(i % 2 ? "green" : "blue") + std::to_string(i), {layout.x[i], layout.y[i], 0.3}});
  const Board all = parseBoard(layout, seen);
  for (int i = 0; i < 9; ++i) EXPECT_EQ(all[i], i % 2 ? Colour::green : Colour::blue) << i;
  // Near the edge of the tolerance still counts; beyond it, and off the board, does not.
  const Board near = parseBoard(layout, {{"blue1", {layout.x[4] + 0.024, layout.y[4], 0}}});
  EXPECT_EQ(near[4], Colour::blue);
  const Board beyond = parseBoard(
      layout, {{"blue1", {layout.x[4] + 0.030, layout.y[4], 0}}, {"green2", {0.2, 0.2, 0}}});
  EXPECT_EQ(emptySquares(beyond).size(), 9u);
}

TEST(TicTacToe, MinimaxScoresPositions) {
  Board b = board("bb.gg....");
  EXPECT_EQ(minimax(b, Colour::blue, Colour::blue), 1);    // blue to move wins at square 2
  EXPECT_EQ(minimax(b, Colour::green, Colour::blue), -1);  // green to move wins at square 5
  Board empty = board(".........");
  EXPECT_EQ(minimax(empty, Colour::blue, Colour::blue), 0);  // perfect play draws
}

TEST(TicTacToe, PerfectPlayerNeverLoses) {
  std::mt19937 rng(11);
  Player perfect = perfectPlayer(rng), random = randomPlayer(rng);
  int losses = 0, games = 0;
  for (int g = 0; g < 300; ++g) {
    for (Colour perfect_colour : {Colour::blue, Colour::green}) {
      Board b{};
      b.fill(Colour::none);
      Colour turn = g % 2 ? Colour::blue : Colour::green;
      while (winner(b) == Colour::none && !full(b)) {
        b[(turn == perfect_colour ? perfect : random)(b, turn)] = turn;
        turn = other(turn);
      }
      losses += winner(b) == other(perfect_colour);
      ++games;
    }
  }
  EXPECT_EQ(losses, 0) << "of " << games << " games";
}

TEST(TicTacToe, HumanPlayerReadsASquareAndRejectsBadOnes) {
  std::istringstream in("x\n12\n0\n4\n");
  std::ostringstream out;
  Player human = humanPlayer(in, out);
  EXPECT_EQ(human(board("b........"), Colour::green), 4);
  EXPECT_NE(out.str().find("Please type a number"), std::string::npos);
  EXPECT_NE(out.str().find("Square 12 is not on the board"), std::string::npos);
  EXPECT_NE(out.str().find("Square 0 is taken"), std::string::npos);
}

struct SimulatedGame : ::testing::Test {
  std::unique_ptr<manip::Robot> robot =
      manip::Robot::load((manip::test::sourceDir() / "config/handeye_sim.yaml").string());
  std::mt19937 rng{1};  // as `tictactoe --seed 1` seeds its players
  std::ostringstream said, progress;
  std::istringstream no_input;
  int moves_rechecked = 0;

  // Random players unless `blue` and `green` are given.
  // The robot config's Grasper options without its last resorts: setting the piece down on
  // the way and taking it again (relocation.max_staging_spots 0), and nudging the pieces
  // nearest the base (max_nudges 0). For the games that show the chains of pushes, which
  // either can make unneeded.
  manip::GrasperOptions withoutSetDownsOrNudges() const {
    manip::GrasperOptions options = manip::GrasperOptions::fromConfig(robot->config());
    options.relocation.max_staging_spots = 0;
    options.relocation.max_nudges = 0;
    return options;
  }
  std::optional<manip::GrasperOptions> grasper;  // unset: the config's

  GameReport play(Supply supply, unsigned seed, double move_time_limit = 30.0,
                  BoardSource* board = nullptr, Player blue = {}, Player green = {}) {
    MatchOptions options;
    options.supply = supply;
    options.seed = seed;
    options.move_time_limit = move_time_limit;
    // Every move's phases, relocations included, re-checked by the exact push rule and a fine
    // collision check among the objects where they were at that moment (a move re-planned
    // after a slip started from a table the test does not know).
    options.on_move = [this](const manip::Scene& before, const manip::Request& request,
                             const manip::GraspResult& result) {
      if (result.replans > 0) return;
      ++moves_rechecked;
      manip::test::recheckResult(*robot, before, request, result);
    };
    options.board = board;
    options.grasper = grasper;
    Match match(*robot, Layout{}, blue ? blue : randomPlayer(rng),
                green ? green : randomPlayer(rng), options, said, progress, nullptr);
    return match.play(no_input);
  }
};

TEST_F(SimulatedGame, SeededSpawnGameEndsWithEveryPieceOnItsSquare) {
  const GameReport report = play(Supply::spawn, 1);
  ASSERT_TRUE(report.completed) << report.failure << "\n" << progress.str();
  EXPECT_TRUE(report.board_cleared) << "the sweep left pieces on the board";
  ASSERT_GE(report.moves.size(), 5u);
  // Every move's piece ended on its square (within 10 mm), and the board the game read before
  // the sweep holds exactly the pieces played.
  for (const auto& move : report.moves) {
    EXPECT_TRUE(move.ok);
    EXPECT_LT(move.placement_error, 0.010);
    EXPECT_EQ(report.board[move.square], move.colour) << "square " << move.square;
  }
  EXPECT_EQ(9 - emptySquares(report.board).size(), report.moves.size());
  EXPECT_GE(moves_rechecked, 1) << "no move was re-checked";
  EXPECT_NE(said.str().find("Next move."), std::string::npos);
  EXPECT_TRUE(said.str().find(" wins.") != std::string::npos ||
              said.str().find("It's a draw.") != std::string::npos);
  EXPECT_NE(said.str().find("Sweeping the board."), std::string::npos);
}

// A player that plays `squares` in order, skipping those taken; when they run out, the first
// empty square.
Player scripted(std::vector<int> squares) {
  auto next = std::make_shared<size_t>(0);
  return [squares, next](const Board& board, Colour) {
    while (*next < squares.size()) {
      const int square = squares[(*next)++];
      if (board[square] == Colour::none) return square;
    }
    const std::vector<int> empty = emptySquares(board);
    return empty.empty() ? 0 : empty.front();
  };
}

// The game's last move goes to square 2, the far corner, with every other square taken: with
// set-downs off, no push reaches it, not even with a neighbour pushed aside
// (config/scenes/last_corner.yaml shows why). The centre piece has the mover's colour, so it is
// pushed into square 2 and the new piece put in the centre: the board is the one the player
// chose.
TEST_F(SimulatedGame, AWalledInCornerIsFilledFromANeighbourOfTheSameColour) {
  grasper = withoutSetDownsOrNudges();
  const GameReport report =
      play(Supply::spawn, 1, 30.0, nullptr, scripted({4, 1, 3, 8, 2}), scripted({0, 5, 6, 7}));
  ASSERT_TRUE(report.completed) << report.failure << "\n" << progress.str();
  EXPECT_EQ(report.squares_refused, 0) << progress.str();
  ASSERT_EQ(report.moves.size(), 9u);
  for (const auto& move : report.moves) {
    EXPECT_TRUE(move.ok);
    EXPECT_LT(move.placement_error, 0.010) << "square " << move.square;
    EXPECT_EQ(report.board[move.square], move.colour) << "square " << move.square;
  }
  EXPECT_EQ(report.moves.back().square, 2);
  EXPECT_EQ(report.board[2], Colour::blue);
  EXPECT_EQ(report.board[4], Colour::blue);
  EXPECT_THAT(said.str(), ::testing::HasSubstr("from square 4 into square 2"));
  // The new piece's move, planned before the shift, is checked against the table as seen
  // after it (here it does not hold: a piece it pushes aside stands where the camera-free
  // world put it back, a little off; it is planned again), and re-checked like every move.
  EXPECT_THAT(progress.str(),
              ::testing::HasSubstr("the plan for blue8 does not hold on the table as seen"));
  EXPECT_GE(moves_rechecked, 10);  // the shift's two requests, each re-checked
}

// Game 17 of a 1000-game run (`tictactoe --games 1 --seed 16011`), read from the camera: green's
// fourth piece goes to square 2, the far corner, with squares 1, 4 and 5 taken. It is set down
// beside the board and taken again from another side, and green wins on the diagonal. Without
// the set-down, square 2 is refused, and the game stops with it the last square left, as game
// 17 did before.
TEST_F(SimulatedGame, AWalledInCornerIsReachedBySettingThePieceDownOnTheWay) {
  std::unique_ptr<BoardSource> camera = cameraBoard(*robot->camera(), Layout{}, "", progress);
  const GameReport report = play(Supply::spawn, 16011, 30.0, camera.get(), scripted({1, 7, 8, 3}),
                                 scripted({6, 5, 4, 2}));
  if (std::getenv("DUMP_PROGRESS")) std::cerr << progress.str() << said.str();
  ASSERT_TRUE(report.completed) << report.failure << "\n" << progress.str();
  EXPECT_EQ(report.squares_refused, 0) << progress.str();
  EXPECT_EQ(report.winner, Colour::green);
  ASSERT_EQ(report.moves.size(), 8u);
  for (const auto& move : report.moves) {
    EXPECT_TRUE(move.ok);
    EXPECT_LT(move.placement_error, 0.010) << "square " << move.square;
    EXPECT_EQ(report.board[move.square], move.colour) << "square " << move.square;
  }
  EXPECT_EQ(report.board, board(".bgbgggbb"));
  EXPECT_THAT(said.str(), ::testing::HasSubstr(
                              "I set the piece down on the way and took it from another side."));
  EXPECT_EQ(moves_rechecked, 8);

  // The same game without the set-down (the camera reads on; the board is the same).
  grasper = withoutSetDownsOrNudges();
  said.str("");
  const GameReport stopped = play(Supply::spawn, 16011, 30.0, camera.get(), scripted({1, 7, 8, 3}),
                                  scripted({6, 5, 4, 2}));
  EXPECT_FALSE(stopped.completed);
  EXPECT_EQ(stopped.failure, "no_reachable_square: square(s) 2 left") << said.str();
  EXPECT_THAT(said.str(), ::testing::HasSubstr("Sorry! I cannot reach square 2."));
}

// Game 63 of the 1000-game run, which stopped with square 2 left: the set-down's way to the far
// corner passes between the base and the row nearest it, and the pieces there, seen a few
// millimetres nearer the base than their squares' centres, closed it. Now one is nudged 5 mm
// outwards first, and green fills the corner: a draw.
TEST_F(SimulatedGame, TheFarCornerIsFilledAfterANudge) {
  std::unique_ptr<BoardSource> camera = cameraBoard(*robot->camera(), Layout{}, "", progress);
  const GameReport report = play(Supply::spawn, 62011, 30.0, camera.get(),
                                 scripted({8, 6, 5, 1, 4}), scripted({0, 3, 7, 2}));
  if (std::getenv("DUMP_PROGRESS")) std::cerr << progress.str() << said.str();
  ASSERT_TRUE(report.completed) << report.failure << "\n" << progress.str();
  EXPECT_EQ(report.squares_refused, 0) << progress.str();
  EXPECT_EQ(report.board, board("gbggbbbgb"));
  for (const auto& move : report.moves) {
    EXPECT_TRUE(move.ok);
    EXPECT_LT(move.placement_error, 0.010) << "square " << move.square;
  }
  EXPECT_THAT(said.str(), ::testing::ContainsRegex("I nudged [a-z]+[0-9] a few millimetres"));
  EXPECT_THAT(said.str(), ::testing::HasSubstr("I set the piece down on the way"));
  EXPECT_EQ(moves_rechecked, 9);
}

// Square 1, on the far edge, walled in by its neighbours: blue 5 is pushed into it, blue 8 into
// square 5, and the new piece put on square 8, a chain of two pushes (the squares and seed of
// game 65 of a 1000-game run, read from the camera with the config's seed as that run did
// before cameras were seeded per game; blue's first choice of square 2 is refused). Square 2
// is filled from the centre before it.
TEST_F(SimulatedGame, AFarSquareIsFilledByAChainOfPushes) {
  grasper = withoutSetDownsOrNudges();
  std::unique_ptr<BoardSource> camera = cameraBoard(*robot->camera(), Layout{}, "", progress);
  const GameReport report = play(Supply::spawn, 64011, 30.0, camera.get(),
                                 scripted({5, 0, 8, 2, 6, 1}), scripted({7, 4, 3, 2}));
  ASSERT_TRUE(report.completed) << report.failure << "\n" << progress.str();
  if (std::getenv("DUMP_PROGRESS")) std::cerr << progress.str() << said.str();
  for (const auto& move : report.moves) {
    EXPECT_TRUE(move.ok);
    EXPECT_LT(move.placement_error, 0.010) << "square " << move.square;
    EXPECT_EQ(report.board[move.square], move.colour) << "square " << move.square;
  }
  EXPECT_THAT(said.str(), ::testing::HasSubstr("from square 5 into square 1."));
  EXPECT_THAT(said.str(),
              ::testing::HasSubstr("from square 8 into square 5; the new piece goes to square 8."));
  EXPECT_EQ(report.board[1], Colour::blue);
  EXPECT_GE(moves_rechecked, 12);
}

// The squares and seed of game 199 of a 1000-game run, read from the camera with the config's
// seed as that run did before cameras were seeded per game: blue's square 2 is filled from
// the centre, blue2 pushed in with blue0 pushed aside and back on the way. blue0 comes back
// 2.7 mm nearer the centre, so the new piece no longer fits there: the bracket would touch
// blue0, and blue0, now too near its neighbours, cannot be pushed aside again. The chain goes
// on instead, planned on the table as seen: blue4 from square 7 into the centre, and the new
// piece on square 7. (Before, the game stopped here with no_deliver_state.)
TEST_F(SimulatedGame, AChainGoesOnWhenTheSquareItLeftNoLongerTakesThePiece) {
  grasper = withoutSetDownsOrNudges();
  std::unique_ptr<BoardSource> camera = cameraBoard(*robot->camera(), Layout{}, "", progress);
  const GameReport report = play(Supply::spawn, 198011, 30.0, camera.get(),
                                 scripted({6, 4, 7, 1, 2}), scripted({3, 8, 5, 2, 0}));
  if (std::getenv("DUMP_PROGRESS")) std::cerr << progress.str() << said.str();
  ASSERT_TRUE(report.completed) << report.failure << "\n" << progress.str();
  EXPECT_EQ(report.winner, Colour::blue);
  for (const auto& move : report.moves) {
    EXPECT_TRUE(move.ok);
    EXPECT_LT(move.placement_error, 0.010) << "square " << move.square;
    EXPECT_EQ(report.board[move.square], move.colour) << "square " << move.square;
  }
  EXPECT_THAT(said.str(), ::testing::HasSubstr("from square 4 into square 2; the new piece does "
                                               "not fit on square 4 now, so I fill it from a "
                                               "neighbour.\n"));
  EXPECT_THAT(said.str(),
              ::testing::HasSubstr("from square 7 into square 4; the new piece goes to square 7."));
  // The board the players made, read from the camera before the sweep: the pushes changed no
  // square's colour.
  EXPECT_EQ(report.board, board("g.bgb.bbg"));
  ASSERT_EQ(report.moves.size(), 7u);
  EXPECT_EQ(moves_rechecked, 9);  // the last move: two pushes and the new piece
}

// With every piece laid out on the table, a crowded supply often leaves no piece that can be
// pushed to the chosen square without first moving others aside (relocation is not built
// yet; under the exact push rule this seed's third move finds no path). The game must still
// end: completed with every piece where it was played, or stopped with the error that stopped
// it, never hanging or claiming a piece it did not place.
TEST_F(SimulatedGame, LaidOutGameEndsCompletedOrWithThePlanningError) {
  const GameReport report = play(Supply::laid_out, 1, 2.0);
  if (!report.moves.empty() && report.moves.front().ok) {
    EXPECT_GE(moves_rechecked, 1) << "no move was re-checked";
  }
  for (const auto& move : report.moves) {
    if (move.ok) {
      EXPECT_EQ(report.board[move.square], move.colour) << "square " << move.square;
    }
  }
  if (!report.completed) {
    EXPECT_THAT(report.failure, ::testing::ContainsRegex("no_[a-z_]+|timeout")) << progress.str();
  }
}

// The same game read from the simulated camera: every read of the board is an image, and the
// placement check measures where the camera saw each piece. Each read is checked against the
// simulator's truth: every piece on the table within 5 mm of where the camera put it.
struct CheckedAgainstTheSimulator : BoardSource {
  CheckedAgainstTheSimulator(manip::Robot& robot, std::ostream& progress)
      : robot(robot), camera(cameraBoard(*robot.camera(), Layout{}, "", progress)) {}
  BoardRead read(manip::Scene& scene, const manip::GraspResult* last) override {
    const BoardRead read = camera->read(scene, last);
    ++reads;
    for (const auto& truth : robot.actuator()->observer()->observeObjects())
      for (const auto& object : scene.objects)
        if (object.spec.name == truth.name) {
          const double off =
              std::hypot(object.spec.pose.x - truth.pose.x, object.spec.pose.y - truth.pose.y);
          if (off > worst) {
            worst = std::max(worst, off);
            worst_case = truth.name + " read " + std::to_string(off * 1e3) + " mm from (" +
                         std::to_string(truth.pose.x) + ", " + std::to_string(truth.pose.y) +
                         ") on read " + std::to_string(reads);
          }
          ++compared;
        }
    return read;
  }
  bool seesTable() const override { return true; }
  manip::Robot& robot;
  std::unique_ptr<BoardSource> camera;
  double worst = 0.0;
  std::string worst_case;
  int compared = 0, reads = 0;
};

TEST_F(SimulatedGame, SpawnGameReadFromTheCameraMatchesTheSimulator) {
  ASSERT_NE(robot->camera(), nullptr);
  CheckedAgainstTheSimulator camera(*robot, progress);
  const GameReport report = play(Supply::spawn, 1, 30.0, &camera);
  ASSERT_TRUE(report.completed) << report.failure << "\n" << progress.str();
  EXPECT_TRUE(report.board_cleared);
  ASSERT_GE(report.moves.size(), 5u);
  for (const auto& move : report.moves) {
    EXPECT_TRUE(move.ok);
    EXPECT_LT(move.placement_error, 0.010);
    EXPECT_EQ(report.board[move.square], move.colour) << "square " << move.square;
  }
  EXPECT_EQ(9 - emptySquares(report.board).size(), report.moves.size());
  EXPECT_GE(camera.compared, 10);
  EXPECT_LT(camera.worst, 0.005) << camera.worst_case << "\n" << progress.str();
}

// Laid out, all nine pieces lie on the table from the start: the camera must tell them apart
// and the game picks which to move from where they were seen. As with the world's poses, a
// crowded supply can stop the game with a planning error; every piece placed until then is on
// its square as the camera read it, and the reads agree with the simulator.
TEST_F(SimulatedGame, LaidOutGameReadFromTheCamera) {
  CheckedAgainstTheSimulator camera(*robot, progress);
  const GameReport report = play(Supply::laid_out, 1, 3.0, &camera);
  ASSERT_FALSE(report.moves.empty());
  int placed = 0;
  for (const auto& move : report.moves)
    if (move.ok) {
      ++placed;
      EXPECT_EQ(report.board[move.square], move.colour) << "square " << move.square;
      EXPECT_LT(move.placement_error, 0.010);
    }
  EXPECT_GE(placed, 1) << progress.str();
  if (!report.completed) {
    EXPECT_THAT(report.failure, ::testing::ContainsRegex("no_[a-z_]+|timeout")) << progress.str();
  }
  EXPECT_GE(camera.compared, 9);  // all nine laid-out pieces, at the first read
  EXPECT_LT(camera.worst, 0.005) << camera.worst_case << "\n" << progress.str();
}

// A camera that cannot see the board stops the game with the reason, instead of playing on a
// board it made up.
TEST_F(SimulatedGame, AnUnreadableCameraStopsTheGameWithTheReason) {
  struct Blind : manip::Camera {
    manip::CameraCalibration calibration_ = manip::CameraCalibration::load(
        (manip::test::sourceDir() / "config/handeye_camera.yaml").string());
    manip::Image capture() override {
      return {calibration_.width, calibration_.height,
              std::vector<std::uint8_t>(calibration_.width * calibration_.height * 3, 0)};
    }
    const manip::CameraCalibration& calibration() const override { return calibration_; }
  } blind;
  const auto camera = cameraBoard(blind, Layout{}, "", progress);
  const GameReport report = play(Supply::spawn, 1, 30.0, camera.get());
  EXPECT_FALSE(report.completed);
  EXPECT_THAT(report.failure, ::testing::HasSubstr("camera: the image is blank"));
  EXPECT_THAT(said.str(), ::testing::HasSubstr("Sorry! I cannot read the board"));
}

// A camera that cannot see square 4 while the arm's first joint points within 60 deg of the
// board (the rest state does: 45 deg off), and sees all when the arm is turned away, over the
// world's poses. The game must never act on the square it could not see.
struct HiddenWhileTheArmPointsAtTheBoard : BoardSource {
  HiddenWhileTheArmPointsAtTheBoard(manip::Robot& robot, bool always)
      : robot(robot), always(always), world(worldBoard(Layout{}, true)) {}
  BoardRead read(manip::Scene& scene, const manip::GraspResult* last) override {
    BoardRead read = world->read(scene, last);
    const double shoulder = robot.actuator()->jointState()[0];
    const bool hidden = always || std::abs(shoulder - std::atan2(-0.23, 0.23)) < M_PI / 3;
    if (hidden) {
      read.unknown = {4};
      read.board[4] = Colour::none;
      ++hidden_reads;
    } else {
      ++clear_reads;
    }
    return read;
  }
  bool seesTable() const override { return true; }
  manip::Robot& robot;
  bool always;
  std::unique_ptr<BoardSource> world;
  int hidden_reads = 0, clear_reads = 0;
};

TEST_F(SimulatedGame, AnUnknownSquareIsReadAgainWithTheArmOutOfTheWay) {
  HiddenWhileTheArmPointsAtTheBoard camera(*robot, false);
  const GameReport report = play(Supply::spawn, 1, 30.0, &camera);
  EXPECT_TRUE(report.completed) << report.failure << "\n" << progress.str();
  EXPECT_GE(camera.hidden_reads, 1);
  EXPECT_GE(camera.clear_reads, camera.hidden_reads);  // each hidden read was read again, clear
  EXPECT_THAT(said.str(), ::testing::HasSubstr("I cannot see square(s) 4: moving the arm"));
  EXPECT_GE(report.moves.size(), 5u);
}

TEST_F(SimulatedGame, ASquareThatStaysUnknownStopsTheGameWithTheReason) {
  HiddenWhileTheArmPointsAtTheBoard camera(*robot, true);
  const GameReport report = play(Supply::spawn, 1, 30.0, &camera);
  EXPECT_FALSE(report.completed);
  EXPECT_TRUE(report.moves.empty());  // nothing was played on a board it could not see
  EXPECT_THAT(report.failure, ::testing::HasSubstr("unknown_square: the camera cannot see "
                                                   "square(s) 4"));
  EXPECT_THAT(said.str(), ::testing::HasSubstr("Sorry! I cannot read the board"));
  // It tried with the arm stretched away from the board before it gave up.
  EXPECT_GT(std::abs(robot->actuator()->jointState()[0]), 2.0);
}

}  // namespace
}  // namespace tictactoe

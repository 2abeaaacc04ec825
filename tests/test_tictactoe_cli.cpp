// The `tictactoe` program's session figures: a session played by several worker processes
// gives the figures one process gives (each game is seeded from its number), a failing worker
// stops the session with what it said, and a game's report survives the pipe's JSON. The
// frames a game recorded from the camera read again to the game's own reads.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <unistd.h>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "json_lines.hpp"
#include "tally.hpp"
#include "test_support.hpp"

namespace tictactoe {
namespace {

using ::testing::ContainsRegex;
using ::testing::HasSubstr;
using ::testing::Not;

std::string game(const std::string& arguments) {
  return (manip::test::binaryDir() / "bin/tictactoe").string() + " --config " +
         (manip::test::sourceDir() / "config/handeye_sim.yaml").string() + " " + arguments;
}

nlohmann::json summaryOf(const manip::test::CommandResult& run) {
  // Only the JSON summary is on stdout (the progress went to /dev/null).
  const auto summary = nlohmann::json::parse(run.output, nullptr, false);
  EXPECT_FALSE(summary.is_discarded()) << run.output;
  return summary;
}

TEST(TicTacToeCli, WorkersGiveTheFiguresOfOneProcess) {
  // Three games for two workers: the one done first takes the third from the shared counter.
  const auto one = game("--games 3 --seed 1 --board world --json 2>/dev/null");
  const auto run_one = manip::test::runCommand(one);
  const auto run_two =
      manip::test::runCommand(game("--games 3 --seed 1 --board world --jobs 2 --json 2>/dev/null"));
  const auto a = summaryOf(run_one), b = summaryOf(run_two);
  ASSERT_EQ(a["games"], 3);
  EXPECT_GT(a["pieces_placed"].get<int>(), 13);  // all three games were played, not fewer
  for (const char* key : {"games", "completed", "pieces_placed", "boards_cleared", "failures",
                          "stopped", "results", "squares_refused", "relocations"})
    EXPECT_EQ(a[key], b[key]) << key << ": " << a.dump() << "\n" << b.dump();
  EXPECT_NEAR(a["placement_error_m"]["max"].get<double>(),
              b["placement_error_m"]["max"].get<double>(), 1e-9);
  EXPECT_EQ(run_one.status, run_two.status);
}

TEST(TicTacToeCli, AGameReadFromTheCameraDoesNotDependOnTheGamesBeforeIt) {
  // One process plays game 2 after game 1; two workers each play one as their first. The
  // simulated camera draws every frame's noise from its seed, so game 2 meets the same frames
  // only if it is played on a camera of its own (it was not: the figures differed).
  const auto a = summaryOf(manip::test::runCommand(game("--games 2 --seed 1 --json 2>/dev/null")));
  const auto b =
      summaryOf(manip::test::runCommand(game("--games 2 --seed 1 --jobs 2 --json 2>/dev/null")));
  ASSERT_EQ(a["board_from"], "camera");
  EXPECT_EQ(a["pieces_placed"], b["pieces_placed"]);
  EXPECT_EQ(a["stopped"], b["stopped"]);
  EXPECT_EQ(a["placement_error_m"]["max"].get<double>(),
            b["placement_error_m"]["max"].get<double>());
  EXPECT_EQ(a["placement_error_m"]["p50"].get<double>(),
            b["placement_error_m"]["p50"].get<double>());
}

TEST(TicTacToeCli, ARecordingOfSeveralGamesKeepsOneClock) {
  // Each game runs on a simulator of its own, whose clock starts at 0; the replay's frames and
  // messages must still go forward in time (the viewer seeks by time), and the second game's
  // camera images must not overwrite the first's.
  const auto dir =
      std::filesystem::temp_directory_path() / ("manip-record-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto file = dir / "games.json";
  const auto run = manip::test::runCommand(
      game("--games 2 --seed 1 --record " + file.string() + " --json 2>/dev/null"));
  std::ifstream in(file);
  const auto replay = nlohmann::json::parse(in, nullptr, false);
  ASSERT_FALSE(replay.is_discarded()) << run.output;
  const auto forwardInTime = [](const nlohmann::json& list) {
    for (size_t i = 1; i < list.size(); ++i)
      if (list[i]["t"].get<double>() < list[i - 1]["t"].get<double>()) return false;
    return true;
  };
  EXPECT_TRUE(forwardInTime(replay["frames"]));
  EXPECT_TRUE(forwardInTime(replay["events"]));
  // Both games' messages are there, the second's after the first's.
  int sweeps = 0;
  for (const auto& event : replay["events"])
    sweeps += event.contains("message") && event["message"] == "Sweeping the board.";
  EXPECT_EQ(sweeps, 2);
  EXPECT_TRUE(std::filesystem::exists(dir / "games.read001.png"));
  EXPECT_TRUE(std::filesystem::exists(dir / "games.game2.read001.png"));
  std::filesystem::remove_all(dir);
}

TEST(TicTacToeCli, AFailingWorkerStopsTheSessionWithItsMessage) {
  const auto run = manip::test::runCommand(
      (manip::test::binaryDir() / "bin/tictactoe").string() + " --config " +
      (manip::test::sourceDir() / "config/handeye_bullet_ompl.yaml").string() +
      " --games 2 --jobs 2 --board camera --json");
  EXPECT_EQ(run.status, 2) << run.output;
  EXPECT_THAT(run.output, ContainsRegex("game worker [12]: "));
  EXPECT_THAT(run.output, HasSubstr("--board camera needs a camera in the config"));
}

// The game pushes pieces: a spatial arm is refused at start, not square by square.
TEST(TicTacToeCli, RefusesASpatialArm) {
  const auto run = manip::test::runCommand(
      (manip::test::binaryDir() / "bin/tictactoe").string() + " --config " +
      (manip::test::sourceDir() / "config/six_axis_sim.yaml").string() + " --board world");
  EXPECT_EQ(run.status, 2) << run.output;
  EXPECT_THAT(run.output, HasSubstr("six_axis_sim.yaml: the game pushes pieces in the table "
                                    "plane and needs a planar arm"));
  EXPECT_THAT(run.output, Not(HasSubstr("Next move")));
}

TEST(TicTacToeCli, RefusesWorkersWhereOneProcessIsNeeded) {
  const auto zero = manip::test::runCommand(game("--jobs 0"));
  EXPECT_EQ(zero.status, 2);
  EXPECT_THAT(zero.output, HasSubstr("--jobs must be at least 1"));
  const auto record = manip::test::runCommand(game("--games 2 --jobs 2 --record /dev/null"));
  EXPECT_EQ(record.status, 2);
  EXPECT_THAT(record.output, HasSubstr("--record needs --jobs 1"));
  const auto human = manip::test::runCommand(game("--games 2 --jobs 2 --blue human"));
  EXPECT_EQ(human.status, 2);
  EXPECT_THAT(human.output, HasSubstr("needs --jobs 1"));
}

TEST(TicTacToeCli, AGameReportSurvivesItsJson) {
  GameReport report;
  report.completed = false;
  report.winner = Colour::green;
  report.board_cleared = true;
  report.squares_refused = 3;
  report.failure = "no_reachable_square";
  report.arm_fault = true;
  MoveRecord move;
  move.ok = false;
  move.error = "timeout";
  move.planning_time = 1.25;
  move.placement_error = 0.004;
  move.relocations = 2;
  report.moves = {move, MoveRecord{}};
  report.requests_rechecked = 4;
  report.recheck_problems = {"blue1 to square 2, blue1 deliver: c-bracket rule broken"};
  const GameReport back = gameReportFromJson(toJson(report));
  EXPECT_EQ(back.completed, report.completed);
  EXPECT_EQ(back.winner, Colour::green);
  EXPECT_EQ(back.board_cleared, true);
  EXPECT_EQ(back.squares_refused, 3);
  EXPECT_EQ(back.failure, report.failure);
  EXPECT_EQ(back.arm_fault, true);
  ASSERT_EQ(back.moves.size(), 2u);
  EXPECT_EQ(back.moves[0].error, "timeout");
  EXPECT_DOUBLE_EQ(back.moves[0].planning_time, 1.25);
  EXPECT_DOUBLE_EQ(back.moves[0].placement_error, 0.004);
  EXPECT_EQ(back.moves[0].relocations, 2);
  EXPECT_EQ(back.requests_rechecked, 4);
  EXPECT_EQ(back.recheck_problems, report.recheck_problems);

  Tally tally(true);
  tally.add(7, report);
  const auto summary = tally.summary(1, "world");
  EXPECT_EQ(summary["failures"]["timeout"], 1);
  EXPECT_EQ(summary["stopped"][0]["game"], 7);
  EXPECT_EQ(summary["squares_refused"], 3);
  EXPECT_EQ(summary["relocations"], 2);
  EXPECT_EQ(summary["recheck"]["requests"], 4);
  EXPECT_EQ(summary["recheck"]["problems"][0]["game"], 7);
  // Asked for, the re-check is in the summary even when no request was re-checked.
  GameReport none;
  Tally asked(true), not_asked(false);
  asked.add(1, none);
  not_asked.add(1, none);
  EXPECT_EQ(asked.summary(1, "world")["recheck"]["requests"], 0);
  EXPECT_FALSE(not_asked.summary(1, "world").contains("recheck"));
}

TEST(TicTacToeCli, RecheckJudgesEveryRequestPlayed) {
  // Without --recheck the summary has no re-check; with it, every request of the game was
  // re-checked (the checker itself is tested on bad paths in test_push_rule.cpp).
  const auto plain = summaryOf(
      manip::test::runCommand(game("--games 1 --seed 1 --board world --json 2>/dev/null")));
  EXPECT_FALSE(plain.contains("recheck"));
  const auto checked = summaryOf(manip::test::runCommand(
      game("--games 1 --seed 1 --board world --recheck --json 2>/dev/null")));
  ASSERT_TRUE(checked.contains("recheck")) << checked.dump();
  EXPECT_GE(checked["recheck"]["requests"].get<int>(), checked["pieces_placed"].get<int>());
  EXPECT_EQ(checked["recheck"]["problems"], nlohmann::json::array()) << checked.dump(2);
  EXPECT_EQ(checked["pieces_placed"], plain["pieces_placed"]);
  // Two games in two workers re-check what two games in one process do.
  const auto one = summaryOf(manip::test::runCommand(
      game("--games 2 --seed 1 --board world --recheck --json 2>/dev/null")));
  const auto two = summaryOf(manip::test::runCommand(
      game("--games 2 --seed 1 --board world --recheck --jobs 2 --json 2>/dev/null")));
  ASSERT_TRUE(two.contains("recheck")) << two.dump();
  EXPECT_EQ(two["recheck"], one["recheck"]);
  EXPECT_GT(two["recheck"]["requests"].get<int>(), checked["recheck"]["requests"].get<int>());
}

// The frames a game recorded from the mast camera, read again by read-board, give what the game
// read, line for line.
TEST(RecordedGame, FramesReadAgainGiveTheGamesReads) {
  const manip::test::TempDir dir;
  const std::string record = (dir.path() / "game.json").string();
  const auto game =
      manip::test::runCommand((manip::test::binaryDir() / "bin/tictactoe").string() + " --config " +
                              (manip::test::sourceDir() / "config/handeye_mast.yaml").string() +
                              " --seed 4 --record " + record + " 2>&1");
  ASSERT_EQ(game.status, 0) << game.output;
  const std::vector<nlohmann::json> recorded =
      manip::test::jsonLines(manip::test::readFile(dir.path() / "game.reads.jsonl"));
  ASSERT_GE(recorded.size(), 5u);
  std::string frames;
  for (const auto& line : recorded) frames += " " + line["image"].get<std::string>();
  const auto again = manip::test::runCommand(
      (manip::test::binaryDir() / "bin/manip").string() + " read-board" + frames +
      " --json --calibration " +
      (manip::test::sourceDir() / "config/handeye_mast_camera.yaml").string() + " 2>/dev/null");
  EXPECT_EQ(again.status, 0) << again.output;
  const std::vector<nlohmann::json> read = manip::test::jsonLines(again.output);
  ASSERT_EQ(read.size(), recorded.size()) << again.output;
  for (size_t k = 0; k < read.size(); ++k) EXPECT_EQ(read[k], recorded[k]) << "read " << k;
}

}  // namespace
}  // namespace tictactoe

// The replay viewer in a real browser: headless Chromium loads a recorded game, and the page's
// DOM after seeking to the end of the last move shows every piece on its square, exactly where
// the replay says it is, and a move that pushed a piece aside shows its arrows. A screenshot is
// saved as build/viewer_screenshot.png.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>

#include "scenes.hpp"
#include "test_support.hpp"

namespace manip {
namespace {

const char* kChromium =
    "chromium --headless --no-sandbox --disable-gpu --no-first-run --disable-background-networking";

TEST(Viewer, ShowsARecordedGameInTheBrowser) {
  ASSERT_EQ(test::runCommand("command -v chromium").status, 0)
      << "chromium is missing: run scripts/install-deps.sh";
  test::TempDir dir;
  for (const char* file : {"index.html", "viewer.js", "viewer3d.js", "viewer.css"})
    std::filesystem::copy_file(test::sourceDir() / "apps/viewer" / file, dir.path() / file);
  const std::string replay_file = (dir.path() / "game.json").string();
  const auto game = test::runCommand((test::binaryDir() / "bin/tictactoe").string() + " --config " +
                                     (test::sourceDir() / "config/handeye_sim.yaml").string() +
                                     " --seed 1 --record " + replay_file);
  ASSERT_EQ(game.status, 0) << game.output;
  std::ifstream in(replay_file);
  const auto replay = nlohmann::json::parse(in);
  std::ofstream(dir.path() / "game.js") << "window.REPLAY_DATA = " << replay.dump() << ";\n";

  // The moment the board is complete: the sweep's announcement.
  double sweep_time = -1;
  for (const auto& event : replay["events"])
    if (event["message"] == "Sweeping the board.") sweep_time = event["t"];
  ASSERT_GT(sweep_time, 0);
  const nlohmann::json* frame = nullptr;
  for (const auto& f : replay["frames"])
    if (f["t"].get<double>() <= sweep_time) frame = &f;
  ASSERT_NE(frame, nullptr);

  const std::string url = "file://" + (dir.path() / "index.html").string() +
                          "?script=game.js&time=" + std::to_string(sweep_time);
  const auto dom =
      test::runCommand(std::string(kChromium) + " --dump-dom '" + url + "' 2>/dev/null");
  ASSERT_EQ(dom.status, 0);
  EXPECT_THAT(dom.output, ::testing::HasSubstr("data-loaded=\"true\""));
  EXPECT_GE(std::count(dom.output.begin(), dom.output.end(), '\n'), 1);
  EXPECT_THAT(dom.output, ::testing::HasSubstr("<line"));  // the board was drawn

  std::map<std::string, std::pair<double, double>> drawn;
  const std::regex piece("data-name=\"([a-z0-9]+)\" data-x=\"([-0-9.]+)\" data-y=\"([-0-9.]+)\"");
  for (std::sregex_iterator it(dom.output.begin(), dom.output.end(), piece), end; it != end; ++it)
    drawn[(*it)[1]] = {std::stod((*it)[2]), std::stod((*it)[3])};
  ASSERT_EQ(drawn.size(), (*frame)["objects"].size());
  int on_squares = 0;
  for (const auto& object : (*frame)["objects"]) {
    const auto& [x, y] = drawn.at(object["name"].get<std::string>());
    EXPECT_NEAR(x, object["position"][0].get<double>(), 1e-4);
    EXPECT_NEAR(y, object["position"][1].get<double>(), 1e-4);
    for (int s = 0; s < 9; ++s)
      on_squares += std::hypot(x - test::kSquareX[s], y - test::kSquareY[s]) < 0.010;
  }
  EXPECT_EQ(on_squares, static_cast<int>(drawn.size())) << "every piece drawn on a square";

  const std::string screenshot = (test::binaryDir() / "viewer_screenshot.png").string();
  std::filesystem::remove(screenshot);
  const auto shot = test::runCommand(std::string(kChromium) +
                                     " --window-size=1000,800 --screenshot=" + screenshot + " '" +
                                     url + "' 2>/dev/null");
  EXPECT_EQ(shot.status, 0);
  EXPECT_GT(std::filesystem::file_size(screenshot), 5000u);

  // A move that pushed a piece aside and back: the viewer draws an arrow each way, from and to
  // exactly where the replay says.
  nlohmann::json pushed = replay;
  auto& events = pushed["events"];
  // A move whose event is the one the viewer shows at the first frame after it (the viewer
  // shows the last event at or before the frame's time).
  size_t move = events.size();
  double shown_at = 0.0;
  for (size_t i = 0; i < events.size() && move == events.size(); ++i) {
    if (!events[i].contains("paths") || events[i]["paths"].empty()) continue;
    const double t = events[i]["t"];
    double frame_time = -1.0;
    for (const auto& f : pushed["frames"])
      if (f["t"].get<double>() >= t) {
        frame_time = f["t"];
        break;
      }
    bool shown = frame_time >= 0.0;
    for (size_t j = i + 1; j < events.size() && shown; ++j)
      shown = events[j]["t"].get<double>() > frame_time;
    if (shown) {
      move = i;
      shown_at = frame_time;
    }
  }
  ASSERT_LT(move, events.size()) << "no move event in the replay";
  events[move]["relocations"] = nlohmann::json::array(
      {{{"object", "green9"}, {"from", {0.21, -0.11}}, {"to", {0.26, -0.06}}, {"restored", true}}});
  std::ofstream(dir.path() / "pushed.js") << "window.REPLAY_DATA = " << pushed.dump() << ";\n";
  const auto arrows = test::runCommand(
      std::string(kChromium) + " --dump-dom 'file://" + (dir.path() / "index.html").string() +
      "?script=pushed.js&time=" + std::to_string(shown_at + 1e-4) + "' 2>/dev/null");
  ASSERT_EQ(arrows.status, 0);
  EXPECT_THAT(arrows.output,
              ::testing::HasSubstr("class=\"relocation\" data-object=\"green9\" "
                                   "x1=\"0.21\" y1=\"-0.11\" x2=\"0.26\" y2=\"-0.06\""));
  EXPECT_THAT(arrows.output,
              ::testing::HasSubstr("class=\"relocation back\" data-object=\"green9\" x1=\"0.26\" "
                                   "y1=\"-0.06\" x2=\"0.21\" y2=\"-0.11\""));
}

// The message element of a page the viewer rendered: its text and whether it is styled an error.
std::string messageOf(const std::string& dom) {
  const std::regex message(R"re(<div id="message" data-ok="([a-z]+)">([^<]*)</div>)re");
  std::smatch found;
  if (!std::regex_search(dom, found, message)) return "(no message element)";
  return found[1].str() + ": " + found[2].str();
}

TEST(Viewer, ADamagedOrForeignReplayIsNamedAsSuchInRed) {
  ASSERT_EQ(test::runCommand("command -v chromium").status, 0)
      << "chromium is missing: run scripts/install-deps.sh";
  test::TempDir dir;
  for (const char* file : {"index.html", "viewer.js", "viewer3d.js", "viewer.css"})
    std::filesystem::copy_file(test::sourceDir() / "apps/viewer" / file, dir.path() / file);
  const nlohmann::json good = {
      {"format", "manip-replay-1"},
      {"links", {{{"name", "base"}, {"bodies", nlohmann::json::array()}}}},
      {"objects", nlohmann::json::array()},
      {"frames", {{{"t", 0.0}, {"links", {{0, 0, 0}}}, {"objects", nlohmann::json::array()}}}},
      {"events", nlohmann::json::array()}};
  nlohmann::json short_frame = good;
  short_frame["frames"][0]["links"] = nlohmann::json::array();
  const std::string text = good.dump();
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"window.REPLAY_TEXT = " + nlohmann::json(text.substr(0, text.size() / 2)).dump() + ";",
       "false: This file is not a replay: it is not JSON (cut short?)"},
      {"window.REPLAY_DATA = {\"frames\": []};", "false: This is not a manip replay"},
      {"window.REPLAY_DATA = " + short_frame.dump() + ";",
       "false: This replay is damaged: frame 0 has 0 link poses, the arm has 1."},
      {"window.REPLAY_DATA = " + good.dump() + ";", "true: "}};
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const std::string script = "case" + std::to_string(i) + ".js";
    std::ofstream(dir.path() / script) << cases[i].first << "\n";
    const auto page = test::runCommand(std::string(kChromium) + " --dump-dom 'file://" +
                                       (dir.path() / "index.html").string() + "?script=" + script +
                                       "' 2>/dev/null");
    ASSERT_EQ(page.status, 0);
    EXPECT_THAT(messageOf(page.output), ::testing::StartsWith(cases[i].second)) << cases[i].first;
  }
}

}  // namespace
}  // namespace manip

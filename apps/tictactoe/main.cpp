// `tictactoe`: the robot plays tic-tac-toe against itself or a person, on any actuator config
// (the simulator by default), and sweeps the board after each game.
#include <algorithm>
#include <boost/program_options.hpp>
#include <iostream>
#include <map>

#include "cli.hpp"
#include "match.hpp"

namespace po = boost::program_options;
using namespace tictactoe;
using manip::cli::percentile;

namespace {

Player makePlayer(const std::string& kind, std::mt19937& rng) {
  if (kind == "random") return randomPlayer(rng);
  if (kind == "perfect") return perfectPlayer(rng);
  if (kind == "human") return humanPlayer(std::cin, std::cout);
  throw manip::Error("unknown player '" + kind + "' (expected random, perfect or human)");
}

}  // namespace

int main(int argc, char** argv) {
  po::options_description options("tictactoe: the Hand/Eye robot plays tic-tac-toe");
  options.add_options()("help,h", "this help")(
      "config", po::value<std::string>()->default_value("config/handeye_sim.yaml"), "robot config")(
      "layout", po::value<std::string>(), "board layout file (default: the data sheet's board)")(
      "games", po::value<int>()->default_value(1), "games to play")(
      "seed", po::value<unsigned>()->default_value(1), "random seed")(
      "blue", po::value<std::string>()->default_value("random"),
      "blue player: random | perfect | human")("green",
                                               po::value<std::string>()->default_value("random"),
                                               "green player: random | perfect | human")(
      "first", po::value<std::string>()->default_value("blue"),
      "who goes first: blue | green | ask")(
      "supply", po::value<std::string>()->default_value("spawn"),
      "spawn (next piece appears at the spawn point) | laid-out")(
      "board", po::value<std::string>(),
      "read the board from: camera (the default when the config has a camera) | world")(
      "record", po::value<std::string>(),
      "write a replay for apps/viewer (and, reading from the camera, FILE.readN.png per read)")(
      "json", "print a JSON summary on stdout");
  try {
    po::variables_map vm;
    if (!manip::cli::parseCommandLine(argc, argv, options, vm)) return 0;
    const std::string first = vm["first"].as<std::string>(),
                      supply = vm["supply"].as<std::string>();
    if (first != "blue" && first != "green" && first != "ask")
      throw manip::Error("--first must be blue, green or ask");
    if (supply != "spawn" && supply != "laid-out")
      throw manip::Error("--supply must be spawn or laid-out");
    const int games = vm["games"].as<int>();
    if (games < 1) throw manip::Error("--games must be at least 1");
    const bool json = vm.count("json") > 0;
    const auto robot = manip::Robot::load(vm["config"].as<std::string>());
    if (!robot->actuator())
      throw manip::Error(vm["config"].as<std::string>() + ": the game needs an actuator");
    const Layout layout =
        vm.count("layout") ? Layout::load(vm["layout"].as<std::string>()) : Layout{};
    std::mt19937 rng(vm["seed"].as<unsigned>());
    Player blue = makePlayer(vm["blue"].as<std::string>(), rng),
           green = makePlayer(vm["green"].as<std::string>(), rng);
    manip::Replay replay(robot->arm(), manip::Scene{});
    manip::Replay* recording = vm.count("record") ? &replay : nullptr;
    // The board as the layout places it: centre of the middle square, pitch from its neighbours.
    replay.setBoard({layout.x[4], layout.y[4]},
                    std::hypot(layout.x[3] - layout.x[4], layout.y[3] - layout.y[4]),
                    std::atan2(layout.y[3] - layout.y[4], layout.x[3] - layout.x[4]));
    if (manip::Simulation* simulation = robot->actuator()->simulation(); recording && simulation)
      simulation->setFrameCallback(
          [&](double t, const manip::JointVector& q, const std::vector<manip::ObjectState>& seen) {
            replay.addFrame(t, q, seen);
          });
    std::ostream& say = json ? std::cerr : std::cout;
    const std::string board_from = vm.count("board") ? vm["board"].as<std::string>()
                                   : robot->camera() ? "camera"
                                                     : "world";
    if (board_from != "camera" && board_from != "world")
      throw manip::Error("--board must be camera or world");
    std::unique_ptr<BoardSource> board;
    if (board_from == "camera") {
      if (!robot->camera())
        throw manip::Error(vm["config"].as<std::string>() +
                           ": --board camera needs a camera in the config (plugins: camera)");
      const std::string record = vm.count("record") ? vm["record"].as<std::string>() : "";
      board = cameraBoard(
          *robot->camera(), layout,
          record.substr(0, record.size() >= 5 && record.ends_with(".json") ? record.size() - 5
                                                                           : record.size()),
          std::cerr);
    }

    int completed = 0, placed = 0, cleared = 0, refused = 0, relocated = 0;
    std::map<std::string, int> failures, winners;
    nlohmann::json stopped = nlohmann::json::array();  // why each uncompleted game ended
    std::vector<double> planning, placement;
    for (int g = 0; g < games; ++g) {
      std::cerr << "game " << g + 1 << " of " << games << "\n";
      MatchOptions match_options;
      match_options.supply = supply == "spawn" ? Supply::spawn : Supply::laid_out;
      match_options.first = first;
      match_options.seed = vm["seed"].as<unsigned>() + 1000u * g;
      match_options.board = board.get();
      Match match(*robot, layout, blue, green, match_options, say, std::cerr, recording);
      const GameReport report = match.play(std::cin);
      completed += report.completed;
      cleared += report.board_cleared;
      if (report.completed) ++winners[toString(report.winner)];
      for (const auto& move : report.moves) {
        planning.push_back(move.planning_time);
        relocated += move.relocations;
        if (move.ok) {
          ++placed;
          placement.push_back(move.placement_error);
        } else {
          ++failures[move.error];
        }
      }
      if (!report.completed && report.failure.rfind("sweep", 0) == 0) ++failures["sweep"];
      refused += report.squares_refused;
      if (!report.completed && !report.failure.empty())
        stopped.push_back({{"game", g + 1}, {"reason", report.failure}});
      if (report.arm_fault) {  // every further move would meet the same fault
        std::cerr << "stopping: the arm has a fault\n";
        break;
      }
    }
    if (recording) replay.write(vm["record"].as<std::string>());
    if (json) {
      nlohmann::json out = {
          {"games", games},
          {"board_from", board_from},
          {"completed", completed},
          {"boards_cleared", cleared},
          {"pieces_placed", placed},
          {"failures", failures},
          {"stopped", stopped},
          {"results", winners},
          {"squares_refused", refused},
          {"relocations", relocated},
          {"planning_time_s",
           {{"p50", percentile(planning, 0.5)},
            {"p95", percentile(planning, 0.95)},
            {"max", percentile(planning, 1.0)}}},
          {"placement_error_m",
           {{"p50", percentile(placement, 0.5)}, {"max", percentile(placement, 1.0)}}}};
      std::cout << out.dump(2) << "\n";
    } else {
      std::cout << "\nsummary: " << completed << " of " << games << " games completed, " << placed
                << " pieces placed, " << cleared << " boards swept clean, " << refused
                << " squares refused as unreachable\n";
      for (const auto& [who, count] : winners)
        std::cout << "  " << (who == "none" ? "draws" : who + " won") << ": " << count << "\n";
      for (const auto& [kind, count] : failures)
        std::cout << "  failed: " << kind << " x" << count << "\n";
      for (const auto& stop : stopped)
        std::cout << "  game " << stop["game"] << " ended: " << stop["reason"].get<std::string>()
                  << "\n";
      std::printf("  planning time per move: p50 %.2f ms, p95 %.2f ms, max %.2f ms\n",
                  percentile(planning, 0.5) * 1e3, percentile(planning, 0.95) * 1e3,
                  percentile(planning, 1.0) * 1e3);
      std::printf("  placement error: p50 %.1f mm, max %.1f mm\n", percentile(placement, 0.5) * 1e3,
                  percentile(placement, 1.0) * 1e3);
    }
    return completed == games ? 0 : 1;
  } catch (const po::error& e) {
    std::cerr << "tictactoe: " << e.what() << "\n" << options << "\n";
    return 2;
  } catch (const manip::Error& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  }
}

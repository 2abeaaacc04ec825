// `tictactoe`: the robot plays tic-tac-toe against itself or a person, on any actuator config
// (the simulator by default), and sweeps the board after each game.
#include <boost/program_options.hpp>
#include <cerrno>
#include <cstring>
#include <iostream>
#include <limits>

#include "cli.hpp"
#include "manip/config.hpp"
#include "match.hpp"
#include "tally.hpp"
#include "workers.hpp"

namespace po = boost::program_options;
using namespace tictactoe;

namespace {

Player makePlayer(const std::string& kind, std::mt19937& rng) {
  if (kind == "random") return randomPlayer(rng);
  if (kind == "perfect") return perfectPlayer(rng);
  if (kind == "human") return humanPlayer(std::cin, std::cout);
  throw manip::Error("unknown player '" + kind + "' (expected random, perfect or human)");
}

// `config` with every plugin's `seed` (the simulated camera's, say) moved by `game_seed`.
manip::RobotConfig seededForGame(const manip::RobotConfig& config, unsigned game_seed) {
  // A YAML::Node is a handle, and assigning to one changes what every copy sees: the entries
  // are built anew from clones, so the session's config stays as read.
  std::map<std::string, manip::RoleEntry> roles;
  for (const auto& [role, entry] : config.roles) {
    YAML::Node node = YAML::Clone(entry.node);
    if (node.IsMap() && node["seed"])
      node["seed"] = (node["seed"].as<long long>() + game_seed) % 2147483647;  // read as an int
    roles.emplace(role, manip::RoleEntry{entry.plugin, node, entry.source});
  }
  manip::RobotConfig seeded = config;
  seeded.roles = std::move(roles);
  return seeded;
}

}  // namespace

int main(int argc, char** argv) {
  po::options_description options("tictactoe: the Hand/Eye robot plays tic-tac-toe");
  options.add_options()("help,h", "this help")(
      "config", po::value<std::string>()->default_value("config/handeye_sim.yaml"), "robot config")(
      "layout", po::value<std::string>(), "board layout file (default: the data sheet's board)")(
      "games", po::value<int>()->default_value(1), "games to play")(
      "seed", po::value<long long>()->default_value(1), "random seed, 0 to 4294967295")(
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
      "write a replay for apps/viewer (and, reading from the camera, FILE.readN.png per read; "
      "FILE.gameG.readN.png in games after the first)")(
      "max-shifts", po::value<int>()->default_value(MatchOptions{}.max_shifts),
      "a walled-in square may be filled by a chain of this many pushes of the mover's pieces, "
      "each into the square the one before left (0: never)")(
      "jobs", po::value<int>()->default_value(1),
      "play the games in this many processes (same figures as one; for long runs)")(
      "recheck",
      "re-check every request that succeeded without a re-plan (sweeps aside), independently of "
      "the planners: the plane checker with no "
      "padding at 0.5 mrad, and carrying by the data sheet's push rule; the problems found are in "
      "the summary")("json", "print a JSON summary on stdout");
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
    const int jobs = workerCount(vm["jobs"].as<int>(), games, std::cerr);
    const int max_shifts = vm["max-shifts"].as<int>();
    if (max_shifts < 0) throw manip::Error("--max-shifts must not be negative");
    const bool json = vm.count("json") > 0;
    if (jobs > 1 && vm.count("record"))
      throw manip::Error("--record needs --jobs 1: one replay is written by one process");
    if (jobs > 1 && (vm["blue"].as<std::string>() == "human" ||
                     vm["green"].as<std::string>() == "human" || first == "ask"))
      throw manip::Error("a person plays (human or --first ask): that needs --jobs 1");
    const long long seed_given = vm["seed"].as<long long>();
    if (seed_given < 0 || seed_given > std::numeric_limits<unsigned>::max())
      throw manip::Error("--seed must be from 0 to 4294967295 (got " + std::to_string(seed_given) +
                         ")");
    const auto seed = static_cast<unsigned>(seed_given);
    // Before any game is played: a replay that cannot be written is bad input, not lost games.
    if (vm.count("record")) manip::requireWritable(vm["record"].as<std::string>());
    std::string replay_error;
    // Several workers each tell their own games; only the summary is printed then.
    std::ostream silent(nullptr);
    std::ostream& say = jobs > 1 ? silent : json ? std::cerr : std::cout;
    std::string board_from = vm.count("board") ? vm["board"].as<std::string>() : "";
    if (!board_from.empty() && board_from != "camera" && board_from != "world")
      throw manip::Error("--board must be camera or world");
    if (board_from.empty())  // the config's camera decides; look before any worker starts
      board_from = manip::RobotConfig::load(vm["config"].as<std::string>()).roles.count("camera")
                       ? "camera"
                       : "world";

    // Plays the games `next` gives: the whole session in one process, or a worker's share of
    // it.
    const GamePlayer play = [&](const NextGame& next, const GameSink& sink) {
      const manip::RobotConfig config = manip::RobotConfig::load(vm["config"].as<std::string>());
      // The session's robot: it plays every game on real hardware, draws the replay, and says
      // whether the actuator simulates.
      const std::unique_ptr<manip::Robot> session_robot = manip::Robot::create(config);
      if (!session_robot->actuator())
        throw manip::Error(vm["config"].as<std::string>() + ": the game needs an actuator");
      // The game pushes pieces in the table plane: a spatial arm is refused before any move,
      // not square by square.
      if (!session_robot->arm().planarChain())
        throw manip::Error(vm["config"].as<std::string>() +
                           ": the game pushes pieces in the table plane and needs a planar arm "
                           "(every joint about the base z axis); this config's arm is not one");
      const bool simulated = session_robot->actuator()->simulation() != nullptr;
      std::unique_ptr<manip::Robot> game_robot;
      const Layout layout =
          vm.count("layout") ? Layout::load(vm["layout"].as<std::string>()) : Layout{};
      std::mt19937 rng(seed);
      Player blue = makePlayer(vm["blue"].as<std::string>(), rng),
             green = makePlayer(vm["green"].as<std::string>(), rng);
      manip::Replay replay(session_robot->arm(), manip::Scene{});
      manip::Replay* recording = vm.count("record") ? &replay : nullptr;
      // The board as the layout places it: centre of the middle square, pitch from its
      // neighbours.
      replay.setBoard({layout.x[4], layout.y[4]},
                      std::hypot(layout.x[3] - layout.x[4], layout.y[3] - layout.y[4]),
                      std::atan2(layout.y[3] - layout.y[4], layout.x[3] - layout.x[4]));
      const std::string record = vm.count("record") ? vm["record"].as<std::string>() : "";
      const std::string record_prefix = record.substr(
          0, record.size() >= 5 && record.ends_with(".json") ? record.size() - 5 : record.size());
      std::unique_ptr<BoardSource> board;
      // Each simulated game's replay frames follow the one before: a new simulator's clock
      // starts at 0.
      double clock_offset = 0.0, clock = 0.0;
      bool first_game = true;
      for (int g = next(); g >= 0; g = next()) {
        std::cerr << "game " << g + 1 << " of " << games << "\n";
        const unsigned game_seed = seed + 1000u * static_cast<unsigned>(g);
        // A simulated game on a robot of its own, each seeded plugin (the camera's noise) seeded
        // from the game: a game meets the same frames whichever games its process played
        // before it, which a replay by game number and --jobs depend on.
        board.reset();
        game_robot.reset();
        if (simulated) {
          game_robot = manip::Robot::create(seededForGame(config, game_seed));
          clock_offset = clock;
        }
        manip::Robot& robot = simulated ? *game_robot : *session_robot;
        if (manip::Simulation* simulation = robot.actuator()->simulation(); recording && simulation)
          simulation->setFrameCallback([&](double t, const manip::JointVector& q,
                                           const std::vector<manip::ObjectState>& seen) {
            clock = clock_offset + t;
            replay.addFrame(clock, q, seen);
          });
        if (board_from == "camera") {
          if (!robot.camera())
            throw manip::Error(vm["config"].as<std::string>() +
                               ": --board camera needs a camera in the config (plugins: camera)");
          board = cameraBoard(*robot.camera(), layout,
                              record_prefix.empty() || first_game
                                  ? record_prefix
                                  : record_prefix + ".game" + std::to_string(g + 1),
                              std::cerr);
        }
        first_game = false;
        // Every game from its own number, whichever process plays it.
        rng.seed(game_seed);
        MatchOptions match_options;
        match_options.supply = supply == "spawn" ? Supply::spawn : Supply::laid_out;
        match_options.first = first;
        match_options.seed = game_seed;
        match_options.board = board.get();
        match_options.max_shifts = max_shifts;
        match_options.recheck = vm.count("recheck") > 0;
        Match match(robot, layout, blue, green, match_options, say, std::cerr, recording);
        const GameReport report = match.play(std::cin);
        sink(g, report);
        if (report.arm_fault) {  // every further move would meet the same fault
          std::cerr << "stopping: the arm has a fault\n";
          break;
        }
      }
      if (recording) {
        try {
          replay.write(vm["record"].as<std::string>());
        } catch (const manip::Error& e) {  // the summary still comes out
          replay_error = e.what();
        }
      }
    };

    Tally tally(vm.count("recheck") > 0);
    if (jobs == 1) {
      int taken = 0;
      play([&] { return taken < games ? taken++ : -1; },
           [&](int game, const GameReport& report) { tally.add(game + 1, report); });
    } else {
      const auto reports = playInWorkers(games, jobs, play);
      for (int g = 0; g < games; ++g)
        if (reports[g]) tally.add(g + 1, *reports[g]);
    }
    if (json)
      std::cout << manip::jsonText(tally.summary(games, board_from), 2) << "\n";
    else
      tally.print(std::cout, games);
    std::cout.flush();
    if (std::cout.fail() || std::fflush(stdout) != 0 || std::ferror(stdout)) {
      std::cerr << "error: cannot write to standard output: " << std::strerror(errno) << "\n";
      return 3;
    }
    if (!replay_error.empty()) {
      std::cerr << "error: " << replay_error << "\n";
      return 3;
    }
    return tally.completed() == games ? 0 : 1;
  } catch (const po::error& e) {
    std::cerr << "tictactoe: " << e.what() << "\n" << options << "\n";
    return 2;
  } catch (const manip::Error& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  } catch (const std::bad_alloc&) {
    std::cerr << "error: out of memory\n";
    return 3;
  } catch (const std::exception& e) {
    std::cerr << "internal error: " << e.what() << " (please report it, with the command)\n";
    return 3;
  }
}

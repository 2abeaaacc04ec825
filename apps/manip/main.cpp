// The `manip` command line (docs/formats.md): plugins, check-config, plan, run, and the image
// commands read-board and calibrate-camera (run by manip-vision).
// Exit status: 0 success, 1 the request failed, 2 bad input, 3 output that could not be
// written (stdout, a --record file) or an error the program did not expect.
#include <unistd.h>
#include <algorithm>
#include <atomic>
#include <boost/program_options.hpp>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "manip/grasper.hpp"
#include "manip/plugin_loader.hpp"
#include "manip/robot.hpp"
#include "replay.hpp"

namespace po = boost::program_options;

namespace {

constexpr int kOk = 0;
constexpr int kRequestFailed = 1;
constexpr int kBadInput = 2;
constexpr int kOutputOrInternal = 3;

const char* kUsage =
    "usage: manip <command> [options]\n"
    "commands:\n"
    "  plugins [--config CFG]     list the plugins found, with role, name, API version, library\n"
    "  check-config CFG           load a robot config and every plugin it names\n"
    "  plan SCENE --config CFG [--json]                  plan the scene's request, execute "
    "nothing\n"
    "  run SCENE --config CFG [--json] [--record FILE]   plan and execute on the config's "
    "actuator\n"
    "  read-board IMAGE|FOLDER... --calibration FILE [--json] [--annotate DIR]\n"
    "                             read the board in images (manip-vision)\n"
    "  calibrate-camera ...       make a camera calibration file (manip-vision)\n";

// SIGINT and SIGTERM during `run`: the actuator stops (a real arm turns its torque off), the
// Grasper returns what happened, and that is printed in full; the status is 128 + the signal.
// A second signal kills the process as usual (SA_RESETHAND).
volatile std::sig_atomic_t stop_signal = 0;
std::atomic<manip::Actuator*> stopping_actuator{nullptr};

void onStopSignal(int signal) {
  stop_signal = signal;
  if (manip::Actuator* actuator = stopping_actuator.load()) actuator->requestStop();
}

void stopOnSignals(manip::Actuator& actuator) {
  stopping_actuator = &actuator;
  struct sigaction action {};
  action.sa_handler = onStopSignal;
  action.sa_flags = SA_RESETHAND;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

int listPlugins(const std::vector<std::string>& args) {
  po::options_description options("manip plugins");
  options.add_options()("config", po::value<std::string>(),
                        "robot config whose plugin_paths to search");
  po::variables_map vm;
  po::store(po::command_line_parser(args).options(options).run(), vm);
  std::vector<std::string> extra;
  if (vm.count("config"))
    extra = manip::RobotConfig::load(vm["config"].as<std::string>()).plugin_paths;
  const manip::PluginLoader loader(extra);
  const manip::PluginScan scan = loader.scan();
  std::printf("%-18s %-22s %-4s %s\n", "ROLE", "NAME", "API", "LIBRARY");
  for (const auto& role : manip::pluginRoles())
    for (const auto& p : scan.plugins)
      if (p.role == role)
        std::printf("%-18s %-22s %-4d %s\n", p.role.c_str(), p.name.c_str(), p.api_version,
                    p.library.c_str());
  for (const auto& p : scan.plugins) {
    const auto& roles = manip::pluginRoles();
    if (std::find(roles.begin(), roles.end(), p.role) == roles.end())
      std::printf("%-18s %-22s %-4d %s  (unknown role)\n", p.role.c_str(), p.name.c_str(),
                  p.api_version, p.library.c_str());
  }
  for (const auto& path : scan.not_plugins) std::printf("(not a plugin)     %s\n", path.c_str());
  std::printf("searched:");
  for (const auto& folder : loader.searchPaths()) std::printf(" %s", folder.c_str());
  std::printf("\n");
  return kOk;
}

int checkConfig(const std::vector<std::string>& args) {
  if (args.size() != 1) {
    std::cerr << "manip check-config: expected exactly one config file\n" << kUsage;
    return kBadInput;
  }
  const auto robot = manip::Robot::load(args[0]);
  std::printf("%s: ok\n", args[0].c_str());
  std::printf("  robot: %s (%s -> %s), %d joints:", robot->config().robot.urdf.c_str(),
              robot->config().robot.base_link.c_str(), robot->config().robot.tool_link.c_str(),
              robot->arm().dof());
  for (const auto& joint : robot->arm().joints())
    std::printf(" %s [%.4f, %.4f]", joint.name.c_str(), joint.lower, joint.upper);
  std::printf("\n");
  for (const auto& role : manip::pluginRoles()) {
    const std::string name = robot->pluginName(role);
    std::printf("  %-18s %s\n", role.c_str(), name.empty() ? "(none)" : name.c_str());
  }
  return kOk;
}

// `manip plan` and `manip run`: the scene's request through the Grasper.
int planOrRun(const std::vector<std::string>& args, bool execute) {
  po::options_description options(execute ? "manip run" : "manip plan");
  options.add_options()("scene", po::value<std::string>(), "scene file")(
      "config", po::value<std::string>(), "robot config")("json",
                                                          "print one JSON object on stdout");
  if (execute)
    options.add_options()("record", po::value<std::string>(), "write a replay for the viewer");
  po::positional_options_description positional;
  positional.add("scene", 1);
  po::variables_map vm;
  po::store(po::command_line_parser(args).options(options).positional(positional).run(), vm);
  if (!vm.count("scene") || !vm.count("config")) {
    std::cerr << "manip " << (execute ? "run" : "plan") << ": needs a scene file and --config CFG\n"
              << kUsage;
    return kBadInput;
  }
  // Before anything moves: a replay that cannot be written is bad input, not a lost result.
  if (vm.count("record")) manip::requireWritable(vm["record"].as<std::string>());
  const std::string scene_file = vm["scene"].as<std::string>();
  const manip::Scene scene = manip::Scene::load(scene_file);
  if (!scene.request)
    throw manip::ConfigError(scene_file, 1, 1, "the scene has no 'request' to plan");
  // Planning alone loads no actuator nor camera (nor their libraries).
  const auto robot =
      manip::Robot::load(vm["config"].as<std::string>(),
                         execute ? manip::RobotUse::everything : manip::RobotUse::planning);
  manip::Grasper grasper(*robot);
  manip::Replay replay(robot->arm(), scene);
  manip::GraspResult result;
  if (execute) {
    manip::Actuator* actuator = robot->actuator();
    if (!actuator)
      throw manip::Error(vm["config"].as<std::string>() +
                         ": names no actuator; 'manip run' needs one");
    manip::Simulation* simulation = actuator->simulation();
    if (vm.count("record") && simulation)
      simulation->setFrameCallback(
          [&](double t, const manip::JointVector& q, const std::vector<manip::ObjectState>& seen) {
            replay.addFrame(t, q, seen);
          });
    // The scene file is the truth: a simulator starts from it (a real robot from where it is).
    manip::resetSimulation(*robot, scene);
    stopOnSignals(*actuator);
    result = grasper.run(scene, *scene.request);
  } else {
    result = grasper.plan(scene, *scene.request);
  }
  replay.addResult(result);
  if (vm.count("json")) {
    std::cout << manip::jsonText(manip::resultJson(robot->arm(), result, execute), 2) << "\n";
  } else {
    std::printf("%s: %s\n", result.ok ? "ok" : manip::toString(result.error),
                result.message.c_str());
    if (!result.ok) std::printf("  failed at: %s\n", result.failed_step.c_str());
    for (const auto& phase : result.phases)
      std::printf("  %-10s %3zu waypoints, planned in %.3f ms\n", toString(phase.kind),
                  phase.path.size(), phase.planning_time * 1e3);
    std::printf(
        "  planning time %.3f ms%s\n", result.planning_time * 1e3,
        result.replans ? (", " + std::to_string(result.replans) + " re-plans").c_str() : "");
    for (const auto& object : result.objects)
      std::printf("  %-10s at (%.4f, %.4f), yaw %.3f\n", object.name.c_str(), object.pose.x,
                  object.pose.y, object.pose.heading);
  }
  // After the result is out: a replay that fails to write (a full disk) loses only itself.
  if (vm.count("record")) {
    try {
      replay.write(vm["record"].as<std::string>());
    } catch (const manip::Error& e) {
      std::cerr << "error: " << e.what() << "\n";
      return kOutputOrInternal;
    }
  }
  if (stop_signal != 0) return 128 + stop_signal;
  return result.ok ? kOk : kRequestFailed;
}

bool wantsHelp(const std::vector<std::string>& args) {
  return std::find_if(args.begin(), args.end(), [](const std::string& a) {
           return a == "--help" || a == "-h";
         }) != args.end();
}

// What a script parsing stdout gets when the input was bad: the result's shape, not nothing.
void printInputError(const std::string& message) {
  const nlohmann::json out = {
      {"ok", false},        {"request", nullptr},     {"error", "invalid_input"},
      {"message", message}, {"failed_step", "input"}, {"phases", nlohmann::json::array()}};
  std::cout << manip::jsonText(out, 2) << "\n";
}

// Every write to stdout is checked once, at the end: a full disk or a closed stdout is an
// error, not a silent success.
int withCheckedOutput(int status) {
  std::cout.flush();
  if (std::cout.fail() || std::fflush(stdout) != 0 || std::ferror(stdout)) {
    std::fprintf(stderr, "error: cannot write to standard output: %s\n", std::strerror(errno));
    return kOutputOrInternal;
  }
  return status;
}

int runCommand(const std::string& command, const std::vector<std::string>& args) {
  if (wantsHelp(args)) {
    std::cout << kUsage;
    return kOk;
  }
  if (command == "plugins") return listPlugins(args);
  if (command == "check-config") return checkConfig(args);
  if (command == "plan") return planOrRun(args, false);
  if (command == "run") return planOrRun(args, true);
  std::cerr << "manip: unknown command '" << command << "'\n" << kUsage;
  return kBadInput;
}

}  // namespace

// The image commands are manip-vision's, beside this program: `manip` itself never maps OpenCV,
// which would cost every plan its start-up.
int runVisionTool(char** argv) {
  std::error_code error;
  const std::filesystem::path self = std::filesystem::canonical("/proc/self/exe", error);
  if (error) {  // never a relative name: that would run whatever the current folder holds
    std::cerr << "manip " << argv[1] << ": cannot find this program's folder: " << error.message()
              << "\n";
    return kOutputOrInternal;
  }
  const std::string tool = (self.parent_path() / "manip-vision").string();
  argv[0] = const_cast<char*>(tool.c_str());  // NOLINT: execv's signature
  execv(tool.c_str(), argv);
  const int why = errno;
  std::cerr << "manip " << argv[1] << ": cannot run " << tool << ": " << std::strerror(why) << "\n";
  return kOutputOrInternal;
}

int main(int argc, char** argv) {
  if (argc >= 2 &&
      (std::string(argv[1]) == "read-board" || std::string(argv[1]) == "calibrate-camera"))
    return runVisionTool(argv);
  if (argc < 2 || std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h") {
    std::cerr << kUsage;
    return argc < 2 ? kBadInput : kOk;
  }
  const std::string command = argv[1];
  const std::vector<std::string> args(argv + 2, argv + argc);
  const bool json = (command == "plan" || command == "run") &&
                    std::find(args.begin(), args.end(), "--json") != args.end();
  const auto badInput = [&](const std::string& message) {
    std::cerr << message << "\n";
    if (json) printInputError(message);
    return withCheckedOutput(kBadInput);
  };
  try {
    return withCheckedOutput(runCommand(command, args));
  } catch (const po::error& e) {
    return badInput("manip " + command + ": " + e.what());
  } catch (const manip::Error& e) {
    return badInput(std::string("error: ") + e.what());
  } catch (const std::bad_alloc&) {
    std::cerr << "error: out of memory\n";
    return kOutputOrInternal;
  } catch (const std::exception& e) {
    std::cerr << "internal error: " << e.what() << " (please report it, with the command)\n";
    return kOutputOrInternal;
  }
}

// The `manip` command line (spec/formats.md): plugins, check-config, plan, run.
// Exit status: 0 success, 1 the request failed, 2 bad input.
#include <boost/program_options.hpp>
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include "manip/plugin_loader.hpp"
#include "manip/robot.hpp"

namespace po = boost::program_options;

namespace {

constexpr int kOk = 0;
constexpr int kBadInput = 2;

const char* kUsage =
    "usage: manip <command> [options]\n"
    "commands:\n"
    "  plugins [--config CFG]     list the plugins found, with role, name, API version, library\n"
    "  check-config CFG           load a robot config and every plugin it names\n";

int listPlugins(const std::vector<std::string>& args) {
  po::options_description options("manip plugins");
  options.add_options()("config", po::value<std::string>(), "robot config whose plugin_paths to search");
  po::variables_map vm;
  po::store(po::command_line_parser(args).options(options).run(), vm);
  std::vector<std::string> extra;
  if (vm.count("config")) extra = manip::RobotConfig::load(vm["config"].as<std::string>()).plugin_paths;
  const manip::PluginLoader loader(extra);
  const manip::PluginScan scan = loader.scan();
  std::printf("%-18s %-22s %-4s %s\n", "ROLE", "NAME", "API", "LIBRARY");
  for (const auto& role : manip::pluginRoles())
    for (const auto& p : scan.plugins)
      if (p.role == role)
        std::printf("%-18s %-22s %-4d %s\n", p.role.c_str(), p.name.c_str(), p.api_version, p.library.c_str());
  for (const auto& p : scan.plugins) {
    const auto& roles = manip::pluginRoles();
    if (std::find(roles.begin(), roles.end(), p.role) == roles.end())
      std::printf("%-18s %-22s %-4d %s  (unknown role)\n", p.role.c_str(), p.name.c_str(), p.api_version, p.library.c_str());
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

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h") {
    std::cerr << kUsage;
    return argc < 2 ? kBadInput : kOk;
  }
  const std::string command = argv[1];
  const std::vector<std::string> args(argv + 2, argv + argc);
  try {
    if (command == "plugins") return listPlugins(args);
    if (command == "check-config") return checkConfig(args);
    std::cerr << "manip: unknown command '" << command << "'\n" << kUsage;
    return kBadInput;
  } catch (const po::error& e) {
    std::cerr << "manip " << command << ": " << e.what() << "\n";
    return kBadInput;
  } catch (const manip::Error& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kBadInput;
  }
}

#include "bench_setup.hpp"

#include <iostream>
#include <set>

#include "manip/plugin_params.hpp"
#include "test_support.hpp"

namespace manip::bench {
namespace fs = std::filesystem;
namespace {

std::string trim(const std::string& text) {
  const size_t begin = text.find_first_not_of(" \t");
  if (begin == std::string::npos) return "";
  return text.substr(begin, text.find_last_not_of(" \t") - begin + 1);
}

// Parses item[begin, end) where it stands (blanks before it), so that the marks of the node,
// and so the columns of any message about it, point into the item as the user wrote it.
YAML::Node parseAt(const std::string& item, size_t begin, size_t end, const std::string& source) {
  return loadYamlText(std::string(begin, ' ') + item.substr(begin, end - begin), source);
}

YAML::Node nameAt(const std::string& item, size_t begin, size_t end, const std::string& source) {
  if (begin >= end)
    throw ConfigError(source, 1, static_cast<int>(begin) + 1, "a name is missing here");
  const YAML::Node name = parseAt(item, begin, end, source);
  if (!name.IsScalar() || name.Scalar().empty())
    failAt(source, name, "'" + item.substr(begin, end - begin) + "' is not a name");
  return name;
}

// The name a collision world's rows get: the short form where there is one.
std::string shortName(const std::string& plugin) {
  for (const std::string name : {"sat2d", "bullet", "fcl"})
    if (plugin == name + "_collision") return name;
  return plugin;
}

// The plane checker is not the code under test when another world is benchmarked. It cannot
// represent a spatial arm (joints that do not turn about z, meshes): there the paths of one 3-D
// checker are re-checked by the other, Bullet's by FCL and everyone else's by Bullet.
std::unique_ptr<CollisionWorld> recheckWorld(const Robot& robot) {
  const std::string used = robot.pluginName("collision_world");
  if (robot.arm().planarChain()) {
    try {
      return test::makePlugin<CollisionWorld>("sat2d_collision", "{}", nullptr, &robot.arm());
    } catch (const Error& e) {
      std::cerr << "manip-bench: re-checking with bullet_collision (" << e.what() << ")\n";
      return test::makePlugin<CollisionWorld>("bullet_collision", "{}", nullptr, &robot.arm());
    }
  }
  const std::string other = used == "bullet_collision" ? "fcl_collision" : "bullet_collision";
  return test::makePlugin<CollisionWorld>(other, "{}", nullptr, &robot.arm());
}

// The data sheet's carrying rule where the setup has the c-bracket constraint, with the bound
// the config gives it (a config may tighten or loosen it; its paths are judged by that).
std::optional<check::PushRule> recheckRule(const Robot& robot) {
  if (robot.pluginName("motion_constraint") != "cbracket") return std::nullopt;
  check::PushRule rule;
  const YAML::Node& entry = robot.config().roles.at("motion_constraint").node;
  if (const YAML::Node bound = entry["max_deviation"]) rule.max_deviation = bound.as<double>();
  return rule;
}

}  // namespace

std::vector<std::string> splitList(const std::string& list) {
  std::vector<std::string> items;
  std::string item;
  int depth = 0;
  for (const char c : list) {
    depth += (c == '{' || c == '[') - (c == '}' || c == ']');
    if (c == ',' && depth <= 0) {
      items.push_back(item);
      item.clear();
    } else {
      item += c;
    }
  }
  items.push_back(item);
  std::vector<std::string> kept;
  for (const auto& text : items)
    if (!trim(text).empty()) kept.push_back(trim(text));
  return kept;
}

Choice parseChoice(const std::string& written, const std::string& option, const std::string& role) {
  const std::string item = trim(written);
  const std::string source = option + " '" + item + "'";
  const size_t brace = std::min(item.find('{'), item.size());
  YAML::Node node = brace < item.size() ? parseAt(item, brace, item.size(), source)
                                        : YAML::Node(YAML::NodeType::Map);
  if (!node.IsMap())
    failAt(source, node, "the parameters must be one YAML flow mapping, like {key: value}");
  if (const YAML::Node& given = node; given["plugin"])
    failAt(source, given["plugin"], "the plugin is named before the braces, not by 'plugin'");
  if (brace == 0) failAt(source, node, "no plugin name before the parameters");
  size_t name_end = brace;
  if (role == "planner" && item.starts_with("ompl:")) {
    name_end = 4;
    if (const YAML::Node& given = node; given["planner"])
      failAt(source, given["planner"], "the OMPL planner is named twice");
    node["planner"] = nameAt(item, 5, brace, source);
  }
  YAML::Node plugin = nameAt(item, 0, name_end, source);
  const std::string name = plugin.Scalar();
  // Assigning a value keeps the node's mark: a message about the plugin still points here.
  if (role == "planner" && name == "native") plugin = "rrt_connect";
  if (role == "collision_world" && (name == "sat2d" || name == "bullet" || name == "fcl"))
    plugin = name + "_collision";
  node["plugin"] = plugin;
  return Choice{item, RoleEntry{plugin.Scalar(), node, source}};
}

std::vector<Setup> makeSetups(const std::string& config_file,
                              const std::vector<std::string>& planners,
                              const std::vector<std::string>& collisions,
                              const GrasperOptions& options) {
  const RobotConfig base = RobotConfig::load(config_file);
  auto parseAll = [](const std::vector<std::string>& items, const std::string& option,
                     const std::string& role) {
    std::vector<Choice> choices;
    std::set<std::string> seen;
    for (const auto& item : items) {
      if (!seen.insert(item).second)
        throw Error(option + ": '" + item + "' is listed twice (its runs would share one row)");
      choices.push_back(parseChoice(item, option, role));
    }
    return choices;
  };
  std::vector<Choice> worlds = parseAll(collisions, "--collision", "collision_world");
  if (worlds.empty()) {
    const RoleEntry& own = base.roles.at("collision_world");
    worlds.push_back(Choice{shortName(own.plugin), own});
  }
  const std::vector<Choice> planner_choices = parseAll(planners, "--planners", "planner");
  if (planner_choices.empty()) throw Error("--planners names no planner");

  std::vector<Setup> setups;
  for (const Choice& world : worlds)
    for (const Choice& planner : planner_choices) {
      RobotConfig config = base;
      config.roles["collision_world"] = world.entry;
      config.roles["planner"] = planner.entry;
      Setup setup;
      setup.name = planner.name + "/" + world.name;
      setup.robot = Robot::create(std::move(config), RobotUse::planning);
      setup.grasper = std::make_unique<Grasper>(*setup.robot, options);
      setup.recheck_world = recheckWorld(*setup.robot);
      setup.recheck_rule = recheckRule(*setup.robot);
      setups.push_back(std::move(setup));
    }
  return setups;
}

fs::path dataDir() {
  const fs::path program_dir = fs::canonical("/proc/self/exe").parent_path();
  std::error_code ignored;
  if (fs::equivalent(program_dir, fs::path(MANIP_BINARY_DIR) / "bin", ignored))
    return MANIP_SOURCE_DIR;
  return (program_dir / MANIP_DATA_FROM_BINDIR).lexically_normal();
}

}  // namespace manip::bench

#include "manip/config.hpp"

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "manip/plugin_loader.hpp"
#include "manip/plugin_params.hpp"

namespace manip {
namespace {

void rejectDuplicateKeys(const std::string& file, const YAML::Node& node) {
  if (node.IsMap()) {
    std::set<std::string> seen;
    for (const auto& entry : node) {
      if (!seen.insert(entry.first.Scalar()).second)
        failAt(file, entry.first, "duplicate key '" + entry.first.Scalar() + "'");
      rejectDuplicateKeys(file, entry.second);
    }
  } else if (node.IsSequence()) {
    for (const auto& item : node) rejectDuplicateKeys(file, item);
  }
}

void requireMap(const std::string& file, const YAML::Node& node, const std::string& what) {
  if (!node.IsMap()) failAt(file, node, what + " must be a mapping");
}

void rejectUnknownKeys(const std::string& file, const YAML::Node& map,
                       const std::set<std::string>& known, const std::string& section) {
  for (const auto& entry : map) {
    const std::string key = entry.first.Scalar();
    if (!known.contains(key)) {
      std::string list;
      for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
      failAt(file, entry.first,
             "unknown key '" + key + "' in " + section + " (expected one of: " + list + ")");
    }
  }
}

std::string requireString(const std::string& file, const YAML::Node& map, const std::string& key,
                          const std::string& section) {
  const YAML::Node value = map[key];
  if (!value) failAt(file, map, section + ": missing required key '" + key + "'");
  if (!value.IsScalar() || value.Scalar().empty())
    failAt(file, value, section + ": '" + key + "' must be a non-empty string");
  return value.Scalar();
}

std::string resolve(const std::string& config_file, const std::string& path) {
  const std::filesystem::path p(path);
  if (p.is_absolute()) return p.lexically_normal().string();
  return (std::filesystem::absolute(std::filesystem::path(config_file).parent_path()) / p)
      .lexically_normal()
      .string();
}

}  // namespace

YAML::Node loadYamlFile(const std::string& path) {
  std::ifstream in(path);
  if (!std::filesystem::is_regular_file(path) || !in)
    throw ConfigError(path, 0, 0, "cannot open file (does it exist and is it readable?)");
  std::stringstream text;
  text << in.rdbuf();
  YAML::Node root;
  try {
    root = YAML::Load(text.str());
  } catch (const YAML::ParserException& e) {
    throw ConfigError(path, e.mark.line + 1, e.mark.column + 1, "invalid YAML: " + e.msg);
  }
  rejectDuplicateKeys(path, root);
  return root;
}

RobotConfig RobotConfig::load(const std::string& path) {
  const YAML::Node root = loadYamlFile(path);
  if (!root || root.IsNull()) throw ConfigError(path, 1, 1, "the config file is empty");
  requireMap(path, root, "the config file");
  rejectUnknownKeys(path, root, {"robot", "plugin_paths", "plugins"}, "the config file");

  RobotConfig config;
  config.file = path;

  const YAML::Node robot = root["robot"];
  if (!robot) failAt(path, root, "missing required section 'robot'");
  requireMap(path, robot, "'robot'");
  rejectUnknownKeys(path, robot, {"urdf", "base_link", "tool_link"}, "'robot'");
  config.robot.urdf = resolve(path, requireString(path, robot, "urdf", "robot"));
  if (!std::filesystem::is_regular_file(config.robot.urdf))
    failAt(path, robot["urdf"], "robot description not found: " + config.robot.urdf);
  config.robot.base_link = requireString(path, robot, "base_link", "robot");
  config.robot.tool_link = requireString(path, robot, "tool_link", "robot");

  if (const YAML::Node paths = root["plugin_paths"]) {
    if (!paths.IsSequence() && !paths.IsNull())
      failAt(path, paths, "'plugin_paths' must be a list of folders");
    for (const auto& item : paths) {
      if (!item.IsScalar()) failAt(path, item, "'plugin_paths' entries must be strings");
      config.plugin_paths.push_back(resolve(path, item.Scalar()));
    }
  }

  const YAML::Node plugins = root["plugins"];
  if (!plugins) failAt(path, root, "missing required section 'plugins'");
  requireMap(path, plugins, "'plugins'");
  const auto& roles = pluginRoles();
  rejectUnknownKeys(path, plugins, std::set<std::string>(roles.begin(), roles.end()), "'plugins'");
  for (const auto& entry : plugins) {
    const std::string role = entry.first.Scalar();
    const YAML::Node node = entry.second;
    if (!node.IsMap())
      failAt(path, node, "plugins." + role + " must be a mapping like { plugin: NAME }");
    config.roles[role] = RoleEntry{requireString(path, node, "plugin", "plugins." + role), node};
  }
  for (const std::string required : {"arm_model", "ik_solver", "collision_world", "planner"}) {
    if (!config.roles.contains(required))
      failAt(path, plugins, "missing required role '" + required + "' in 'plugins'");
  }
  return config;
}

}  // namespace manip

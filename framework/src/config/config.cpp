#include "manip/config.hpp"

#include <filesystem>
#include <set>

#include "manip/plugin_loader.hpp"
#include "yaml_reader.hpp"

namespace manip {

RobotConfig RobotConfig::load(const std::string& path) {
  const YamlReader r(path);
  const YAML::Node root = r.load();
  if (!root || root.IsNull()) throw ConfigError(path, 1, 1, "the config file is empty");
  r.rejectUnknownKeys(root, {"robot", "plugin_paths", "plugins", "grasper"}, "the config file");

  RobotConfig config;
  config.file = path;

  const YAML::Node robot = root["robot"];
  if (!robot) r.fail(root, "missing required section 'robot'");
  r.rejectUnknownKeys(robot, {"urdf", "base_link", "tool_link"}, "'robot'");
  const auto requireText = [&](const YAML::Node& map, const std::string& key,
                               const std::string& section) {
    return r.text(r.required(map, key, section), section + ": '" + key + "'");
  };
  config.robot.urdf = r.resolvePath(requireText(robot, "urdf", "robot"));
  std::error_code error;  // a path the system refuses (too long, say) is "not found" too
  if (!std::filesystem::is_regular_file(config.robot.urdf, error))
    r.fail(robot["urdf"], "robot description not found: " + config.robot.urdf);
  config.robot.base_link = requireText(robot, "base_link", "robot");
  config.robot.tool_link = requireText(robot, "tool_link", "robot");

  if (const YAML::Node paths = root["plugin_paths"]) {
    if (!paths.IsSequence() && !paths.IsNull())
      r.fail(paths, "'plugin_paths' must be a list of folders");
    for (const auto& item : paths) {
      if (!item.IsScalar()) r.fail(item, "'plugin_paths' entries must be strings");
      const std::string folder = r.resolvePath(item.Scalar());
      // A folder that is not one would be searched for nothing, and the plugin reported missing.
      std::error_code error;
      if (!std::filesystem::is_directory(folder, error))
        r.fail(item, "plugin_paths entry '" + item.Scalar() + "' (" + folder + ") is not a folder" +
                         (error ? ": " + error.message() : ""));
      config.plugin_paths.push_back(folder);
    }
  }

  const YAML::Node plugins = root["plugins"];
  if (!plugins) r.fail(root, "missing required section 'plugins'");
  const auto& roles = pluginRoles();
  r.rejectUnknownKeys(plugins, std::set<std::string>(roles.begin(), roles.end()), "'plugins'");
  for (const auto& entry : plugins) {
    const std::string role = entry.first.Scalar();
    const YAML::Node node = entry.second;
    if (!node.IsMap()) r.fail(node, "plugins." + role + " must be a mapping like { plugin: NAME }");
    config.roles[role] = RoleEntry{requireText(node, "plugin", "plugins." + role), node, path};
  }
  for (const std::string required : {"arm_model", "ik_solver", "collision_world", "planner"}) {
    if (!config.roles.contains(required))
      r.fail(plugins, "missing required role '" + required + "' in 'plugins'");
  }
  if (const YAML::Node grasper = root["grasper"]) {
    if (!grasper.IsMap() && !grasper.IsNull())
      r.fail(grasper, "'grasper' must be a mapping of the Grasper's parameters");
    config.grasper = grasper;
  }
  return config;
}

}  // namespace manip

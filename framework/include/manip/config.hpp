// The robot config file (spec/formats.md): which plugin plays each role, and the robot
// description they share. Relative paths resolve against the config file's folder.
#pragma once

#include <yaml-cpp/yaml.h>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "manip/types.hpp"

namespace manip {

struct RobotDescription {
  std::string urdf;  // absolute path
  std::string base_link;
  std::string tool_link;
};

struct RoleEntry {
  std::string plugin;  // a plugin name or a library path
  YAML::Node node;     // the whole entry; the plugin reads its keys other than `plugin`
  // Where `node` was read, for messages: the config file (relative paths in the entry resolve
  // against its folder), or what a program parsed it from (manip-bench's "--planners 'ompl{}'").
  std::string source;
};

struct RobotConfig {
  std::string file;  // as given
  RobotDescription robot;
  std::vector<std::string> plugin_paths;  // resolved
  std::map<std::string, RoleEntry> roles;
  YAML::Node grasper;  // the optional `grasper` section (GrasperOptions::fromConfig reads it)

  // Throws ConfigError (file:line:column) for bad YAML, unknown or duplicate keys, wrong types,
  // missing required roles, and files that do not exist.
  static RobotConfig load(const std::string& path);
};

// Reads a whole YAML file; a parse error becomes a ConfigError at its line. Duplicate keys in
// any mapping are rejected (yaml-cpp keeps the last one silently).
YAML::Node loadYamlFile(const std::string& path);
// The same checks for YAML given as text (a command-line value); `source` names it in messages.
YAML::Node loadYamlText(const std::string& text, const std::string& source);

}  // namespace manip

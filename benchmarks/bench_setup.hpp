// What manip-bench compares: robots made from one config (--config), each with the planner and
// the collision world of one command-line choice put in its roles. The framework's loader
// creates them (Robot::create), so any plugin it finds can be compared by name, and a bad name
// or parameter gets the loader's own message.
#pragma once

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "manip/check/push_rule.hpp"
#include "manip/config.hpp"
#include "manip/grasper.hpp"

namespace manip::bench {

// One item of --planners or --collision: a plugin name or short form, optionally followed by
// the plugin's parameters as a YAML flow mapping, e.g. "ompl{planner: BiTRRT}".
struct Choice {
  std::string name;  // the item as written: it names the rows
  RoleEntry entry;
};

// Splits a comma list, but not inside braces or brackets: "a{x: 1, y: 2},b" is two items.
std::vector<std::string> splitList(const std::string& list);

// Short forms: planners "native" (rrt_connect) and "ompl:NAME" ({plugin: ompl, planner: NAME});
// collision worlds "sat2d" and "bullet" (sat2d_collision, bullet_collision). `option` names the
// command-line option in messages.
Choice parseChoice(const std::string& item, const std::string& option, const std::string& role);

struct Setup {
  std::string name;  // "planner/collision", from the choices as written
  std::unique_ptr<Robot> robot;
  std::unique_ptr<Grasper> grasper;
  // The independent re-check: an empty world of its own, and the carrying rule if the setup
  // has the c-bracket constraint.
  std::unique_ptr<CollisionWorld> recheck_world;
  std::optional<check::PushRule> recheck_rule;
};

// Every collision world (the config's own when `collisions` is empty) with every planner.
std::vector<Setup> makeSetups(const std::string& config_file,
                              const std::vector<std::string>& planners,
                              const std::vector<std::string>& collisions,
                              const GrasperOptions& options);

// Where the default config and scenarios are: the source tree for the build tree's program,
// <prefix>/share/manip for an installed one (found from the program's own place, as the loader
// finds the installed plugins, so the prefix can move).
std::filesystem::path dataDir();

}  // namespace manip::bench

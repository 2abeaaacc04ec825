#include "manip/robot.hpp"

#include <utility>

#include "manip/grasper.hpp"
#include "manip/plugin_loader.hpp"
#include "manip/plugin_params.hpp"

namespace manip {
namespace {

template <typename Role>
std::unique_ptr<Role> createRole(const PluginLoader& loader, const RobotConfig& config,
                                 PluginContext base) {
  const auto found = config.roles.find(Role::kRole);
  if (found == config.roles.end()) return nullptr;
  const RoleEntry& entry = found->second;
  const std::string& source = entry.source.empty() ? config.file : entry.source;
  PluginParams params(entry.node, source, std::string(Role::kRole) + " '" + entry.plugin + "'",
                      {"plugin"});
  PluginContext context{params, base.robot, base.arm, base.ik, base.actuator};
  try {
    return loader.create<Role>(entry.plugin, context);
  } catch (const ConfigError&) {
    throw;  // already points at the offending key
  } catch (const Error& e) {
    failAt(source, entry.node["plugin"], std::string(Role::kRole) + ": " + e.what());
  }
}

}  // namespace

std::unique_ptr<Robot> Robot::load(const std::string& config_path, RobotUse use) {
  return create(RobotConfig::load(config_path), use);
}

std::unique_ptr<Robot> Robot::create(RobotConfig loaded, RobotUse use) {
  auto robot = std::make_unique<Robot>();
  robot->config_ = std::move(loaded);
  const RobotConfig& config = robot->config_;
  const PluginLoader loader(config.plugin_paths);

  PluginParams no_params(YAML::Node(), config.file, "");
  PluginContext context{no_params, &config.robot, nullptr, nullptr};
  robot->arm_ = createRole<ArmModel>(loader, config, context);
  context.arm = robot->arm_.get();
  robot->ik_ = createRole<IkSolver>(loader, config, context);
  context.ik = robot->ik_.get();
  robot->world_ = createRole<CollisionWorld>(loader, config, context);
  robot->constraint_ = createRole<MotionConstraint>(loader, config, context);
  robot->planner_ = createRole<Planner>(loader, config, context);
  GrasperOptions::fromConfig(config);  // its errors now, as the plugins' are
  if (use == RobotUse::planning) return robot;
  robot->actuator_ = createRole<Actuator>(loader, config, context);
  context.actuator = robot->actuator_.get();
  robot->camera_ = createRole<Camera>(loader, config, context);
  return robot;
}

std::string Robot::pluginName(const std::string& role) const {
  const auto found = config_.roles.find(role);
  return found == config_.roles.end() ? "" : found->second.plugin;
}

}  // namespace manip

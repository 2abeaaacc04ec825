#include "manip/plugin_loader.hpp"
#include "match.hpp"

namespace tictactoe {

std::unique_ptr<manip::CollisionWorld> recheckWorld(const manip::Robot& robot) {
  manip::PluginParams params(YAML::Load("{}"), "tictactoe --recheck", "sat2d_collision");
  manip::PluginContext context{params, &robot.config().robot, &robot.arm()};
  return manip::PluginLoader(robot.config().plugin_paths)
      .create<manip::CollisionWorld>("sat2d_collision", context);
}

}  // namespace tictactoe

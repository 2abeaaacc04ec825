#include "manip/check/path_recheck.hpp"

#include "manip/plugin_loader.hpp"
#include "match.hpp"

namespace tictactoe {

std::unique_ptr<manip::CollisionWorld> recheckWorld(const manip::Robot& robot) {
  manip::PluginParams params(YAML::Load("{}"), "tictactoe --recheck", "sat2d_collision");
  manip::PluginContext context{params, &robot.config().robot, &robot.arm()};
  return manip::PluginLoader(robot.config().plugin_paths)
      .create<manip::CollisionWorld>("sat2d_collision", context);
}

std::vector<std::string> recheckMove(const manip::ArmModel& arm, const manip::CollisionWorld& empty,
                                     const manip::Scene& table, const manip::Request& request,
                                     const manip::GraspResult& result) {
  return manip::check::recheckResult(arm, empty, table, request, result, 0.0005);
}

}  // namespace tictactoe

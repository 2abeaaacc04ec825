#include "manip/check/path_recheck.hpp"

#include "manip/plugin_loader.hpp"
#include "match.hpp"

namespace tictactoe {

std::vector<std::string> recheckMove(const manip::Robot& robot, const manip::Scene& table,
                                     const manip::Request& request,
                                     const manip::GraspResult& result) {
  // The plane checker with no padding, whatever the robot plans with: a path that touches
  // nothing passes.
  manip::PluginParams params(YAML::Load("{}"), "tictactoe --recheck", "sat2d_collision");
  manip::PluginContext context{params, &robot.config().robot, &robot.arm()};
  const auto world = manip::PluginLoader(robot.config().plugin_paths)
                         .create<manip::CollisionWorld>("sat2d_collision", context);
  for (const auto& object : table.objects) world->addObject(object.spec);
  return manip::check::recheckResult(robot.arm(), *world, request, result, 0.0005);
}

}  // namespace tictactoe

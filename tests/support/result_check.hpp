// Re-checks every phase of a Grasper result in an unpadded copy of the scene at 10x the
// planner's resolution, the scene changing as the phases move objects: a deliver phase with
// its object attached and judged by the exact push rule, every other phase collision-free
// among the objects where they are at that moment.
#pragma once

#include <gtest/gtest.h>

#include "manip/grasper.hpp"
#include "path_check.hpp"
#include "test_support.hpp"

namespace manip::test {

inline void recheckResult(const Robot& robot, const Scene& scene, const Request& request,
                          const GraspResult& result) {
  auto world = makePlugin<CollisionWorld>("sat2d_collision", "{}", nullptr, &robot.arm());
  for (const auto& o : scene.objects) world->addObject(o.spec);
  for (const Phase& phase : result.phases) {
    if (phase.name == "sweep") continue;  // the swing pushes pieces on purpose
    const std::string& object = phase.object.empty() ? request.object : phase.object;
    std::optional<BracketRule> rule;
    if (phase.name == "deliver") {
      world->setObjectMode(object, ObjectMode::attached, phase.path.front());
      rule = BracketRule{};
    }
    const auto problem = recheckPath(robot.arm(), *world, phase.path, 0.0005, rule);
    EXPECT_FALSE(problem.has_value()) << object << " " << phase.name << ": " << *problem;
    // Released where it was carried to: the next phases see it there.
    if (phase.name == "deliver")
      world->setObjectMode(object, ObjectMode::obstacle, phase.path.back());
  }
}

}  // namespace manip::test

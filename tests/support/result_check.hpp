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
  const auto empty = makePlugin<CollisionWorld>("sat2d_collision", "{}", nullptr, &robot.arm());
  for (const std::string& problem :
       check::recheckResult(robot.arm(), *empty, scene, request, result, 0.0005))
    ADD_FAILURE() << problem;
}

}  // namespace manip::test

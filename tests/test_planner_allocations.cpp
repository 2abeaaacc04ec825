// The native planner's search loop allocates nothing: a warm planner makes the same number of
// heap allocations for 500 iterations as for 4000 on a problem it cannot solve. Every
// allocation in this process is counted by replacing the global operator new.
#include <gtest/gtest.h>
#include <atomic>
#include <cstdlib>
#include <new>

#include "manip/motion_constraint.hpp"
#include "manip/planner.hpp"
#include "scenes.hpp"
#include "test_support.hpp"

namespace {
std::atomic<long> allocations{0};
}

// These replace the global allocation functions with counting ones built on malloc and free.
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"

void* operator new(std::size_t size) {
  ++allocations;
  if (void* p = std::malloc(size ? size : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace manip {
namespace {

TEST(NativePlannerAllocations, NoneAnIterationOnceWarm) {
  const auto arm = test::loadArm();
  const auto ik = test::makePlugin<IkSolver>("planar3_analytic_ik", "{}", nullptr, arm.get());
  const auto constraint =
      test::makePlugin<MotionConstraint>("cbracket", "{}", nullptr, arm.get(), ik.get());
  const auto world = test::makePlugin<CollisionWorld>("sat2d_collision", "{}", nullptr, arm.get());
  const auto planner = test::makePlugin<Planner>("rrt_connect", "{}", nullptr, arm.get(), ik.get());
  // The hand inside a ring of pieces, the forearm through a gap narrower than the bracket's
  // back plate: the goal is valid but unreachable, so every query runs out of iterations.
  IkSolutions solutions;
  ik->solve({0.30, -0.10, -0.3}, solutions);
  ASSERT_GT(solutions.count, 0);
  const JointVector goal = solutions.q[0];
  const Eigen::Vector3d centre = arm->toolFrame(goal) * Eigen::Vector3d(-0.035, 0, 0);
  for (int k = 0; k < 24; ++k) {
    const double a = k * 2 * M_PI / 24;
    world->addObject(test::gamePiece("cage" + std::to_string(k), centre.x() + 0.085 * std::cos(a),
                                     centre.y() + 0.085 * std::sin(a)));
    if (world->inCollision(goal)) world->removeObject("cage" + std::to_string(k));
  }
  PlanningProblem problem;
  problem.start = JointVector::Zero(3);
  problem.start << 1.5, 0.0, 0.0;
  problem.goals = {goal};
  problem.world = world.get();
  problem.parameters.time_limit = 100.0;

  auto allocationsFor = [&](int iterations) {
    problem.parameters.max_iterations = iterations;
    const long before = allocations.load();
    const PlanningResult result = planner->plan(problem);
    const long count = allocations.load() - before;
    EXPECT_EQ(result.status, PlanStatus::iteration_limit) << result.message;
    EXPECT_EQ(result.statistics.iterations, iterations);
    return count;
  };
  allocationsFor(4000);  // grows the trees to their size
  const long few = allocationsFor(500);
  const long many = allocationsFor(4000);
  EXPECT_EQ(few, many) << "allocations grew with the number of iterations";
  EXPECT_LT(many, 20) << "a warm query should allocate only for its result";
  std::printf("heap allocations per query: %ld (500 iterations), %ld (4000 iterations)\n", few,
              many);
}

}  // namespace
}  // namespace manip

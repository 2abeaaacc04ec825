// A planning problem's budget as an OMPL termination condition: its time limit, its
// max_iterations (counted as evaluations of the condition, which OMPL's planners make once an
// iteration) and the caller's cancel flag. A plain condition, not solve(seconds), which would
// start a polling thread on every call.
#pragma once

#include <ompl/base/PlannerTerminationCondition.h>

#include <chrono>
#include <string>

#include "manip/motion_validator.hpp"
#include "manip/planner.hpp"

namespace manip::ompl_planner {

class Budget {
 public:
  using Clock = std::chrono::steady_clock;

  Budget(const PlanningProblem& problem, Clock::time_point started)
      : deadline_(started + std::chrono::duration_cast<Clock::duration>(
                                std::chrono::duration<double>(problem.parameters.time_limit))),
        condition_([this, &problem] {
          if (++evaluations_ > problem.parameters.max_iterations) out_of_iterations_ = true;
          return out_of_iterations_ || Clock::now() > deadline_ ||
                 (problem.cancel && problem.cancel->load());
        }) {}
  Budget(const Budget&) = delete;
  Budget& operator=(const Budget&) = delete;

  const ompl::base::PlannerTerminationCondition& condition() const { return condition_; }
  Clock::time_point deadline() const { return deadline_; }
  int evaluations() const { return evaluations_; }
  bool outOfIterations() const { return out_of_iterations_; }

 private:
  Clock::time_point deadline_;
  int evaluations_ = 0;
  bool out_of_iterations_ = false;
  ompl::base::PlannerTerminationCondition condition_;
};

// Ends a query's result with `status` and `message`: the validator's collision checks and the
// time since `started`, less the smoothing.
inline PlanningResult& finishResult(PlanningResult& result, const MotionValidator& validator,
                                    Budget::Clock::time_point started, PlanStatus status,
                                    std::string message) {
  result.status = status;
  result.message = std::move(message);
  result.statistics.collision_checks = validator.collisionChecks();
  result.statistics.planning_time =
      std::chrono::duration<double>(Budget::Clock::now() - started).count() -
      result.statistics.smoothing_time;
  return result;
}

}  // namespace manip::ompl_planner

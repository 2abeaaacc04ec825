// The smallest useful planner plugin: the straight motion to the first goal that can be reached
// that way, checked with the framework's MotionValidator (limits, collisions, and with a
// motion constraint the motion it steers). It finds no way around anything.
#include <manip/motion_validator.hpp>
#include <manip/planner.hpp>
#include <string>
#include <utility>

class HelloPlanner : public manip::Planner {
 public:
  explicit HelloPlanner(manip::PluginContext& context)
      : arm_(context.arm), greeting_(context.params.text("greeting", "hello")) {
    if (!arm_) throw manip::Error("hello_planner needs an arm_model");
  }

  manip::PlanningResult plan(const manip::PlanningProblem& problem) override {
    if (!problem.world) throw manip::Error("hello_planner: the problem has no collision world");
    const manip::MotionValidator validator(*arm_, *problem.world, problem.constraint,
                                           problem.parameters.check_resolution);
    auto valid = [&](const manip::JointVector& q) {
      return q.size() == arm_->dof() && validator.stateValid(q);
    };
    if (!valid(problem.start))
      return answer(manip::PlanStatus::start_invalid,
                    "the start is outside the limits or in collision");
    bool any_valid_goal = false;
    for (const manip::JointVector& goal : problem.goals) {
      if (problem.cancel && problem.cancel->load())
        return answer(manip::PlanStatus::cancelled, "cancelled");
      if (!valid(goal)) continue;
      any_valid_goal = true;
      manip::Path path{problem.start};
      if (validator.checkMotion(problem.start, goal, &path) == manip::MotionCheck::valid)
        return answer(manip::PlanStatus::solved, greeting_, std::move(path));
    }
    if (!any_valid_goal)
      return answer(manip::PlanStatus::goals_invalid,
                    "no goal is inside the limits and collision-free");
    return answer(manip::PlanStatus::iteration_limit,
                  greeting_ + ": the straight motion to every valid goal is blocked");
  }

 private:
  static manip::PlanningResult answer(manip::PlanStatus status, std::string message,
                                      manip::Path path = {}) {
    manip::PlanningResult result;
    result.status = status;
    result.message = std::move(message);
    result.path = std::move(path);
    return result;
  }

  const manip::ArmModel* arm_;
  std::string greeting_;
};

MANIP_PLUGIN(manip::Planner, "hello_planner", HelloPlanner)

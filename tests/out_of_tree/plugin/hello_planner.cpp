// The smallest useful planner plugin: it answers with the straight line to the first goal.
#include <manip/planner.hpp>

class HelloPlanner : public manip::Planner {
 public:
  explicit HelloPlanner(manip::PluginContext& context)
      : greeting_(context.params.text("greeting", "hello")) {}

  manip::PlanningResult plan(const manip::PlanningProblem& problem) override {
    manip::PlanningResult result;
    result.status = manip::PlanStatus::solved;
    result.path = {problem.start, problem.goals.front()};
    result.message = greeting_;
    return result;
  }

 private:
  std::string greeting_;
};

MANIP_PLUGIN(manip::Planner, "hello_planner", HelloPlanner)

// Role `planner` through OMPL: any of its geometric planners by name (RRTConnect by default),
// held to the same checks as the native planner. The state validity checker and the motion
// validator are the framework's MotionValidator (limits, collisions at the same resolution,
// and with a motion constraint the motion it steers between two states), the goal set is a
// GoalStates, and OMPL's path simplifier runs through the same validator, so a simplified path
// stays constraint-valid; the path returned is expanded into the steered waypoints.
//
// Carrying (a problem with a motion constraint) is searched over the tool's plane pose by
// default (plane_carry.hpp: OMPL's RRT, each motion a forward Dubins path followed by IK).
// With `carrying: joint_space` it is searched by the named planner in joint space instead:
// OMPL's planners extend along straight joint-space lines and measure progress by joint
// distance, and their nearest-neighbour structures need a symmetric metric, so the steering
// cannot replace OMPL's interpolation (tried: RRTConnect's connect loop then circles, since a
// steered motion may first swing away in joint space). Each extension is then a short
// joint-space step whose carried motion is the constraint's steered motion between its ends.
//
// Used as OMPL's best users do: one SimpleSetup and one planner for the plugin's lifetime,
// cleared (not rebuilt) between queries, and a plain termination condition instead of
// solve(seconds), which starts a polling thread on every call.
#include <ompl/base/MotionValidator.h>
#include <ompl/base/goals/GoalStates.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/est/EST.h>
#include <ompl/geometric/planners/kpiece/BKPIECE1.h>
#include <ompl/geometric/planners/kpiece/KPIECE1.h>
#include <ompl/geometric/planners/kpiece/LBKPIECE1.h>
#include <ompl/geometric/planners/prm/LazyPRM.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/geometric/planners/prm/PRMstar.h>
#include <ompl/geometric/planners/rrt/BiTRRT.h>
#include <ompl/geometric/planners/rrt/LazyRRT.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/geometric/planners/rrt/TRRT.h>
#include <ompl/geometric/planners/sbl/SBL.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <map>
#include <mutex>
#include <optional>

#include "budget.hpp"
#include "manip/arm_model.hpp"
#include "manip/motion_validator.hpp"
#include "manip/planner.hpp"
#include "plane_carry.hpp"

namespace manip::ompl_planner {
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;
using Clock = std::chrono::steady_clock;

using PlannerFactory = std::function<ob::PlannerPtr(const ob::SpaceInformationPtr&)>;

template <typename P>
PlannerFactory factory() {
  return [](const ob::SpaceInformationPtr& si) { return std::make_shared<P>(si); };
}

const std::map<std::string, PlannerFactory>& planners() {
  static const std::map<std::string, PlannerFactory> all = {
      {"RRTConnect", factory<og::RRTConnect>()},
      {"RRT", factory<og::RRT>()},
      {"RRTstar", factory<og::RRTstar>()},
      {"BiTRRT", factory<og::BiTRRT>()},
      {"TRRT", factory<og::TRRT>()},
      {"LazyRRT", factory<og::LazyRRT>()},
      {"PRM", factory<og::PRM>()},
      {"PRMstar", factory<og::PRMstar>()},
      {"LazyPRM", factory<og::LazyPRM>()},
      {"KPIECE1", factory<og::KPIECE1>()},
      {"BKPIECE1", factory<og::BKPIECE1>()},
      {"LBKPIECE1", factory<og::LBKPIECE1>()},
      {"EST", factory<og::EST>()},
      {"SBL", factory<og::SBL>()},
  };
  return all;
}

// OMPL's uniform sampler with a per-query seed, so the same seed gives the same samples.
class SeededSampler : public ob::RealVectorStateSampler {
 public:
  SeededSampler(const ob::StateSpace* space, unsigned seed) : RealVectorStateSampler(space) {
    rng_.setLocalSeed(seed);
  }
};

// What an OMPL planner parameter may be set to. OMPL checks little itself: it reads an integer
// from its leading digits ("1e300" is 1), wraps a negative one (PRM's max_nearest_neighbors -1
// reserves until bad_alloc), takes any word but "0" and "false" for true, and throws a plain
// std::runtime_error for a word (or "inf") given for a real.
struct OmplRange {
  enum class Kind { flag, whole, real };
  Kind kind = Kind::real;
  double low = 0.0, high = 0.0;
  bool zero_is_default = false;  // `range` 0: OMPL picks a fifth of the space's extent
};

// The ranges in which the planners work and finish: OMPL's own suggestions where it has them,
// tightened where a value costs memory per state (neighbours, batches, sampling attempts).
const std::map<std::string, OmplRange>& omplRanges() {
  using K = OmplRange::Kind;
  static const std::map<std::string, OmplRange> all = {
      {"range", {K::real, 0.001, 10.0, true}},
      {"goal_bias", {K::real, 0.0, 1.0}},
      {"max_nearest_neighbors", {K::whole, 1, 1000}},
      {"number_sampling_attempts", {K::whole, 1, 100000}},
      {"ordering_batch_size", {K::whole, 1, 1000000}},
      {"prune_threshold", {K::real, 0.0, 1.0}},
      {"rewire_factor", {K::real, 1.0, 2.0}},
      {"cost_threshold", {K::real, 0.0, 1e9}},
      {"frontier_threshold", {K::real, 0.0, 100.0}},
      {"frontier_node_ratio", {K::real, 0.0, 1.0}},
      {"init_temperature", {K::real, 0.001, 1e6}},
      {"temp_change_factor", {K::real, 0.0, 1.0}},
      {"border_fraction", {K::real, 0.0, 1.0}},
      {"failed_expansion_score_factor", {K::real, 0.01, 1.0}},
      {"min_valid_path_fraction", {K::real, 0.0, 1.0}},
  };
  return all;
}

// The range of `key`: from the table, else from OMPL's suggestion ("0,1" for a flag,
// "low:step:high" or "low:high" for a number); none when OMPL suggests none either.
std::optional<OmplRange> omplRangeOf(const std::string& key, const std::string& suggestion) {
  if (const auto known = omplRanges().find(key); known != omplRanges().end()) return known->second;
  if (suggestion == "0,1") return OmplRange{OmplRange::Kind::flag};
  double low = 0.0, step = 0.0, high = 0.0;
  if (std::sscanf(suggestion.c_str(), "%lf:%lf:%lf", &low, &step, &high) == 3 ||
      std::sscanf(suggestion.c_str(), "%lf:%lf", &low, &high) == 2)
    return OmplRange{OmplRange::Kind::real, low, high};
  return std::nullopt;
}

// `digits` 6 for a message, 17 for OMPL (which reads the text back into a double). Not
// PluginParams's numbers: this also writes OMPL's own parameter text, where every digit counts.
std::string shown(double value, int digits = 6) {
  char text[32];
  std::snprintf(text, sizeof text, "%.*g", digits, value);
  return text;
}

// The text to hand OMPL for `node`, checked against `range` (flags as "1" or "0", numbers as
// full-precision decimals); fails at the value otherwise.
std::string checkedOmplValue(const std::string& file, const std::string& planner,
                             const std::string& key, const YAML::Node& node,
                             const std::optional<OmplRange>& range) {
  const std::string what = "OMPL " + planner + " parameter '" + key + "'";
  if (range && range->kind == OmplRange::Kind::flag) {
    bool flag = false;
    if (!node.IsScalar() || !YAML::convert<bool>::decode(node, flag)) {
      if (node.IsScalar() && (node.Scalar() == "0" || node.Scalar() == "1"))
        flag = node.Scalar() == "1";
      else
        failAt(file, node, what + " must be true or false");
    }
    return flag ? "1" : "0";
  }
  double value = 0.0;
  if (!node.IsScalar() || !YAML::convert<double>::decode(node, value) || !std::isfinite(value))
    failAt(file, node, what + " must be a finite number");
  if (!range) return shown(value, 17);
  const bool whole = range->kind == OmplRange::Kind::whole;
  if ((whole && value != std::floor(value)) ||
      !((value >= range->low && value <= range->high) || (range->zero_is_default && value == 0)))
    failAt(file, node,
           what + " must be " + (whole ? "a whole number " : "") + "from " + shown(range->low) +
               " to " + shown(range->high) +
               (range->zero_is_default ? ", or 0 for OMPL's default" : "") + " (got " +
               node.Scalar() + ")");
  return whole ? std::to_string(static_cast<long long>(value)) : shown(value, 17);
}

class OmplPlanner;

void toJointVector(const ob::State* state, int dof, JointVector& q) {
  const auto* values = state->as<ob::RealVectorStateSpace::StateType>()->values;
  q.resize(dof);
  for (int j = 0; j < dof; ++j) q[j] = values[j];
}

// Checks motions with the framework's validator, in the order OMPL asks for them: its
// bidirectional planners ask for goal-tree motions from the new state towards the tree.
class SharedMotionValidator : public ob::MotionValidator {
 public:
  SharedMotionValidator(const ob::SpaceInformationPtr& si,
                        const std::optional<manip::MotionValidator>* current, int dof)
      : ob::MotionValidator(si), current_(current), dof_(dof) {}

  bool checkMotion(const ob::State* s1, const ob::State* s2) const override {
    toJoints(s1, a_);
    toJoints(s2, b_);
    const bool valid = (*current_)->motionValid(a_, b_);
    valid ? ++valid_ : ++invalid_;
    return valid;
  }

  bool checkMotion(const ob::State* s1, const ob::State* s2,
                   std::pair<ob::State*, double>& last_valid) const override {
    toJoints(s1, a_);
    toJoints(s2, b_);
    if ((*current_)->constraint()) {
      // A steered motion is judged whole; the last valid point is not searched for.
      const bool valid = (*current_)->motionValid(a_, b_);
      if (!valid) {
        last_valid.second = 0.0;
        if (last_valid.first) si_->copyState(last_valid.first, s1);
      }
      valid ? ++valid_ : ++invalid_;
      return valid;
    }
    const double longest = (b_ - a_).cwiseAbs().maxCoeff();
    const int steps = std::max(1, static_cast<int>(std::ceil(longest / (*current_)->resolution())));
    JointVector previous = a_;
    for (int k = 1; k <= steps; ++k) {
      const JointVector next = a_ + (b_ - a_) * (static_cast<double>(k) / steps);
      if (!(*current_)->motionValid(previous, next)) {
        last_valid.second = static_cast<double>(k - 1) / steps;
        if (last_valid.first)
          si_->getStateSpace()->interpolate(s1, s2, last_valid.second, last_valid.first);
        ++invalid_;
        return false;
      }
      previous = next;
    }
    ++valid_;
    return true;
  }

  void toJoints(const ob::State* state, JointVector& q) const { toJointVector(state, dof_, q); }

 private:
  const std::optional<manip::MotionValidator>* current_;  // the planner's, set per query
  int dof_;
  mutable JointVector a_, b_;
};

class OmplPlanner : public Planner {
 public:
  explicit OmplPlanner(PluginContext& context) : arm_(context.arm) {
    if (!arm_) throw Error("ompl needs an arm_model");
    // Errors only: the path OMPL returns is re-checked here, so its simplifier's warning that a
    // path "may slightly touch on an invalid region" would only be noise on the caller's stderr.
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    // OMPL seeds every generator it creates from one process-wide seed, random unless set
    // before the first is made; setting it makes a process's sequence of queries repeatable.
    static std::once_flag seeded;
    const int process_seed = context.params.integer("process_seed", 1);
    // OMPL ignores a seed of 0 (with a warning): the runs would differ from process to process.
    if (process_seed < 1)
      context.params.fail("process_seed", "'process_seed' must be at least 1 (got " +
                                              std::to_string(process_seed) + ")");
    std::call_once(seeded,
                   [&] { ompl::RNG::setSeed(static_cast<std::uint_fast32_t>(process_seed)); });
    name_ = context.params.text("planner", "RRTConnect");
    simplify_ = context.params.flag("simplify", true);
    const auto found = planners().find(name_);
    if (found == planners().end()) {
      std::string known;
      for (const auto& [name, make] : planners()) known += (known.empty() ? "" : ", ") + name;
      context.params.fail("planner", "unknown OMPL planner '" + name_ + "' (known: " + known + ")");
    }
    const int dof = arm_->dof();
    auto space = std::make_shared<ob::RealVectorStateSpace>(dof);
    ob::RealVectorBounds bounds(dof);
    for (int j = 0; j < dof; ++j) {
      bounds.setLow(j, arm_->joints()[j].lower);
      bounds.setHigh(j, arm_->joints()[j].upper);
    }
    space->setBounds(bounds);
    space->setStateSamplerAllocator(
        [this](const ob::StateSpace* s) { return std::make_shared<SeededSampler>(s, seed_); });
    setup_ = std::make_unique<og::SimpleSetup>(space);
    const ob::SpaceInformationPtr& si = setup_->getSpaceInformation();
    setup_->setStateValidityChecker([this](const ob::State* state) {
      motion_validator_->toJoints(state, state_);
      return current_->stateValid(state_);
    });
    motion_validator_ = std::make_shared<SharedMotionValidator>(si, &current_, dof);
    si->setMotionValidator(motion_validator_);
    planner_ = found->second(si);
    setPlannerParameters(context.params);
    setup_->setPlanner(planner_);
    const std::string carrying = context.params.text("carrying", "plane");
    if (carrying != "plane" && carrying != "joint_space")
      context.params.fail("carrying",
                          "'carrying' must be plane or joint_space, not '" + carrying + "'");
    plane_carrying_ = carrying == "plane";
    const PlaneCarryParameters carry_parameters = PlaneCarryParameters::read(context.params);
    if (plane_carrying_ && context.ik)
      plane_carry_ = std::make_unique<PlaneCarry>(*arm_, *context.ik, carry_parameters);
  }

  PlanningResult plan(const PlanningProblem& problem) override {
    const auto started = Clock::now();
    PlanningResult result;
    if (!problem.world) throw Error("ompl: the planning problem has no collision world");
    const PlanningParameters& parameters = problem.parameters;
    if (problem.constraint && plane_carrying_ && !plane_carry_)
      throw Error("ompl: carrying: plane needs an ik_solver (or set carrying: joint_space)");
    current_.emplace(*arm_, *problem.world, problem.constraint, parameters.check_resolution);
    const MotionValidator& validator = *current_;
    if (problem.constraint && plane_carry_ && problem.constraint->carrying()) {
      result = plane_carry_->plan(problem, validator);
      current_.reset();
      return result;
    }
    seed_ = parameters.seed;
    setup_->clear();
    // RRT-family planners take the native planner's step as their range; EST, KPIECE and
    // SBL read `range` as a sampling radius and keep OMPL's default unless configured.
    if (name_.find("RRT") != std::string::npos && !explicit_parameters_.contains("range") &&
        planner_->params().hasParam("range"))
      planner_->params().setParam("range", std::to_string(parameters.step_size));
    setup_->setup();

    const ob::SpaceInformationPtr& si = setup_->getSpaceInformation();
    if (!validator.stateValid(problem.start))
      return finish(result, validator, started, PlanStatus::start_invalid,
                    "the start configuration is outside the limits or in collision");
    ob::ScopedState<> start(si);
    toState(problem.start, start.get());
    setup_->setStartState(start);
    auto goals = std::make_shared<ob::GoalStates>(si);
    for (const JointVector& goal : problem.goals) {
      if (goal.size() != arm_->dof() || !validator.stateValid(goal)) continue;
      ob::ScopedState<> state(si);
      toState(goal, state.get());
      goals->addState(state);
    }
    if (goals->getStateCount() == 0)
      return finish(result, validator, started, PlanStatus::goals_invalid,
                    "none of the goals is inside the limits and collision-free");
    setup_->setGoal(goals);

    Budget budget(problem, started);
    const ob::PlannerStatus status = setup_->solve(budget.condition());
    result.statistics.iterations = budget.evaluations();
    if (status != ob::PlannerStatus::EXACT_SOLUTION) {
      if (problem.cancel && problem.cancel->load())
        return finish(result, validator, started, PlanStatus::cancelled, "cancelled");
      if (budget.outOfIterations())
        return finish(result, validator, started, PlanStatus::iteration_limit,
                      "OMPL " + name_ + " found no path within the iteration limit");
      return finish(
          result, validator, started, PlanStatus::time_limit,
          "OMPL " + name_ + " found no path within the time limit (" + status.asString() + ")");
    }
    if (parameters.smooth && simplify_) {
      const auto smoothing_started = Clock::now();
      setup_->simplifySolution(
          ob::PlannerTerminationCondition([&] { return Clock::now() > budget.deadline(); }));
      result.statistics.smoothing_time =
          std::chrono::duration<double>(Clock::now() - smoothing_started).count();
    }
    const og::PathGeometric& path = setup_->getSolutionPath();
    Path configurations;
    for (size_t k = 0; k < path.getStateCount(); ++k) {
      motion_validator_->toJoints(path.getState(static_cast<unsigned>(k)), state_);
      configurations.push_back(state_);
    }
    // Planners that grow undirected roadmaps (PRM and kin) may return motions the constraint
    // only allows the other way round: check the path the way it will be executed.
    for (size_t k = 1; k < configurations.size(); ++k) {
      if (!validator.motionValid(configurations[k - 1], configurations[k]))
        return finish(result, validator, started, PlanStatus::iteration_limit,
                      "OMPL " + name_ +
                          " returned a path that breaks the motion constraint when run forwards");
    }
    validator.expand(configurations, result.path);
    return finish(result, validator, started, PlanStatus::solved, "");
  }

 private:
  // Planner parameters pass through by name, as OMPL's own benchmark configs do, each checked
  // against its range first (omplRangeOf).
  void setPlannerParameters(PluginParams& params) {
    const YAML::Node extra = params.node("parameters");
    if (!extra) return;
    if (!extra.IsMap())
      params.fail("parameters", "'parameters' must be a mapping of OMPL planner parameters");
    for (const auto& entry : extra) {
      const std::string key = entry.first.Scalar();
      if (!planner_->params().hasParam(key)) {
        std::string known;
        for (const auto& [param, unused] : planner_->params().getParams())
          known += (known.empty() ? "" : ", ") + param;
        failAt(params.file(), entry.first,
               "OMPL " + name_ + " has no parameter '" + key + "' (it has: " + known + ")");
      }
      explicit_parameters_.insert(key);
      const std::string value =
          checkedOmplValue(params.file(), name_, key, entry.second,
                           omplRangeOf(key, planner_->params()[key].getRangeSuggestion()));
      if (!planner_->params().setParam(key, value))
        failAt(params.file(), entry.second,
               "OMPL " + name_ + " rejected " + key + " = " + entry.second.Scalar());
    }
  }

  PlanningResult& finish(PlanningResult& result, const MotionValidator& validator,
                         Clock::time_point started, PlanStatus status, std::string message) {
    finishResult(result, validator, started, status, std::move(message));
    ob::PlannerData data(setup_->getSpaceInformation());
    setup_->getPlannerData(data);
    result.statistics.start_tree_size = static_cast<int>(data.numVertices());
    current_.reset();  // it refers to the problem's world
    return result;
  }

  void toState(const JointVector& q, ob::State* state) const {
    auto* values = state->as<ob::RealVectorStateSpace::StateType>()->values;
    for (int j = 0; j < arm_->dof(); ++j) values[j] = q[j];
  }

  const ArmModel* arm_;
  std::string name_;
  bool simplify_ = true;
  std::set<std::string> explicit_parameters_;
  std::unique_ptr<og::SimpleSetup> setup_;
  ob::PlannerPtr planner_;
  bool plane_carrying_ = true;               // carrying: plane (the default)
  std::unique_ptr<PlaneCarry> plane_carry_;  // its search, given an IK solver
  std::shared_ptr<SharedMotionValidator> motion_validator_;
  std::optional<manip::MotionValidator> current_;  // for the query under way
  unsigned seed_ = 1;
  JointVector state_;
};

}  // namespace
}  // namespace manip::ompl_planner

MANIP_PLUGIN(manip::Planner, "ompl", manip::ompl_planner::OmplPlanner)

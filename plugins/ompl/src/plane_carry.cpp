#include "plane_carry.hpp"

#include <ompl/base/MotionValidator.h>
#include <ompl/base/goals/GoalStates.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/util/RandomNumbers.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include "budget.hpp"
#include "manip/carrying.hpp"

namespace manip::ompl_planner {
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;
using Clock = std::chrono::steady_clock;

PlanarPose poseOf(const ob::State* state) {
  const auto* s = state->as<ob::SE2StateSpace::StateType>();
  return {s->getX(), s->getY(), s->getYaw()};
}

void setPose(const PlanarPose& pose, ob::State* state) {
  auto* s = state->as<ob::SE2StateSpace::StateType>();
  s->setXY(pose.x, pose.y);
  s->setYaw(pose.heading);
}

// A push with the fingers a fixed `offset` off the direction of travel (fingers = travel -
// offset, as the constraint's CarryingModel has it): the forward Dubins path of a car whose
// heading is the direction of travel, the bracket turned back by `offset` from it all along.
// Offset 0 is the plain Dubins car; 20-30 deg off, the same push often keeps the wrist inside
// its limits where one along the fingers cannot.
class OffsetPush {
 public:
  OffsetPush(const PlanarPose& from, const PlanarPose& to, double radius, double offset)
      : path_(from, FingerDubins::turned(to, offset), radius, offset) {}
  bool valid() const { return path_.valid(); }
  double length() const { return path_.length(); }
  PlanarPose at(double distance) const { return path_.at(distance); }

 private:
  FingerDubins path_;
};

// The pushes from `from` to `to`, one per offset, valid ones only, shortest first.
std::vector<OffsetPush> pushesBetween(const PlanarPose& from, const PlanarPose& to,
                                      const CarryingModel& model) {
  std::vector<OffsetPush> pushes;
  for (const double offset : model.push_offsets) {
    OffsetPush push(from, to, model.turn_radius, offset);
    if (push.valid()) pushes.push_back(push);
  }
  std::stable_sort(pushes.begin(), pushes.end(), [](const OffsetPush& a, const OffsetPush& b) {
    return a.length() < b.length();
  });
  return pushes;
}

// The tool's plane pose, measured and interpolated along the shortest of the offset pushes
// between two poses (manip/dubins.hpp: OMPL's own DubinsStateSpace aborts on poses many turn
// radii apart).
class PushSpace : public ob::SE2StateSpace {
 public:
  explicit PushSpace(const CarryingModel& model) : model_(model) {
    setName("PushSpace" + getName());
  }
  bool isMetricSpace() const override { return false; }
  bool hasSymmetricDistance() const override { return false; }
  bool hasSymmetricInterpolate() const override { return false; }
  double distance(const ob::State* a, const ob::State* b) const override {
    double shortest = std::numeric_limits<double>::infinity();
    for (const double offset : model_.push_offsets) {
      const OffsetPush push(poseOf(a), poseOf(b), model_.turn_radius, offset);
      if (push.valid()) shortest = std::min(shortest, push.length());
    }
    return shortest;
  }
  void interpolate(const ob::State* from, const ob::State* to, double t,
                   ob::State* state) const override {
    const std::vector<OffsetPush> pushes = pushesBetween(poseOf(from), poseOf(to), model_);
    if (pushes.empty()) {
      copyState(state, t < 1.0 ? from : to);
      return;
    }
    setPose(t >= 1.0 ? poseOf(to) : pushes.front().at(t * pushes.front().length()), state);
  }

 private:
  CarryingModel model_;
};

// OMPL's RRT with its goal-bias generator seeded per query, so that the same seed gives the
// same search (OMPL seeds each new generator from one process-wide sequence otherwise; its
// path simplifier's generator stays so).
class SeededRrt : public og::RRT {
 public:
  SeededRrt(const ob::SpaceInformationPtr& si, unsigned seed) : og::RRT(si) {
    rng_.setLocalSeed(seed);
  }
};

// Uniform poses in the space's bounds from a generator seeded per query, so that the same seed
// gives the same samples.
class SeededPoseSampler : public ob::StateSampler {
 public:
  SeededPoseSampler(const ob::StateSpace* space, unsigned seed) : ob::StateSampler(space) {
    rng_.setLocalSeed(seed);
  }
  void sampleUniform(ob::State* state) override {
    const ob::RealVectorBounds& b = space_->as<ob::SE2StateSpace>()->getBounds();
    setPose({rng_.uniformReal(b.low[0], b.high[0]), rng_.uniformReal(b.low[1], b.high[1]),
             rng_.uniformReal(-std::numbers::pi, std::numbers::pi)},
            state);
  }
  // Required by the interface; RRT draws only uniform samples. Near: a square of half-width
  // `distance` around the position, any heading.
  void sampleUniformNear(ob::State* state, const ob::State* near, double distance) override {
    const PlanarPose p = poseOf(near);
    setPose(
        {p.x + rng_.uniformReal(-distance, distance), p.y + rng_.uniformReal(-distance, distance),
         rng_.uniformReal(-std::numbers::pi, std::numbers::pi)},
        state);
    space_->enforceBounds(state);
  }
  void sampleGaussian(ob::State* state, const ob::State* mean, double deviation) override {
    sampleUniformNear(state, mean, deviation);
  }
};

}  // namespace

PlaneCarryParameters PlaneCarryParameters::read(PluginParams& params) {
  PlaneCarryParameters p;
  // Each motion is followed by IK every waypoint_spacing, and the sampled area is the margin
  // around the start and goals: the bounds keep a motion a few thousand IK points.
  auto within = [&](const char* key, double fallback, double low, double high) {
    const double value = params.number(key, fallback);
    if (!(value > 0.0)) params.fail(key, std::string("'") + key + "' must be positive");
    params.requireRange(key, value, low, high, " m");
    return value;
  };
  p.waypoint_spacing = within("carrying_waypoint_spacing", p.waypoint_spacing, 0.0005, 0.05);
  p.range = within("carrying_range", p.range, 0.001, 1.0);
  p.margin = within("carrying_margin", p.margin, 0.01, 1.0);
  p.goal_bias = params.number("carrying_goal_bias", p.goal_bias);
  if (!(p.goal_bias >= 0.0 && p.goal_bias <= 1.0))
    params.fail("carrying_goal_bias", "'carrying_goal_bias' must be between 0 and 1");
  return p;
}

// One carrying query: the pose space, its checks (by the framework's validator and the
// constraint) and the conversion of poses to joints on the carried piece's branch.
class PlaneCarry::Query : public ob::MotionValidator {
 public:
  Query(const ob::SpaceInformationPtr& si, const PlaneCarry& owner,
        const manip::MotionValidator& validator, int branch)
      : ob::MotionValidator(si), owner_(owner), validator_(validator), branch_(branch) {}

  // The configuration holding `pose` on the branch, if there is one.
  bool configuration(const PlanarPose& pose, JointVector& q) const {
    owner_.ik_.solve(pose, solutions_);
    for (int s = 0; s < solutions_.count; ++s)
      if (solutions_.branch[s] == branch_) {
        q = solutions_.q[s];
        return true;
      }
    return false;
  }

  bool stateValid(const ob::State* state) const {
    JointVector q;
    return configuration(poseOf(state), q) && validator_.stateValid(q);
  }

  // The motion from s1 to s2 as joint waypoints after `from` (the configuration at s1): the
  // first of the offset pushes between them, shortest first, whose every straight piece is
  // admissible, within limits and collision-free. The same poses always give the same motion.
  bool follow(const ob::State* s1, const ob::State* s2, const JointVector& from,
              Path& waypoints) const {
    for (const OffsetPush& push : pushesBetween(poseOf(s1), poseOf(s2), owner_.model_))
      if (followPush(push, from, waypoints)) return true;
    return false;
  }

  bool followPush(const OffsetPush& push, const JointVector& from, Path& waypoints) const {
    const int steps = std::max(
        1, static_cast<int>(std::ceil(push.length() / owner_.parameters_.waypoint_spacing)));
    const size_t first = waypoints.size();
    JointVector previous = from;
    bool ok = true;
    const auto pose_at = [&push](double distance) { return push.at(distance); };
    // A joint-space line bends off a tight arc: each piece may be halved a few times.
    for (int k = 1; k <= steps && ok; ++k)
      ok = followCurve(owner_.ik_, *validator_.constraint(), pose_at,
                       push.length() * (k - 1) / steps, push.length() * k / steps, Motion::forward,
                       owner_.model_.max_joint_jump, 4, previous, waypoints);
    ok = ok &&
         validator_.checkPieces(from, std::span<const JointVector>(waypoints).subspan(first)) ==
             MotionCheck::valid;
    if (!ok) waypoints.resize(first);
    return ok;
  }

  bool checkMotion(const ob::State* s1, const ob::State* s2) const override {
    JointVector from;
    scratch_.clear();
    const bool valid = configuration(poseOf(s1), from) && follow(s1, s2, from, scratch_);
    valid ? ++valid_ : ++invalid_;
    return valid;
  }

  bool checkMotion(const ob::State* s1, const ob::State* s2,
                   std::pair<ob::State*, double>& last_valid) const override {
    // Judged whole, as the steered joint-space motions are; the last valid point is not sought.
    const bool valid = checkMotion(s1, s2);
    if (!valid) {
      last_valid.second = 0.0;
      if (last_valid.first) si_->copyState(last_valid.first, s1);
    }
    return valid;
  }

 private:
 private:
  const PlaneCarry& owner_;
  const manip::MotionValidator& validator_;
  int branch_;
  mutable IkSolutions solutions_;
  mutable Path scratch_;
};

PlaneCarry::PlaneCarry(const ArmModel& arm, const IkSolver& ik, PlaneCarryParameters parameters)
    : arm_(arm), ik_(ik), parameters_(parameters) {}

PlaneCarry::~PlaneCarry() = default;

PlanningResult PlaneCarry::plan(const PlanningProblem& problem, const MotionValidator& validator) {
  const auto started = Clock::now();
  PlanningResult result;
  auto finish = [&](PlanStatus status, std::string message) {
    return finishResult(result, validator, started, status, std::move(message));
  };
  if (!problem.constraint || !problem.constraint->carrying())
    throw Error("ompl: the plane carrying search needs a constraint that describes its moves");
  model_ = *problem.constraint->carrying();
  if (!validator.stateValid(problem.start))
    return finish(PlanStatus::start_invalid,
                  "the start configuration is outside the limits or in collision");

  // The branch the piece was taken on: the start's own IK solution.
  const PlanarPose start_pose = arm_.toolPose(problem.start);
  IkSolutions solutions;
  ik_.solve(start_pose, solutions);
  int branch = 0;
  double nearest = std::numeric_limits<double>::infinity();
  for (int s = 0; s < solutions.count; ++s) {
    const double d = (solutions.q[s] - problem.start).cwiseAbs().maxCoeff();
    if (d < nearest) {
      nearest = d;
      branch = solutions.branch[s];
    }
  }
  if (solutions.count == 0)
    return finish(PlanStatus::start_invalid, "the start's tool pose has no IK solution");

  // Goals on that branch, by pose; the area sampled is around them and the start.
  std::vector<size_t> goal_index;
  std::vector<PlanarPose> goal_poses;
  double low_x = start_pose.x, high_x = start_pose.x, low_y = start_pose.y, high_y = start_pose.y;
  for (size_t g = 0; g < problem.goals.size(); ++g) {
    const JointVector& goal = problem.goals[g];
    if (goal.size() != arm_.dof() || !validator.stateValid(goal)) continue;
    const PlanarPose pose = arm_.toolPose(goal);
    ik_.solve(pose, solutions);
    bool on_branch = false;
    for (int s = 0; s < solutions.count; ++s)
      on_branch |=
          solutions.branch[s] == branch && (solutions.q[s] - goal).cwiseAbs().maxCoeff() < 1e-6;
    if (!on_branch) continue;
    goal_index.push_back(g);
    goal_poses.push_back(pose);
    low_x = std::min(low_x, pose.x), high_x = std::max(high_x, pose.x);
    low_y = std::min(low_y, pose.y), high_y = std::max(high_y, pose.y);
  }
  if (goal_poses.empty())
    return finish(PlanStatus::goals_invalid,
                  "none of the " + std::to_string(problem.goals.size()) +
                      " goals is valid and on the IK branch the piece is carried on");

  auto space = std::make_shared<PushSpace>(model_);
  ob::RealVectorBounds bounds(2);
  bounds.setLow(0, low_x - parameters_.margin);
  bounds.setHigh(0, high_x + parameters_.margin);
  bounds.setLow(1, low_y - parameters_.margin);
  bounds.setHigh(1, high_y + parameters_.margin);
  space->setBounds(bounds);
  const unsigned seed = problem.parameters.seed;
  space->setStateSamplerAllocator(
      [seed](const ob::StateSpace* s) { return std::make_shared<SeededPoseSampler>(s, seed); });
  og::SimpleSetup setup(space);
  const ob::SpaceInformationPtr& si = setup.getSpaceInformation();
  auto query = std::make_shared<Query>(si, *this, validator, branch);
  setup.setStateValidityChecker(
      [query](const ob::State* state) { return query->stateValid(state); });
  si->setMotionValidator(query);
  auto rrt = std::make_shared<SeededRrt>(si, seed);
  rrt->setRange(parameters_.range);
  rrt->setGoalBias(parameters_.goal_bias);
  setup.setPlanner(rrt);
  ob::ScopedState<> start(space);
  setPose(start_pose, start.get());
  setup.setStartState(start);
  auto goals = std::make_shared<ob::GoalStates>(si);
  for (const PlanarPose& pose : goal_poses) {
    ob::ScopedState<> state(space);
    setPose(pose, state.get());
    goals->addState(state);
  }
  setup.setGoal(goals);
  setup.setup();

  const PlanningParameters& parameters = problem.parameters;
  Budget budget(problem, started);
  const ob::PlannerStatus status = setup.solve(budget.condition());
  result.statistics.iterations = budget.evaluations();
  ob::PlannerData data(si);
  setup.getPlannerData(data);
  result.statistics.start_tree_size = static_cast<int>(data.numVertices());
  if (status != ob::PlannerStatus::EXACT_SOLUTION) {
    if (problem.cancel && problem.cancel->load()) return finish(PlanStatus::cancelled, "cancelled");
    return finish(budget.outOfIterations() ? PlanStatus::iteration_limit : PlanStatus::time_limit,
                  "OMPL RRT over the tool's plane pose (forward pushes and arcs) found no carrying "
                  "path within the " +
                      std::string(budget.outOfIterations() ? "iteration" : "time") + " limit");
  }
  if (parameters.smooth) {
    const auto smoothing_started = Clock::now();
    setup.simplifySolution(
        ob::PlannerTerminationCondition([&] { return Clock::now() > budget.deadline(); }));
    result.statistics.smoothing_time =
        std::chrono::duration<double>(Clock::now() - smoothing_started).count();
  }

  // The poses as joints: the start itself, each Dubins piece followed again, and the goal
  // configuration it reached (the same pose on the same branch) at the end.
  const og::PathGeometric& poses = setup.getSolutionPath();
  result.path = {problem.start};
  for (size_t k = 1; k < poses.getStateCount(); ++k) {
    const JointVector from = result.path.back();
    if (!query->follow(poses.getState(static_cast<unsigned>(k - 1)),
                       poses.getState(static_cast<unsigned>(k)), from, result.path))
      return finish(PlanStatus::iteration_limit,
                    "the carrying path OMPL found does not hold when followed again");
  }
  const PlanarPose end = poseOf(poses.getState(static_cast<unsigned>(poses.getStateCount() - 1)));
  for (size_t g = 0; g < goal_poses.size(); ++g) {
    const JointVector& goal = problem.goals[goal_index[g]];
    if ((result.path.back() - goal).cwiseAbs().maxCoeff() < 1e-6 &&
        std::hypot(end.x - goal_poses[g].x, end.y - goal_poses[g].y) < 1e-9) {
      result.path.back() = goal;
      return finish(PlanStatus::solved, "");
    }
  }
  return finish(PlanStatus::iteration_limit, "the carrying path OMPL found ends off the goals");
}

}  // namespace manip::ompl_planner

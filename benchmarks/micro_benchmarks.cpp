// Micro benchmarks: kinematics, IK, collision checks. Run with --benchmark_filter to pick some;
// each reports median and spread over repetitions, so plugins compare side by side in one run:
//   build/bin/manip_benchmarks --benchmark_repetitions=9 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>
#include <random>

#include "manip/check/path_recheck.hpp"
#include "manip/collision_world.hpp"
#include "manip/motion_constraint.hpp"
#include "manip/planner.hpp"
#include "manip/robot.hpp"
#include "scenes.hpp"
#include "test_support.hpp"

namespace manip {
namespace {

const ArmModel& handEye() {
  static const auto arm = test::loadArm();
  return *arm;
}

const IkSolver& handEyeIk() {
  static const auto ik =
      test::makePlugin<IkSolver>("planar3_analytic_ik", "{}", nullptr, &handEye());
  return *ik;
}

// A fixed set of configurations inside the limits, cycled through so branch prediction and
// caches see a realistic mix.
const std::vector<JointVector>& configurations() {
  static const std::vector<JointVector> all = [] {
    std::mt19937 rng(42);
    std::vector<JointVector> qs;
    for (int i = 0; i < 1024; ++i) {
      JointVector q(3);
      for (int j = 0; j < 3; ++j)
        q[j] = std::uniform_real_distribution<double>(handEye().joints()[j].lower,
                                                      handEye().joints()[j].upper)(rng);
      qs.push_back(q);
    }
    return qs;
  }();
  return all;
}

// Loading the default robot config within one process: parsing the config and the URDF and
// creating each plugin. The plugin libraries are mapped by the first load and stay, so this is
// the part of start-up a program pays on every load; the dynamic linking the first one pays is
// in manip-bench's start-up line (whole processes).
void robotLoad(benchmark::State& state, RobotUse use) {
  const std::string config = (test::sourceDir() / "config/handeye_sim.yaml").string();
  for (auto _ : state) benchmark::DoNotOptimize(Robot::load(config, use));
}
void BM_RobotLoad(benchmark::State& state) { robotLoad(state, RobotUse::everything); }
void BM_RobotLoadForPlanning(benchmark::State& state) { robotLoad(state, RobotUse::planning); }
BENCHMARK(BM_RobotLoad)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_RobotLoadForPlanning)->Unit(benchmark::kMicrosecond);

void BM_ForwardKinematicsAllLinks(benchmark::State& state) {
  std::vector<Eigen::Isometry3d> frames;
  size_t i = 0;
  for (auto _ : state) {
    handEye().linkFrames(configurations()[i++ & 1023], frames);
    benchmark::DoNotOptimize(frames.data());
  }
}
BENCHMARK(BM_ForwardKinematicsAllLinks);

void BM_ToolFrame(benchmark::State& state) {
  size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(handEye().toolFrame(configurations()[i++ & 1023]));
}
BENCHMARK(BM_ToolFrame);

// The same tool pose through the arm model's closed-form planar chain.
void BM_PlanarToolPose(benchmark::State& state) {
  const PlanarChain& planar = *handEye().planarChain();
  size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(planar.toolPose(configurations()[i++ & 1023]));
}
BENCHMARK(BM_PlanarToolPose);

// One step of a walk along a straight joint motion: every link frame and the tool frame, by a
// complex multiplication per joint (the frames the c-bracket and sat2d_collision walk with).
void BM_PlanarWalkStep(benchmark::State& state) {
  const PlanarChain& planar = *handEye().planarChain();
  const auto& qs = configurations();
  PlanarChain::Walk walk(planar, qs[0], qs[1], 1 << 30);
  for (auto _ : state) {
    walk.next();
    benchmark::DoNotOptimize(walk.tool());
  }
}
BENCHMARK(BM_PlanarWalkStep);

void BM_IkSolve(benchmark::State& state) {
  std::vector<PlanarPose> targets;
  for (const auto& q : configurations()) targets.push_back(handEye().toolPose(q));
  IkSolutions solutions;
  size_t i = 0;
  for (auto _ : state) {
    handEyeIk().solve(targets[i++ & 1023], solutions);
    benchmark::DoNotOptimize(solutions.count);
  }
}
BENCHMARK(BM_IkSolve);

std::unique_ptr<CollisionWorld> world(const std::string& plugin,
                                      const std::vector<ObjectSpec>& scene) {
  auto w = test::makePlugin<CollisionWorld>(plugin, "{}", nullptr, &handEye());
  for (const auto& object : scene) w->addObject(object);
  return w;
}

void collisionCheck(benchmark::State& state, const std::string& plugin,
                    const std::vector<ObjectSpec>& scene) {
  const auto w = world(plugin, scene);
  size_t i = 0, hits = 0;
  for (auto _ : state) hits += w->inCollision(configurations()[i++ & 1023]);
  state.counters["colliding"] =
      benchmark::Counter(static_cast<double>(hits) / static_cast<double>(i));
}

void BM_CollisionTicTacToe_Sat(benchmark::State& state) {
  collisionCheck(state, "sat2d_collision", test::fullBoardScene());
}
void BM_CollisionTicTacToe_Bullet(benchmark::State& state) {
  collisionCheck(state, "bullet_collision", test::fullBoardScene());
}
BENCHMARK(BM_CollisionTicTacToe_Sat);
BENCHMARK(BM_CollisionTicTacToe_Bullet);

// A motion check of 20 steps (0.1 rad at the planners' 5 mrad resolution) on the full board, per
// configuration checked: sat2d's own checkSegment (the closed form's coarse-to-fine walk)
// against the interface's default (inCollision one configuration at a time, coarse to fine).
void segmentCheck(benchmark::State& state, bool own) {
  const auto w = world("sat2d_collision", test::fullBoardScene());
  const auto& qs = configurations();
  size_t i = 0;
  long checked = 0, colliding = 0;
  for (auto _ : state) {
    const JointVector& from = qs[i++ & 1023];
    const JointVector to = from + JointVector::Constant(3, 0.1);
    const CollisionWorld::SegmentCheck check =
        own ? w->checkSegment(from, to, 20) : w->CollisionWorld::checkSegment(from, to, 20);
    checked += check.checked;
    colliding += check.collides;
  }
  state.counters["configurations"] = benchmark::Counter(
      static_cast<double>(checked), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["colliding"] =
      benchmark::Counter(static_cast<double>(colliding) / static_cast<double>(i));
}
void BM_SegmentCheck_Sat(benchmark::State& state) { segmentCheck(state, true); }
void BM_SegmentCheck_SatOneByOne(benchmark::State& state) { segmentCheck(state, false); }
BENCHMARK(BM_SegmentCheck_Sat);
BENCHMARK(BM_SegmentCheck_SatOneByOne);

void BM_CollisionScaling_Sat(benchmark::State& state) {
  collisionCheck(state, "sat2d_collision", test::clutterScene(static_cast<int>(state.range(0)), 5));
}
void BM_CollisionScaling_Bullet(benchmark::State& state) {
  collisionCheck(state, "bullet_collision",
                 test::clutterScene(static_cast<int>(state.range(0)), 5));
}
BENCHMARK(BM_CollisionScaling_Sat)->Arg(1)->Arg(4)->Arg(16)->Arg(64)->Arg(256);
BENCHMARK(BM_CollisionScaling_Bullet)->Arg(1)->Arg(4)->Arg(16)->Arg(64)->Arg(256);

// The six-axis arm (UR5 kinematics, seven cylinders) among ten boxes on the table in front of it,
// the same configurations for each plugin: one inCollision each.
const ArmModel& collisionSixAxisArm() {
  static const auto arm = test::loadArm(
      (test::sourceDir() / "robots/six_axis/six_axis.urdf").string(), "base_link", "tool0");
  return *arm;
}

std::vector<ObjectSpec> sixAxisTableTop() {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<ObjectSpec> scene;
  for (int i = 0; i < 10; ++i) {
    const double reach = 0.3 + 0.5 * unit(rng), angle = (unit(rng) - 0.5) * M_PI;
    scene.push_back({.name = "box" + std::to_string(i),
                     .shape = Shape::box(
                         {0.05 + 0.1 * unit(rng), 0.05 + 0.1 * unit(rng), 0.05 + 0.25 * unit(rng)}),
                     .pose = {reach * std::cos(angle), reach * std::sin(angle), M_PI * unit(rng)}});
  }
  return scene;
}

void BM_CollisionCheck_SixAxis(benchmark::State& state, const std::string& plugin) {
  static const std::vector<JointVector> qs = [] {
    std::mt19937 rng(42);
    std::vector<JointVector> all;
    for (int i = 0; i < 1024; ++i) {
      JointVector q(collisionSixAxisArm().dof());
      for (int j = 0; j < q.size(); ++j)
        q[j] = std::uniform_real_distribution<double>(collisionSixAxisArm().joints()[j].lower,
                                                      collisionSixAxisArm().joints()[j].upper)(rng);
      all.push_back(q);
    }
    return all;
  }();
  const auto w = test::makePlugin<CollisionWorld>(plugin, "{}", nullptr, &collisionSixAxisArm());
  for (const auto& object : sixAxisTableTop()) w->addObject(object);
  size_t i = 0, hits = 0;
  for (auto _ : state) hits += w->inCollision(qs[i++ & 1023]);
  state.counters["colliding"] =
      benchmark::Counter(static_cast<double>(hits) / static_cast<double>(i));
}
BENCHMARK_CAPTURE(BM_CollisionCheck_SixAxis, bullet, std::string("bullet_collision"));
BENCHMARK_CAPTURE(BM_CollisionCheck_SixAxis, fcl, std::string("fcl_collision"));

// The c-bracket constraint: the continuous check of a 0.01 rad step, and steering.
void BM_ConstraintCheck(benchmark::State& state) {
  const auto constraint =
      test::makePlugin<MotionConstraint>("cbracket", "{}", nullptr, &handEye(), &handEyeIk());
  const auto& qs = configurations();
  size_t i = 0, admissible = 0;
  for (auto _ : state) {
    const JointVector& from = qs[i++ & 1023];
    admissible += constraint->admissible(from, from + JointVector::Constant(3, 0.01));
  }
  state.counters["admissible"] =
      benchmark::Counter(static_cast<double>(admissible) / static_cast<double>(i));
}
BENCHMARK(BM_ConstraintCheck);

// Steering between two holds 5 cm apart on one branch: a Dubins path mapped to joints by IK,
// every piece checked admissible.
void BM_ConstraintSteer(benchmark::State& state) {
  const auto constraint =
      test::makePlugin<MotionConstraint>("cbracket", "{}", nullptr, &handEye(), &handEyeIk());
  IkSolutions a, b;
  handEyeIk().solve({0.25, 0.10, -0.6}, a);
  handEyeIk().solve({0.28, 0.06, -0.9}, b);
  int same = 0;
  while (b.branch[same] != a.branch[0]) ++same;
  Path waypoints;
  size_t steered = 0, i = 0;
  for (auto _ : state) {
    waypoints.clear();
    steered += constraint->steer(a.q[0], b.q[same], Motion::forward, waypoints);
    ++i;
  }
  state.counters["steered"] =
      benchmark::Counter(static_cast<double>(steered) / static_cast<double>(i));
  state.counters["waypoints"] = static_cast<double>(waypoints.size());
}
BENCHMARK(BM_ConstraintSteer);

// One planning phase per planner on a game scene: the arm at rest reaches the spawn point
// (unconstrained), and the pushed piece goes from the spawn point to the centre square with
// the c-bracket constraint, five pieces already on the board.
struct PhaseScene {
  std::unique_ptr<IkSolver> ik;
  std::unique_ptr<MotionConstraint> constraint;
  std::unique_ptr<CollisionWorld> world;
  PlanningProblem grasp, deliver;
};

const PhaseScene& phaseScene() {
  static const PhaseScene scene = [] {
    PhaseScene s;
    s.constraint =
        test::makePlugin<MotionConstraint>("cbracket", "{}", nullptr, &handEye(), &handEyeIk());
    s.world = world("sat2d_collision", {});
    for (int square : {0, 2, 6, 8, 1}) {
      ObjectSpec piece = test::gamePiece("square" + std::to_string(square), test::kSquareX[square],
                                         test::kSquareY[square]);
      piece.padding = 0.002;
      s.world->addObject(piece);
    }
    auto ring = [&](double x, double y) {
      std::vector<JointVector> goals;
      IkSolutions solutions;
      for (int k = 0; k < 72; ++k) {
        handEyeIk().solve({x, y, -M_PI + k * 5 * M_PI / 180}, solutions);
        for (int i = 0; i < solutions.count; ++i)
          if (!s.world->inCollision(solutions.q[i])) goals.push_back(solutions.q[i]);
      }
      return goals;
    };
    for (PlanningProblem* p : {&s.grasp, &s.deliver}) {
      p->world = s.world.get();
      p->parameters.check_resolution = 0.005;
      p->parameters.step_size = 0.1;
    }
    s.grasp.start = JointVector::Zero(3);
    s.grasp.goals = ring(test::kSpawnX, test::kSpawnY);
    IkSolutions at_spawn;
    handEyeIk().solve({test::kSpawnX, test::kSpawnY, -M_PI / 2}, at_spawn);
    s.deliver.start = at_spawn.q[0];
    s.deliver.goals = ring(test::kSquareX[4], test::kSquareY[4]);
    s.deliver.constraint = s.constraint.get();
    return s;
  }();
  return scene;
}

void planPhase(benchmark::State& state, const std::string& plugin, const std::string& yaml,
               bool deliver) {
  const auto planner = test::makePlugin<Planner>(plugin, yaml, nullptr, &handEye(), &handEyeIk());
  PlanningProblem problem = deliver ? phaseScene().deliver : phaseScene().grasp;
  unsigned seed = 0;
  int solved = 0, runs = 0;
  for (auto _ : state) {
    problem.parameters.seed = ++seed;
    const PlanningResult result = planner->plan(problem);
    ++runs;
    if (!result.solved()) continue;
    ++solved;
    // Every solved path re-checked independently, untimed: at 0.5 mrad among the pieces, and a
    // carry by the data sheet's push rule.
    state.PauseTiming();
    const auto problem_found = check::recheckPath(
        handEye(), *problem.world, result.path, 0.0005,
        deliver ? std::optional<check::PushRule>(check::PushRule{}) : std::nullopt);
    state.ResumeTiming();
    if (problem_found) {
      state.SkipWithError(
          ("re-check failed (seed " + std::to_string(seed) + "): " + *problem_found).c_str());
      break;
    }
  }
  state.counters["solved"] = benchmark::Counter(static_cast<double>(solved) / runs);
}

void BM_PlanGrasp_Native(benchmark::State& s) { planPhase(s, "rrt_connect", "{}", false); }
void BM_PlanGrasp_OmplRRTConnect(benchmark::State& s) {
  planPhase(s, "ompl", "{planner: RRTConnect}", false);
}
void BM_PlanDeliver_Native(benchmark::State& s) { planPhase(s, "rrt_connect", "{}", true); }
void BM_PlanDeliver_OmplRRTConnect(benchmark::State& s) {
  planPhase(s, "ompl", "{planner: RRTConnect}", true);
}
BENCHMARK(BM_PlanGrasp_Native)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_PlanGrasp_OmplRRTConnect)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_PlanDeliver_Native)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_PlanDeliver_OmplRRTConnect)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace manip

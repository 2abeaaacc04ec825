// Spatial IK: the kdl_ik plugin with its defaults (config/six_axis_sim.yaml asks for more) on the
// six-axis arm (robots/six_axis, UR5 kinematics), per call on 1024 reachable poses made by
// forward kinematics of random configurations within the limits. Each call is seeded with an
// unrelated random configuration, as when the arm is elsewhere; `solved` is the fraction of
// calls that returned a solution. For the median over repetitions:
//   build/bin/manip_benchmarks --benchmark_filter=SpatialIk --benchmark_repetitions=5
#include <benchmark/benchmark.h>

#include <random>

#include "test_support.hpp"

namespace manip {
namespace {

constexpr int kPoses = 1024;

const ArmModel& sixAxis() {
  static const auto arm = test::loadArm(
      (test::sourceDir() / "robots/six_axis/six_axis.urdf").string(), "base_link", "tool0");
  return *arm;
}

const IkSolver& sixAxisIk() {
  static const auto ik = test::makePlugin<IkSolver>("kdl_ik", "{}", nullptr, &sixAxis());
  return *ik;
}

JointVector randomConfiguration(const ArmModel& arm, std::mt19937& rng) {
  JointVector q(arm.dof());
  for (int j = 0; j < arm.dof(); ++j)
    q[j] =
        std::uniform_real_distribution<double>(arm.joints()[j].lower, arm.joints()[j].upper)(rng);
  return q;
}

struct SpatialCase {
  PoseGoal goal;
  JointVector seed;
};

std::vector<SpatialCase> spatialCases(bool position_only) {
  std::mt19937 rng(2024);
  std::vector<SpatialCase> cases;
  for (int i = 0; i < kPoses; ++i) {
    const Eigen::Isometry3d tool = sixAxis().toolFrame(randomConfiguration(sixAxis(), rng));
    PoseGoal goal{tool.translation(), Eigen::Quaterniond(tool.linear()), position_only};
    cases.push_back({goal, randomConfiguration(sixAxis(), rng)});
  }
  return cases;
}

void spatialIk(benchmark::State& state, bool position_only) {
  const std::vector<SpatialCase> cases = spatialCases(position_only);
  IkSolutions solutions;
  std::size_t i = 0, solved = 0;
  for (auto _ : state) {
    const SpatialCase& c = cases[i++ % kPoses];
    sixAxisIk().solvePose(c.goal, c.seed, solutions);
    solved += solutions.count > 0;
    benchmark::DoNotOptimize(solutions.count);
  }
  state.counters["solved"] =
      benchmark::Counter(static_cast<double>(solved) / static_cast<double>(i));
}

void BM_SpatialIkPose_Kdl(benchmark::State& state) { spatialIk(state, false); }
void BM_SpatialIkPositionOnly_Kdl(benchmark::State& state) { spatialIk(state, true); }
BENCHMARK(BM_SpatialIkPose_Kdl)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_SpatialIkPositionOnly_Kdl)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace manip

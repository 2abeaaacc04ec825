// manip-arm-family: the benchmark suite on a family of seeded random planar 3R arms
// (tests/support/arm_family.hpp), each set up by a generated URDF and config alone, with the
// Hand/Eye arm as the first row. For every arm: the scenes the reference planner solves (the
// judge of what can be solved), the scenes the product solves with a clean re-check, the ones
// it missed, and its median planning time; one table, one run.
//
//   build/bin/manip-arm-family --arms 20
//   build/bin/manip-arm-family --arms 3 --first-seed 100 --out family   (keeps the arms' files)
#include <boost/program_options.hpp>
#include <cstdio>
#include <iostream>

#include "family_run.hpp"

namespace po = boost::program_options;
namespace fs = std::filesystem;
using namespace manip;

namespace {

double median(std::vector<double> values) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const size_t n = values.size();
  return n % 2 ? values[n / 2] : (values[n / 2 - 1] + values[n / 2]) / 2;
}

void printRow(const test::ArmOutcome& outcome) {
  std::vector<double> times;
  int solved = 0, recheck_failures = 0;
  for (const test::SceneOutcome& s : outcome.scenes) {
    if (s.product_solved && s.problems.empty()) ++solved;
    if (s.product_solved && !s.problems.empty()) ++recheck_failures;
    if (s.product_solved) times.push_back(s.product_time);
  }
  std::string missed;
  for (const std::string& name : outcome.missed()) missed += (missed.empty() ? "" : ", ") + name;
  std::printf("| %s | %zu | %d | %d | %d | %.2f | %s |\n", outcome.arm.c_str(),
              outcome.scenes.size(), outcome.referenceSolved(), solved, recheck_failures,
              median(times) * 1000, missed.empty() ? "-" : missed.c_str());
  std::fflush(stdout);
}

void printFailures(const test::ArmOutcome& outcome) {
  for (const test::SceneOutcome& s : outcome.scenes) {
    if (!s.product_solved && s.reference_solved)
      std::cerr << "  " << outcome.arm << " " << s.scene << ": " << s.product_message << "\n";
    for (const std::string& problem : s.problems)
      std::cerr << "  " << outcome.arm << " " << s.scene << " re-check: " << problem << "\n";
  }
}

}  // namespace

int main(int argc, char** argv) try {
  po::options_description options("manip-arm-family options");
  options.add_options()("help", "this help")("arms", po::value<int>()->default_value(20),
                                             "random arms after the Hand/Eye")(
      "first-seed", po::value<unsigned>()->default_value(1), "the first arm's seed")(
      "scenarios", po::value<std::string>(), "scene folder (default: the benchmark suite)")(
      "out", po::value<std::string>(), "keep each arm's URDF and config here")(
      "reference-time", po::value<double>()->default_value(20.0), "s per scene, reference")(
      "time-limit", po::value<double>()->default_value(30.0), "s per scene, product")(
      "no-reference", "the product alone: every scene counts as solvable");
  po::variables_map vm;
  po::store(po::parse_command_line(argc, argv, options), vm);
  if (vm.count("help")) {
    std::cout << options << "\n";
    return 0;
  }
  po::notify(vm);
  const fs::path scenarios = vm.count("scenarios") ? fs::path(vm["scenarios"].as<std::string>())
                                                   : test::sourceDir() / "benchmarks/scenarios";
  const fs::path out = vm.count("out") ? fs::path(vm["out"].as<std::string>())
                                       : fs::temp_directory_path() / "manip-arm-family";
  test::FamilyOptions family;
  family.reference_time = vm["reference-time"].as<double>();
  family.product_time = vm["time-limit"].as<double>();
  family.reference = !vm.count("no-reference");
  const auto files = test::suiteMoveScenes(scenarios);

  std::printf(
      "| arm | scenes | reference solved | product solved | re-check failures | "
      "median ms | missed |\n|---|---|---|---|---|---|---|\n");
  const auto handeye = Robot::load((test::sourceDir() / "config/handeye_sim.yaml").string());
  const test::SceneFit identity{std::hypot(test::kBoardCentreX, test::kBoardCentreY),
                                std::hypot(0.200, 0.200)};
  const test::ArmOutcome first = test::runArm(*handeye, "Hand/Eye", files, identity, family);
  printRow(first);
  printFailures(first);
  bool all = first.missed().empty();
  unsigned seed = vm["first-seed"].as<unsigned>();
  for (int k = 0; k < vm["arms"].as<int>(); ++k) {
    const test::PlanarArmSpec arm = test::fittingPlanarArm(seed);
    const test::ArmOutcome outcome =
        test::runFamilyArm(arm.seed, out / ("arm" + std::to_string(arm.seed)), files, family);
    printRow(outcome);
    printFailures(outcome);
    all = all && outcome.missed().empty();
    seed = arm.seed + 1;
  }
  return all ? 0 : 1;
} catch (const std::exception& e) {
  std::cerr << "manip-arm-family: " << e.what() << "\n";
  return 2;
}

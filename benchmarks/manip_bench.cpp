// manip-bench: the planner comparison harness. Every scenario (a scene file with a request)
// is planned by every planner with every collision world, `--runs` times with different
// seeds, on the robot of `--config`; each run's paths are re-checked independently. Planners
// and collision worlds are plugins named as in a config, with their parameters if needed.
// Results go to stdout as a table, and with --out to results.md, plot.svg, ompl.log (OMPL's
// benchmark log format) and runs.tsv.
//
//   build/bin/manip-bench --runs 20 --out bench-results
//   build/bin/manip-bench --planners 'native,my_planner,ompl{planner: BiTRRT}' --collision bullet
//   build/bin/manip-bench --shard 1/4 --out s1 ...   (a quarter of the runs: one machine's part)
//   build/bin/manip-bench --merge s1 s2 s3 s4 --out all   (the table of all the shards' runs)
#include <algorithm>
#include <boost/program_options.hpp>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <set>
#include <tuple>

#include "bench_report.hpp"
#include "bench_setup.hpp"
#include "cli.hpp"
#include "manip/check/path_recheck.hpp"
#include "manip/grasper.hpp"
#include "startup.hpp"

namespace po = boost::program_options;
namespace fs = std::filesystem;
using namespace manip;

namespace {

bench::Run measure(const bench::Setup& setup, const Scene& scene, Request request, unsigned seed) {
  const Robot& robot = *setup.robot;
  Grasper& grasper = *setup.grasper;
  request.seed = seed;
  const auto started = std::chrono::steady_clock::now();
  const GraspResult result = grasper.plan(scene, request);
  const double request_time =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  bench::Run run;
  run.seed = seed;
  run.solved = result.ok;
  run.error = result.ok ? "" : toString(result.error);
  // The whole request: IK sampling, approach lines, every phase's planning and smoothing.
  run.planning_time = request_time;
  run.planner_time = result.planning_time;
  if (!result.ok) return run;
  for (const Phase& phase : result.phases) {
    run.smoothing_time += phase.statistics.smoothing_time;
    run.collision_checks += phase.statistics.collision_checks;
    run.iterations += phase.statistics.iterations;
    for (size_t k = 1; k < phase.path.size(); ++k) {
      run.joint_length += (phase.path[k] - phase.path[k - 1]).norm();
      // In the table plane for a planar arm (its tool's height never changes), in 3-D else.
      const Eigen::Vector3d step = robot.arm().toolFrame(phase.path[k]).translation() -
                                   robot.arm().toolFrame(phase.path[k - 1]).translation();
      run.tool_length += robot.arm().planarChain() ? step.head<2>().norm() : step.norm();
    }
  }
  // The independent re-check: the unpadded scene, 10x the planner's resolution, every phase
  // where the objects then stand (with relocations, each blocker carried in its own phases).
  const std::vector<std::string> problems =
      check::recheckResult(robot.arm(), *setup.recheck_world, scene, request, result,
                           grasper.options().planning.check_resolution / 10, setup.recheck_rule);
  run.recheck_passed = problems.empty();
  for (const std::string& problem : problems)
    std::cerr << "manip-bench: re-check failed (seed " << seed << "): " << problem << "\n";
  return run;
}

// Every run of this shard: scenario by scenario, setup by setup, seed by seed; run k of the
// whole suite belongs to shard k mod n, so n shards make exactly the runs of one.
// What the start-up line needs of the suite: its first scene, and whether this is shard 1.
struct SuiteStart {
  fs::path first_scene;
  bool first_shard = false;
};

std::vector<bench::Run> runSuite(const po::variables_map& vm, SuiteStart& start) {
  int shard = 1, shards = 1;
  if (std::sscanf(vm["shard"].as<std::string>().c_str(), "%d/%d", &shard, &shards) != 2 ||
      shard < 1 || shard > shards)
    throw Error("--shard must be i/n with 1 <= i <= n");
  std::vector<fs::path> files;
  const std::string folder = vm["scenarios"].as<std::string>();
  if (!fs::is_directory(folder)) throw Error("--scenarios: no folder " + folder);
  for (const auto& entry : fs::directory_iterator(folder))
    if (entry.path().extension() == ".yaml") files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  if (files.empty()) throw Error("no scene files in " + folder);
  start = {files.front(), shard == 1};
  // Every input is read before the first run: a bad one must not stop a campaign half way.
  std::vector<Scene> scenes;
  for (const auto& file : files) {
    scenes.push_back(Scene::load(file.string()));
    if (!scenes.back().request) throw Error(file.string() + ": no request to benchmark");
  }
  const int runs = vm["runs"].as<int>();
  if (runs < 1) throw Error("--runs must be at least 1");

  GrasperOptions options;
  options.planning.time_limit = vm["time-limit"].as<double>();
  std::vector<bench::Setup> setups = bench::makeSetups(
      vm["config"].as<std::string>(), bench::splitList(vm["planners"].as<std::string>()),
      bench::splitList(vm.count("collision") ? vm["collision"].as<std::string>() : ""), options);

  const long total = static_cast<long>(files.size() * setups.size()) * runs;
  std::vector<bench::Run> results;
  long index = 0;
  for (size_t f = 0; f < files.size(); ++f) {
    Request request = *scenes[f].request;
    request.time_limit = options.planning.time_limit;
    const std::string scenario = files[f].stem().string();
    for (const auto& setup : setups)
      for (int r = 0; r < runs; ++r, ++index) {
        if (index % shards != shard - 1) continue;
        bench::Run run = measure(setup, scenes[f], request,
                                 vm["seed"].as<unsigned>() + static_cast<unsigned>(r));
        run.planner = setup.name;
        run.scenario = scenario;
        results.push_back(run);
        if (results.size() % 50 == 0)
          std::cerr << "manip-bench: " << index + 1 << " of " << total << " runs (" << scenario
                    << ", " << setup.name << ")\n";
      }
  }
  return results;
}

// Start-up beside planning, what a script that calls `manip` once a scene waits for: whole
// processes of the `manip` beside this program. A failure to measure is said in the line; it
// must not lose the runs already made.
std::string startupLine(const po::variables_map& vm, const fs::path& scene, int runs) {
  try {
    const fs::path tool = fs::read_symlink("/proc/self/exe").parent_path() / "manip";
    return bench::startupLine(
        bench::measureStartup(tool, vm["config"].as<std::string>(), scene.string(), runs),
        scene.stem().string());
  } catch (const std::exception& e) {
    return std::string("start-up: not measured (") + e.what() + ")";
  }
}

void writeOutputs(const po::variables_map& vm, const std::vector<bench::Run>& results,
                  const std::string& startup, bool merging, double seconds) {
  const fs::path out = vm["out"].as<std::string>();
  fs::create_directories(out);
  std::ofstream(out / "results.md")
      << bench::table(results, true) << (startup.empty() ? "" : "\n" + startup + "\n");
  std::ofstream(out / "plot.svg") << bench::plotSvg(results);
  std::ofstream(out / "runs.tsv") << bench::runsTsv(results);
  // A campaign's database is made from the shards' own logs (each names its machine).
  if (!merging)
    std::ofstream(out / "ompl.log") << bench::omplLog(
        results, "manip_suite", vm["time-limit"].as<double>(), vm["seed"].as<unsigned>(), seconds);
  std::cerr << "manip-bench: wrote " << (out / "results.md").string() << ", plot.svg, "
            << (merging ? "" : "ompl.log, ") << "runs.tsv\n";
}

// The runs of several --out folders (a campaign's shards), each run once.
std::vector<bench::Run> mergeRuns(const std::vector<std::string>& folders) {
  std::vector<bench::Run> all;
  std::set<std::tuple<std::string, std::string, unsigned>> seen;
  for (const auto& folder : folders)
    for (bench::Run& run : bench::readRunsTsv((fs::path(folder) / "runs.tsv").string())) {
      if (!seen.emplace(run.planner, run.scenario, run.seed).second)
        throw Error(folder + ": " + run.planner + " on " + run.scenario + " with seed " +
                    std::to_string(run.seed) +
                    " is in an earlier folder too (a shard given twice?)");
      all.push_back(std::move(run));
    }
  return all;
}

}  // namespace

int main(int argc, char** argv) {
  po::options_description options("manip-bench: compare planners on a scenario suite");
  options.add_options()("help,h", "this help")(
      "config",
      po::value<std::string>()->default_value(
          (bench::dataDir() / "config/handeye_sim.yaml").string()),
      "robot config: the arm, and every role the options below do not set")(
      "scenarios",
      po::value<std::string>()->default_value((bench::dataDir() / "benchmarks/scenarios").string()),
      "folder of scene files")(
      "planners",
      po::value<std::string>()->default_value(
          "native,ompl:RRTConnect,ompl:RRT,ompl:BiTRRT,ompl:KPIECE1,ompl:PRM"),
      "comma list of planner plugins, each NAME or NAME{YAML flow mapping of its parameters}; "
      "native = rrt_connect, ompl:NAME = ompl{planner: NAME}")(
      "collision", po::value<std::string>(),
      "comma list of collision_world plugins, the same way (sat2d, bullet, fcl short forms); "
      "default: "
      "the config's")("runs", po::value<int>()->default_value(10), "runs per planner and scenario")(
      "seed", po::value<unsigned>()->default_value(1), "first seed")(
      "time-limit", po::value<double>()->default_value(10.0), "seconds per request")(
      "shard", po::value<std::string>()->default_value("1/1"),
      "i/n: run every n-th run, starting with the i-th")(
      "merge", po::value<std::vector<std::string>>()->multitoken(),
      "instead of running: summarise the runs.tsv of these --out folders (a campaign's shards)")(
      "out", po::value<std::string>(), "folder for results.md, plot.svg, ompl.log and runs.tsv")(
      "startup-runs", po::value<int>()->default_value(5),
      "whole `manip check-config` and `manip plan` processes timed for the start-up line (0: "
      "none; the first shard only)");
  try {
    po::variables_map vm;
    if (!cli::parseCommandLine(argc, argv, options, vm)) return 0;
    const bool merging = vm.count("merge") > 0;
    if (merging)
      for (const char* option : {"config", "scenarios", "planners", "collision", "runs", "seed",
                                 "time-limit", "shard", "startup-runs"})
        if (vm.count(option) && !vm[option].defaulted())
          throw Error(std::string("--merge takes only --out, not --") + option);
    const int startup_runs = vm["startup-runs"].as<int>();
    if (startup_runs < 0 || startup_runs > 1000)
      throw Error("--startup-runs must be between 0 and 1000");
    SuiteStart suite;
    const auto started = std::chrono::steady_clock::now();
    const std::vector<bench::Run> results =
        merging ? mergeRuns(vm["merge"].as<std::vector<std::string>>()) : runSuite(vm, suite);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    std::cout << bench::table(results, false);
    int recheck_failures = 0;
    for (const auto& run : results) recheck_failures += run.solved && !run.recheck_passed;
    std::cout << "re-check failures: " << recheck_failures << " of " << results.size() << " runs\n";
    const bool times_startup = !merging && startup_runs > 0 && suite.first_shard;
    const std::string startup =
        times_startup ? startupLine(vm, suite.first_scene, startup_runs) : "";
    if (!startup.empty()) std::cout << startup << "\n";
    if (vm.count("out")) writeOutputs(vm, results, startup, merging, seconds);
    return recheck_failures == 0 ? 0 : 1;
  } catch (const std::exception& e) {
    std::cerr << "manip-bench: " << e.what() << "\n";
    return 2;
  }
}

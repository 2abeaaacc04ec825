// manip-bench: the planner comparison harness. Every scenario (a scene file with a request)
// is planned by every planner config with every collision plugin, `--runs` times with
// different seeds; each run's paths are re-checked independently. Results go to stdout as a
// table, and with --out to results.md, plot.svg and ompl.log (OMPL's benchmark log format).
//
//   build/bin/manip-bench --runs 20 --out bench-results
//   build/bin/manip-bench --shard 1/4 ...   (run a quarter of the runs; merge the ompl.log files)
#include <boost/program_options.hpp>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "bench_report.hpp"
#include "cli.hpp"
#include "manip/grasper.hpp"
#include "path_check.hpp"
#include "test_support.hpp"

namespace po = boost::program_options;
namespace fs = std::filesystem;
using namespace manip;

namespace {

std::vector<std::string> split(const std::string& text) {
  std::vector<std::string> parts;
  std::stringstream stream(text);
  std::string part;
  while (std::getline(stream, part, ','))
    if (!part.empty()) parts.push_back(part);
  return parts;
}

// A robot config for one planner and one collision plugin, written next to the others.
std::string writeConfig(const fs::path& folder, const fs::path& urdf, const std::string& planner,
                        const std::string& collision) {
  const std::string planner_entry =
      planner == "native" ? "{ plugin: rrt_connect }"
      : planner.rfind("ompl:", 0) == 0
          ? "{ plugin: ompl, planner: " + planner.substr(5) + " }"
          : throw Error("unknown planner '" + planner + "' (native or ompl:NAME)");
  if (collision != "sat2d" && collision != "bullet")
    throw Error("unknown collision plugin '" + collision + "' (sat2d or bullet)");
  const fs::path file =
      folder / (planner.substr(planner.find(':') + 1) + "_" + collision + ".yaml");
  std::ofstream(file)
      << "robot: { urdf: " << urdf.string() << ", base_link: base, tool_link: gripper }\nplugins:\n"
      << "  arm_model: { plugin: urdf_arm }\n  ik_solver: { plugin: planar3_analytic_ik }\n"
      << "  collision_world: { plugin: " << collision
      << "_collision }\n  planner: " << planner_entry << "\n"
      << "  motion_constraint: { plugin: cbracket }\n";
  return file.string();
}

bench::Run measure(Robot& robot, Grasper& grasper, const Scene& scene, Request request,
                   unsigned seed) {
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
  // The independent re-check: the unpadded scene, 10x the planner's resolution.
  auto world = test::makePlugin<CollisionWorld>("sat2d_collision", "{}", nullptr, &robot.arm());
  for (const auto& o : scene.objects) world->addObject(o.spec);
  run.recheck_passed = true;
  for (const Phase& phase : result.phases) {
    run.smoothing_time += phase.statistics.smoothing_time;
    run.collision_checks += phase.statistics.collision_checks;
    run.iterations += phase.statistics.iterations;
    for (size_t k = 1; k < phase.path.size(); ++k) {
      run.joint_length += (phase.path[k] - phase.path[k - 1]).norm();
      run.tool_length += (robot.arm().toolFrame(phase.path[k]).translation() -
                          robot.arm().toolFrame(phase.path[k - 1]).translation())
                             .head<2>()
                             .norm();
    }
    if (phase.name == "sweep") {  // pushes the movable pieces away on purpose: they no longer count
      for (const auto& o : scene.objects)
        if (o.movable) world->setObjectMode(o.spec.name, ObjectMode::ignored, phase.path.back());
      continue;
    }
    std::optional<test::BracketRule> rule;
    if (phase.name == "deliver") {
      world->setObjectMode(request.object, ObjectMode::attached, phase.path.front());
      rule = test::BracketRule{};
    }
    if (const auto problem =
            test::recheckPath(robot.arm(), *world, phase.path,
                              grasper.options().planning.check_resolution / 10, rule)) {
      run.recheck_passed = false;
      std::cerr << "manip-bench: re-check failed (seed " << seed << ", " << phase.name
                << "): " << *problem << "\n";
    }
    if (phase.name == "deliver")
      world->setObjectMode(request.object, ObjectMode::obstacle, phase.path.back());
  }
  return run;
}

}  // namespace

int main(int argc, char** argv) {
  po::options_description options("manip-bench: compare planners on a scenario suite");
  options.add_options()("help,h", "this help")(
      "scenarios",
      po::value<std::string>()->default_value(MANIP_SOURCE_DIR "/benchmarks/scenarios"),
      "folder of scene files")(
      "planners",
      po::value<std::string>()->default_value(
          "native,ompl:RRTConnect,ompl:RRT,ompl:BiTRRT,ompl:KPIECE1,ompl:PRM"),
      "comma list: native, ompl:NAME")(
      "collision", po::value<std::string>()->default_value("sat2d"), "comma list: sat2d, bullet")(
      "runs", po::value<int>()->default_value(10), "runs per planner and scenario")(
      "seed", po::value<unsigned>()->default_value(1), "first seed")(
      "time-limit", po::value<double>()->default_value(10.0), "seconds per request")(
      "shard", po::value<std::string>()->default_value("1/1"),
      "i/n: run every n-th run, starting with the i-th")(
      "out", po::value<std::string>(), "folder for results.md, plot.svg and ompl.log");
  try {
    po::variables_map vm;
    if (!cli::parseCommandLine(argc, argv, options, vm)) return 0;
    int shard = 1, shards = 1;
    if (std::sscanf(vm["shard"].as<std::string>().c_str(), "%d/%d", &shard, &shards) != 2 ||
        shard < 1 || shard > shards)
      throw Error("--shard must be i/n with 1 <= i <= n");
    std::vector<fs::path> files;
    for (const auto& entry : fs::directory_iterator(vm["scenarios"].as<std::string>()))
      if (entry.path().extension() == ".yaml") files.push_back(entry.path());
    std::sort(files.begin(), files.end());
    if (files.empty()) throw Error("no scene files in " + vm["scenarios"].as<std::string>());
    const fs::path configs =
        fs::temp_directory_path() / ("manip-bench-" + std::to_string(getpid()));
    fs::create_directories(configs);
    const fs::path urdf = fs::path(MANIP_SOURCE_DIR) / "robots/handeye/handeye.urdf";

    struct Setup {
      std::string name;
      std::unique_ptr<Robot> robot;
      std::unique_ptr<Grasper> grasper;
    };
    std::vector<Setup> setups;
    for (const auto& collision : split(vm["collision"].as<std::string>()))
      for (const auto& planner : split(vm["planners"].as<std::string>())) {
        Setup setup{planner + "/" + collision,
                    Robot::load(writeConfig(configs, urdf, planner, collision)), nullptr};
        GrasperOptions grasper_options;
        grasper_options.planning.time_limit = vm["time-limit"].as<double>();
        setup.grasper = std::make_unique<Grasper>(*setup.robot, grasper_options);
        setups.push_back(std::move(setup));
      }
    fs::remove_all(configs);

    const int runs = vm["runs"].as<int>();
    const long total = static_cast<long>(files.size() * setups.size()) * runs;
    std::vector<bench::Run> results;
    const auto started = std::chrono::steady_clock::now();
    long index = 0;
    for (const auto& file : files) {
      const Scene scene = Scene::load(file.string());
      if (!scene.request) throw Error(file.string() + ": no request to benchmark");
      Request request = *scene.request;
      request.time_limit = vm["time-limit"].as<double>();
      for (auto& setup : setups)
        for (int r = 0; r < runs; ++r, ++index) {
          if (index % shards != shard - 1) continue;
          bench::Run run = measure(*setup.robot, *setup.grasper, scene, request,
                                   vm["seed"].as<unsigned>() + static_cast<unsigned>(r));
          run.planner = setup.name;
          run.scenario = file.stem().string();
          results.push_back(run);
          if (results.size() % 50 == 0)
            std::cerr << "manip-bench: " << index + 1 << " of " << total << " runs ("
                      << file.stem().string() << ", " << setup.name << ")\n";
        }
    }
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    std::cout << bench::table(results, false);
    int recheck_failures = 0;
    for (const auto& run : results) recheck_failures += run.solved && !run.recheck_passed;
    std::cout << "re-check failures: " << recheck_failures << " of " << results.size() << " runs\n";
    if (vm.count("out")) {
      const fs::path out = vm["out"].as<std::string>();
      fs::create_directories(out);
      std::ofstream(out / "results.md") << bench::table(results, true);
      std::ofstream(out / "plot.svg") << bench::plotSvg(results);
      std::ofstream(out / "ompl.log")
          << bench::omplLog(results, "manip_suite", vm["time-limit"].as<double>(),
                            vm["seed"].as<unsigned>(), seconds);
      std::cerr << "manip-bench: wrote " << (out / "results.md").string()
                << ", plot.svg and ompl.log\n";
    }
    return recheck_failures == 0 ? 0 : 1;
  } catch (const std::exception& e) {
    std::cerr << "manip-bench: " << e.what() << "\n";
    return 2;
  }
}

// One arm of the family (arm_family.hpp) on the benchmark suite: every move_to scene, fitted to
// the arm, planned by the reference planner (tests/reference, the judge of what can be solved)
// and by the product's Grasper, each answer re-checked by check::recheckResult and its delivery
// measured against the target by forward kinematics. The arm-family test runs a few arms; the
// manip-arm-family benchmark runs the whole family and prints the table.
#pragma once

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "arm_family.hpp"
#include "manip/check/path_recheck.hpp"
#include "manip/grasper.hpp"
#include "manip/robot.hpp"
#include "reference_planner.hpp"
#include "test_support.hpp"

namespace manip::test {

struct FamilyOptions {
  double reference_time = 20.0;  // s per scene for the reference planner
  double product_time = 30.0;    // s per scene for the product (the suite's own limit)
  bool reference = true;         // false: the product alone (every scene counts)
};

struct SceneOutcome {
  std::string scene;
  bool reference_solved = false;
  bool product_solved = false;
  std::vector<std::string> problems;  // the product's answer, re-checked
  std::string product_message;        // why it failed
  double product_time = 0.0;          // s, planning
};

struct ArmOutcome {
  std::string arm;  // what it is
  std::vector<SceneOutcome> scenes;
  int referenceSolved() const {
    return static_cast<int>(std::count_if(
        scenes.begin(), scenes.end(), [](const SceneOutcome& s) { return s.reference_solved; }));
  }
  // Scenes the reference solved that the product did not solve with a clean re-check.
  std::vector<std::string> missed() const {
    std::vector<std::string> names;
    for (const SceneOutcome& s : scenes)
      if (s.reference_solved && !(s.product_solved && s.problems.empty())) names.push_back(s.scene);
    return names;
  }
};

// The suite's move_to scenes (sweeps are not pushes of one piece), sorted by name; with `only`,
// those whose names it lists.
inline std::vector<std::filesystem::path> suiteMoveScenes(
    const std::filesystem::path& folder, const std::vector<std::string>& only = {}) {
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(folder))
    if (entry.path().extension() == ".yaml" &&
        (only.empty() ||
         std::find(only.begin(), only.end(), entry.path().stem().string()) != only.end())) {
      const Scene scene = Scene::load(entry.path().string());
      if (scene.request && scene.request->type == RequestType::move_to)
        files.push_back(entry.path());
    }
  std::sort(files.begin(), files.end());
  return files;
}

// Problems with a move_to answer beyond the re-check: the deliver phase must end with the tool
// within `tolerance` of the target.
inline std::vector<std::string> checkAnswer(const Robot& robot, const CollisionWorld& empty,
                                            const Scene& scene, const Request& request,
                                            const GraspResult& result, double tolerance) {
  std::vector<std::string> problems =
      check::recheckResult(robot.arm(), empty, scene, request, result, 0.0005, check::PushRule{});
  const auto deliver = std::find_if(result.phases.begin(), result.phases.end(),
                                    [](const Phase& p) { return p.kind == PhaseKind::deliver; });
  if (deliver == result.phases.end() || deliver->path.empty()) {
    problems.push_back("no deliver phase");
  } else {
    const PlanarPose end = robot.arm().toolPose(deliver->path.back());
    const double off = (Eigen::Vector2d(end.x, end.y) - *request.target).norm();
    if (off > tolerance)
      problems.push_back("delivered " + std::to_string(off * 1000) + " mm from the target");
  }
  return problems;
}

// `robot` on every scene of `files`, fitted by `fit`.
inline ArmOutcome runArm(Robot& robot, const std::string& name,
                         const std::vector<std::filesystem::path>& files, const SceneFit& fit,
                         const FamilyOptions& options) {
  ArmOutcome outcome;
  outcome.arm = name;
  const auto empty = makePlugin<CollisionWorld>("sat2d_collision", "{}", nullptr, &robot.arm());
  Grasper grasper(robot);
  for (const std::filesystem::path& file : files) {
    const Scene scene = fittedScene(Scene::load(file.string()), fit);
    SceneOutcome s;
    s.scene = file.stem().string();
    if (options.reference) {
      Request request = *scene.request;
      reference::ReferenceOptions reference_options;
      reference_options.time_limit = options.reference_time;
      const GraspResult answer =
          reference::planMoveTo(robot.arm(), *empty, scene, request, reference_options);
      s.reference_solved =
          answer.ok && checkAnswer(robot, *empty, scene, request, answer, 0.005).empty();
    } else {
      s.reference_solved = true;
    }
    Request request = *scene.request;
    request.time_limit = options.product_time;
    const GraspResult result = grasper.plan(scene, request);
    s.product_solved = result.ok;
    s.product_time = result.planning_time;
    if (result.ok)
      s.problems =
          checkAnswer(robot, *empty, scene, request, result, grasper.options().placement_tolerance);
    else
      s.product_message = result.message;
    outcome.scenes.push_back(std::move(s));
  }
  return outcome;
}

// The family's arm of `seed` (the first that fits from it), written into `dir` and run.
inline ArmOutcome runFamilyArm(unsigned seed, const std::filesystem::path& dir,
                               const std::vector<std::filesystem::path>& files,
                               const FamilyOptions& options) {
  const PlanarArmSpec arm = fittingPlanarArm(seed);
  const std::unique_ptr<Robot> robot = Robot::load(writePlanarArm(arm, dir).string());
  return runArm(*robot, arm.describe(), files, *fitScenes(arm), options);
}

}  // namespace manip::test

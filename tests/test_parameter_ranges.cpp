// Every numeric parameter of the first-party plugins and of the Grasper has a range in which a
// query finishes in reasonable time and memory: a value outside it is refused while the config
// loads, at its key's file:line:column with the range in the message, and the bounds themselves
// load. Users found `rrt_connect { initial_capacity: 2000000000 }` accepted (then bad_alloc in
// `manip plan`) and `sim { time_step: 1e-300 }` accepted (then `manip run` never finished).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <chrono>
#include <regex>

#include "manip/grasper.hpp"
#include "manip/robot.hpp"
#include "manip/scene.hpp"
#include "test_support.hpp"

using ::testing::HasSubstr;

namespace manip {
namespace {

struct Roles {
  std::string planner = "{ plugin: rrt_connect }";
  std::string constraint = "{ plugin: cbracket }";
  std::string actuator = "{ plugin: sim }";
  std::string camera;   // none unless given
  std::string grasper;  // the section's body, indented by two spaces; none unless given
};

// The Hand/Eye sim setup with `roles`: the planner on line 9, the constraint on 10, the
// actuator on 11, a camera on 12; the grasper section's keys start on line 13.
std::string configText(const Roles& roles) {
  std::string text = "robot:\n  urdf: " + test::handEyeUrdf() +
                     "\n  base_link: base\n  tool_link: gripper\nplugins:\n"
                     "  arm_model: { plugin: urdf_arm }\n"
                     "  ik_solver: { plugin: planar3_analytic_ik }\n"
                     "  collision_world: { plugin: sat2d_collision }\n"
                     "  planner: " +
                     roles.planner +
                     "\n"
                     "  motion_constraint: " +
                     roles.constraint +
                     "\n"
                     "  actuator: " +
                     roles.actuator + "\n";
  if (!roles.camera.empty()) text += "  camera: " + roles.camera + "\n";
  if (!roles.grasper.empty()) text += "grasper:\n" + roles.grasper;
  return text;
}

std::string calibrationFile() {
  return (test::sourceDir() / "config/handeye_camera.yaml").string();
}

struct ParameterRangesTest : ::testing::Test {
  test::TempDir dir;

  std::string write(const Roles& roles) { return dir.write("robot.yaml", configText(roles)); }

  // Loading must fail at `line` with every one of `parts` in the message.
  void expectRefused(const Roles& roles, int line, const std::vector<std::string>& parts) {
    const std::string file = write(roles);
    try {
      Robot::load(file);
      ADD_FAILURE() << "loaded:\n" << configText(roles);
    } catch (const ConfigError& e) {
      EXPECT_EQ(e.line(), line) << e.what();
      EXPECT_THAT(e.what(), HasSubstr(file + ":" + std::to_string(line) + ":")) << e.what();
      for (const std::string& part : parts) EXPECT_THAT(e.what(), HasSubstr(part));
    }
  }
  void expectLoads(const Roles& roles) {
    EXPECT_NO_THROW(Robot::load(write(roles))) << configText(roles);
  }
};

TEST_F(ParameterRangesTest, AHugeTreeCapacityIsRefusedNamingTheMaximum) {
  Roles roles;
  roles.planner = "{ plugin: rrt_connect, initial_capacity: 2000000000 }";
  expectRefused(roles, 9,
                {"planner 'rrt_connect': 'initial_capacity' must be at least 16 and at most "
                 "1000000 nodes (got 2000000000)",
                 "MB"});
  roles.planner = "{ plugin: rrt_connect, initial_capacity: 1000001 }";
  expectRefused(roles, 9, {"'initial_capacity'", "at most 1000000"});
  roles.planner = "{ plugin: rrt_connect, initial_capacity: 1000000 }";
  expectLoads(roles);
}

TEST_F(ParameterRangesTest, ThePlannerStillPlansWithTheLargestCapacity) {
  Roles roles;
  roles.planner = "{ plugin: rrt_connect, initial_capacity: 1000000 }";
  const auto robot = Robot::load(write(roles));
  Scene scene = Scene::load((test::sourceDir() / "config/scenes/move_to_centre.yaml").string());
  resetSimulation(*robot, scene);
  Grasper grasper(*robot);
  const GraspResult result = grasper.plan(scene, *scene.request);
  EXPECT_TRUE(result.ok) << result.message;
}

TEST_F(ParameterRangesTest, APhysicsStepTooSmallToFinishIsRefused) {
  Roles roles;
  for (const std::string step : {"1e-300", "1e-5", "0.0000999", "0.03", "-1"}) {
    roles.actuator = "{ plugin: sim, time_step: " + step + " }";
    expectRefused(roles, 11,
                  {"actuator 'sim': 'time_step' must be at least 0.0001 and at most 0.02 s"});
  }
  roles.actuator = "{ plugin: sim, time_step: 0.0001 }";
  expectLoads(roles);
  roles.actuator = "{ plugin: sim, time_step: 0.02 }";
  expectLoads(roles);
}

TEST_F(ParameterRangesTest, TheSmallestPhysicsStepStillRunsAMotion) {
  Roles roles;
  roles.actuator = "{ plugin: sim, time_step: 0.0001, settle_time: 0 }";
  const auto robot = Robot::load(write(roles));
  Trajectory trajectory;
  trajectory.points = {JointVector::Zero(3), JointVector::Constant(3, 0.2)};
  trajectory.times = {0.0, 1.0};
  const auto started = std::chrono::steady_clock::now();
  EXPECT_TRUE(robot->actuator()->execute(trajectory).ok);
  // 10,000 steps of an empty table: far under a minute even under the sanitizers.
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count(),
            60.0);
}

TEST_F(ParameterRangesTest, SimulatorParametersHaveWorkingRanges) {
  Roles roles;
  for (const auto& [entry, why] : std::vector<std::pair<std::string, std::string>>{
           {"settle_time: 1e9", "'settle_time' must not be negative or more than 10 s"},
           {"record_rate: 1e9", "'record_rate' must be at least 1 and at most 1000 frames/s"},
           {"record_rate: 0", "'record_rate' must be at least 1"},
           {"density: 1e-300", "'density' must be at least 10 and at most 30000 kg/m^3"},
           {"friction: 1e300", "'friction' must not be negative or more than 10"}}) {
    roles.actuator = "{ plugin: sim, " + entry + " }";
    expectRefused(roles, 11, {why});
  }
  roles.actuator = "{ plugin: sim, settle_time: 10, record_rate: 1000, density: 30000 }";
  expectLoads(roles);
}

TEST_F(ParameterRangesTest, LatticeParametersHaveWorkingRanges) {
  Roles roles;
  for (const auto& [entry, why] : std::vector<std::pair<std::string, std::string>>{
           {"lattice_max_states: 2000000000", "at most 1000000 states (got 2000000000)"},
           {"lattice_cell: 1e-300", "'lattice_cell' must be at least 0.0005 and at most 0.05 m"},
           {"lattice_heading_cell: 1e-9", "'lattice_heading_cell' must be at least 0.00872665"},
           {"lattice_push_length: 1e300", "'lattice_push_length' must be at least 0.001"},
           {"lattice_waypoint_spacing: 1e-300", "'lattice_waypoint_spacing' must be at least"},
           {"lattice_waypoint_turn: 1e-300", "'lattice_waypoint_turn' must be at least"},
           {"lattice_turn_angle: 100", "'lattice_turn_angle' must be at least"},
           {"lattice_goal_reach: 1e300", "'lattice_goal_reach' must be at least 0.001"},
           {"lattice_meet_tries: 2000000000",
            "'lattice_meet_tries' must be at least 1 and at most 64"},
           {"lattice_weight: 1e300", "'lattice_weight' must be at least 1 and at most 100"},
           {"restart_after: 2000000000", "'restart_after' must be at least 1 and at most 1000000"},
           {"direct_attempts: -1", "'direct_attempts' must not be negative or more than 1000"}}) {
    roles.planner = "{ plugin: rrt_connect, " + entry + " }";
    expectRefused(roles, 9, {"planner 'rrt_connect': ", why});
  }
  roles.planner =
      "{ plugin: rrt_connect, lattice_max_states: 1000000, lattice_cell: 0.0005, "
      "lattice_heading_cell: 0.0087267, lattice_waypoint_spacing: 0.0005, restart_after: 1000000 }";
  expectLoads(roles);
}

TEST_F(ParameterRangesTest, MotionConstraintParametersHaveWorkingRanges) {
  Roles roles;
  for (const auto& [entry, why] : std::vector<std::pair<std::string, std::string>>{
           {"turn_radius: 1000000", "'turn_radius' must be at most 0.1 m (got 1e+06)"},
           {"walk_step: 1e-300", "'walk_step' must be at least"},
           {"waypoint_spacing: 1e-300", "'waypoint_spacing' must be at least 0.0005"},
           {"waypoint_turn: 1e-300", "'waypoint_turn' must be at least"},
           {"max_joint_jump: 1e300", "'max_joint_jump' must be at least 0.05 and at most"}}) {
    roles.constraint = "{ plugin: cbracket, " + entry + " }";
    expectRefused(roles, 10, {"motion_constraint 'cbracket': ", why});
  }
  roles.constraint = "{ plugin: cbracket, waypoint_spacing: 0.0005, max_joint_jump: 0.05 }";
  expectLoads(roles);
}

TEST_F(ParameterRangesTest, OmplParametersAreCheckedBeforeOmplSeesThem) {
  Roles roles;
  for (const auto& [entry, why] : std::vector<std::pair<std::string, std::string>>{
           // OMPL wraps -1 to 2^32 - 1 neighbours and reserves for them: bad_alloc.
           {"planner: PRM, parameters: { max_nearest_neighbors: -1 }",
            "OMPL PRM parameter 'max_nearest_neighbors' must be a whole number from 1 to 1000"},
           // OMPL reads "1e300" as 1.
           {"planner: RRTstar, parameters: { number_sampling_attempts: 1e300 }",
            "from 1 to 100000"},
           // OMPL throws a plain std::runtime_error for a word given for a real.
           {"parameters: { range: fast }", "OMPL RRTConnect parameter 'range' must be a finite"},
           {"parameters: { range: -1 }", "from 0.001 to 10, or 0 for OMPL's default (got -1)"},
           // OMPL takes any word but 0 and false for true.
           {"parameters: { intermediate_states: maybe }", "must be true or false"},
           {"carrying_waypoint_spacing: 1e-300", "'carrying_waypoint_spacing' must be at least"},
           {"carrying_range: 1e300", "'carrying_range' must be at least 0.001 and at most 1 m"},
           {"carrying_margin: 1e300", "'carrying_margin' must be at least 0.01 and at most 1 m"},
           {"process_seed: 0", "'process_seed' must be at least 1"}}) {
    roles.planner = "{ plugin: ompl, " + entry + " }";
    expectRefused(roles, 9, {why});
  }
  roles.planner =
      "{ plugin: ompl, planner: PRM, parameters: { max_nearest_neighbors: 1000 }, "
      "carrying_waypoint_spacing: 0.0005 }";
  expectLoads(roles);
  roles.planner = "{ plugin: ompl, parameters: { range: 0, intermediate_states: true } }";
  expectLoads(roles);
}

TEST_F(ParameterRangesTest, CameraImagesCannotNeedGigabytes) {
  // The shipped calibration with an image of 8192 x 8192 pixels (the calibration file's own
  // limit): the board stays inside it.
  std::string text = test::readFile(calibrationFile());
  text = std::regex_replace(text, std::regex("image: \\{ width: 640, height: 480 \\}"),
                            "image: { width: 8192, height: 8192 }");
  ASSERT_NE(text.find("8192"), std::string::npos);
  const std::string large = dir.write("large_camera.yaml", text);
  Roles roles;
  roles.camera = "{ plugin: sim_camera, calibration: " + large + " }";
  expectRefused(roles, 12, {"camera 'sim_camera': ", "8192 x 8192", "at most 4194304 pixels"});
  roles.camera = "{ plugin: v4l2_camera, device: /dev/video-none, calibration: " + large + " }";
  expectRefused(roles, 12, {"camera 'v4l2_camera': ", "8192 x 8192", "at most 8847360 pixels"});
  for (const auto& [entry, why] : std::vector<std::pair<std::string, std::string>>{
           {"blur: 1e6", "'blur' must be at most 10 pixels"},
           {"noise: 1e300", "'noise' must be at most 50 grey levels"},
           {"pose_error: 1e300", "'pose_error' must be at most 0.05 m"},
           {"pose_error_deg: 1e300", "'pose_error_deg' must be at most 5 deg"},
           {"colour_cast: 5", "'colour_cast' must be under 0.9"},
           {"gradient: 5", "'gradient' must be under 0.9"}}) {
    roles.camera = "{ plugin: sim_camera, calibration: " + calibrationFile() + ", " + entry + " }";
    expectRefused(roles, 12, {why});
  }
  roles.camera = "{ plugin: sim_camera, calibration: " + calibrationFile() +
                 ", blur: 10, noise: 50, pose_error: 0.05, pose_error_deg: 5 }";
  expectLoads(roles);
}

TEST_F(ParameterRangesTest, GrasperOptionsHaveWorkingRanges) {
  Roles roles;
  for (const auto& [body, line, why] : std::vector<std::tuple<std::string, int, std::string>>{
           {"  heading_step: 1e-300\n", 13, "'heading_step' must be at least 0.00872665"},
           {"  line_step: 1e-300\n", 13, "'line_step' must be at least 0.0005 and at most 0.05 m"},
           {"  approach_distance: 1e300\n", 13, "'approach_distance' must be at least 0.005"},
           {"  max_joint_speed: 1e-300\n", 13, "'max_joint_speed' must be at least 0.05"},
           {"  max_joint_acceleration: 1e-300\n", 13, "'max_joint_acceleration' must be at"},
           {"  max_replans: 2000000000\n", 13,
            "'max_replans' must not be negative or more than 10"},
           {"  padding: 1e300\n", 13, "'padding' must not be negative or more than 0.05 m"},
           {"  placement_tolerance: 1e300\n", 13, "'placement_tolerance' must be at least 0.001"},
           {"  planning:\n    step_size: 1e-300\n", 14, "'step_size' must be at least 0.01"},
           {"  planning:\n    check_resolution: 1e-300\n", 14,
            "grasper.planning: 'check_resolution' must be at least 0.0005 and at most 0.05 rad"},
           {"  planning:\n    max_iterations: 2000000000\n", 14,
            "'max_iterations' must be at least 1 and at most 1000000 iterations"},
           {"  relocation:\n    spot_directions: 2000000000\n", 14,
            "grasper.relocation: 'spot_directions' must be at least 1 and at most 360"},
           {"  relocation:\n    staging_directions: 2000000000\n", 14,
            "'staging_directions' must be at least 1 and at most 360"},
           {"  relocation:\n    max_blockers: 2000000000\n", 14, "'max_blockers' must not be"},
           {"  relocation:\n    max_spots: 2000000000\n", 14, "'max_spots' must not be negative"},
           {"  relocation:\n    max_staging_spots: 2000000000\n", 14, "more than 50 spots"},
           {"  relocation:\n    max_nudges: 2000000000\n", 14, "more than 20 objects"},
           {"  relocation:\n    max_attempt_time: 1e300\n", 14, "at most 3600 s"},
           {"  relocation:\n    clearance: 1e300\n", 14, "'clearance' must not be negative"},
           {"  relocation:\n    spot_distances: [0.1, 1e300]\n", 14,
            "every spot distance must be at least 0.001 and at most 0.5 m"},
           {"  relocation:\n    staging_distances: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, "
            "0, 0, 0, 0, 0, 0]\n",
            14, "every staging distance must be positive"},
           {"  relocation:\n    staging_distances: [0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1, "
            "0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1]\n",
            14, "'staging_distances' must have at most 20 distances (got 21)"}}) {
    roles.grasper = body;
    expectRefused(roles, line, {why});
  }
  roles.grasper =
      "  heading_step: 0.0087267\n  line_step: 0.0005\n  max_joint_speed: 0.05\n"
      "  planning: { step_size: 0.01, check_resolution: 0.0005, max_iterations: 1000000 }\n"
      "  relocation: { spot_directions: 360, staging_directions: 360 }\n";
  expectLoads(roles);
}

TEST_F(ParameterRangesTest, SceneRequestsCannotAskForHoursOrTooManyJoints) {
  const std::string base = "objects: []\nrequest: { type: rest, time_limit: ";
  try {
    Scene::load(dir.write("scene.yaml", base + "1e300 }\n"));
    ADD_FAILURE() << "a time limit of 1e300 s loaded";
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.what(), HasSubstr("request time_limit must be at most 3600 s (got 1e300)"));
  }
  EXPECT_NO_THROW(Scene::load(dir.write("scene.yaml", base + "3600 }\n")));
  // A JointVector holds kMaxJoints values in place: a ninth would be written past its end.
  try {
    Scene::load(dir.write("scene.yaml", "arm: [0, 0, 0, 0, 0, 0, 0, 0, 0]\n"));
    ADD_FAILURE() << "nine joint values loaded";
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.what(), HasSubstr("scene.yaml:1:"));
    EXPECT_THAT(e.what(), HasSubstr("arm has 9 joint values; an arm has at most 8"));
  }
  EXPECT_NO_THROW(Scene::load(dir.write("scene.yaml", "arm: [0, 0, 0, 0, 0, 0, 0, 0]\n")));
}

}  // namespace
}  // namespace manip

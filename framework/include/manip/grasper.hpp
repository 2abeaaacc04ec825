// The Grasper: a manipulation request in, planned (and executed) phases out, or a precise
// error. It follows the six steps of the seed thesis for moving an object:
//   1 grasp configurations: IK around the object every 5 deg of heading, collision-free, each
//     with a straight approach along the fingers so the piece is not knocked on the way in
//   2 grasp path: the planner, unconstrained, to any of them
//   3 deliver configurations: IK at the destination with the piece in the bracket
//   4 deliver path: the planner WITH the motion constraint, the piece attached to the tool
//   5 disengage: back off along the fingers, then to the rest state, unconstrained
//   6 execute on the actuator; where it can observe objects, check the piece arrived and
//     re-plan if it slipped (the thesis left this as future work)
//
//   auto robot = manip::Robot::load("config/handeye_sim.yaml");
//   const auto scene = manip::Scene::load("scene.yaml");
//   manip::resetSimulation(*robot, scene);  // a simulator starts from the scene
//   manip::Grasper grasper(*robot);
//   auto result = grasper.run(scene, manip::Request::moveTo("blue1", {0.23, -0.23}));
#pragma once

#include <string>
#include <vector>

#include "manip/robot.hpp"
#include "manip/scene.hpp"

namespace manip {

enum class ErrorKind {
  none,
  invalid_request,
  no_grasp_state,
  no_grasp_path,
  no_deliver_state,
  no_deliver_path,
  no_rest_path,
  lost_object,
  pickup_unreachable,
  dropoff_unreachable,
  start_in_collision,
  timeout,
  actuator_fault,
  interrupted,    // the run was asked to stop (Actuator::requestStop: Ctrl-C, SIGTERM)
  no_goal_state,  // move_joints, move_pose: the goal collides, or IK found no pose there
  no_path         // move_joints, move_pose: no collision-free path to the goal
};
const char* toString(ErrorKind kind);

// The broad phase of every request: `scene` without the objects that no body of the arm (whose
// reach is armReach()) nor a piece it carries can touch: farther from the base than `reach`
// plus the largest movable object's footprint and twice `padding`. The object named `keep`
// always stays (a request for a piece out of reach fails with its own reason).
MANIP_API Scene objectsWithinReach(const Scene& scene, double reach, double padding,
                                   const std::string& keep);

// How a move looks for objects to push out of its way, or a place to set the moved piece down
// on the way (Request::relocate).
struct RelocationOptions {
  double direct_share = 0.3;       // of the request's time, for the move without relocation
  int max_blockers = 4;            // movable objects tried as the one in the way
  int max_spots = 6;               // places tried for each, nearest first
  double attempt_share = 0.35;     // of the time left, for each sub-move planned
  double max_attempt_time = 20.0;  // s, at most, for each sub-move planned
  double clearance = 0.03;         // m, a spot keeps this much room around the other objects
  std::vector<double> spot_distances{0.07, 0.10, 0.13, 0.17};  // m, rings around the blocker
  int spot_directions = 12;                                    // points on each ring
  // Setting the moved piece itself down on the way and taking it again from another side
  // (its IK branch may change there, which it cannot while carried): tried when no blocker
  // helps, at most `max_staging_spots` places on rings around the target.
  int max_staging_spots = 6;
  std::vector<double> staging_distances{0.10, 0.14, 0.18};  // m, rings around the target
  int staging_directions = 16;                              // points on each ring
  // Last, nudging one of the `max_nudges` movable objects nearest the arm's base outwards by
  // `nudge_distance`, then the move, directly or with a set-down: a few millimetres there
  // widen the room the arm folds through. A nudge is within a restore's margin: not pushed back.
  int max_nudges = 3;
  double nudge_distance = 0.005;  // m; above 0, at most half of placement_tolerance
};

struct GrasperOptions {
  double heading_step = 5.0 * 3.141592653589793 / 180.0;  // rad, between sampled headings
  double approach_distance = 0.045;    // m, straight approach and retreat along the fingers
  double line_step = 0.005;            // m, between IK points on straight tool lines
  double padding = 0.001;              // m, added to every object while planning
  double placement_tolerance = 0.010;  // m, how far from the target a delivered piece may end
  int max_replans = 2;
  double max_joint_speed = 0.6;         // rad/s when executing
  double max_joint_acceleration = 2.0;  // rad/s^2 when executing
  // A joint-space search that has not connected in 30,000 iterations is in a pocket it will not
  // leave (docs/formats.md): it says so instead of spending the time limit.
  PlanningParameters planning{0.1, 0.005, 30000, 5.0, 1, true};
  RelocationOptions relocation;

  // The defaults, with what the robot config's `grasper` section sets (docs/formats.md).
  // Throws ConfigError at the key for an unknown key or a value out of range.
  static GrasperOptions fromConfig(const RobotConfig& config);
};

// What a phase of a plan does; the JSON result and replays write it as its name (toString).
enum class PhaseKind { grasp, deliver, disengage, rest, approach, sweep, move };
const char* toString(PhaseKind kind);

struct Phase {
  PhaseKind kind = PhaseKind::grasp;
  std::string object;  // the object this phase grasps, carries or leaves ("" for none)
  Path path;
  double planning_time = 0.0;     // s, planning and smoothing
  PlanningStatistics statistics;  // from the planner (empty for phases computed directly)
};

// An object a move pushed out of its way: from where to where, and whether it was put back. An
// entry naming the moved object itself is where it was set down on the way and taken again;
// `nudged`, an object near the arm's base pushed a few millimetres outwards (not put back).
struct Relocation {
  std::string object;
  PlanarPose from, to;
  bool restored = false;
  bool nudged = false;
};

struct GraspResult {
  bool ok = false;
  RequestType request = RequestType::move_to;
  ErrorKind error = ErrorKind::none;
  std::string message;
  std::string failed_step;  // which of the steps above, for errors
  // With relocations: aside, the move, back (restore), in order; with a set-down, the move to
  // where it is set down (grasp, deliver), then the move on from there.
  std::vector<Phase> phases;
  std::vector<Relocation> relocations;
  double planning_time = 0.0;  // s, all phases (and re-plans)
  int replans = 0;
  std::vector<ObjectState> objects;  // after run(), where the actuator saw them
  // For actuator_fault: the phase being executed and what the actuator said about the fault.
  std::string fault_phase;
  ExecutionResult fault;
};

class MANIP_API Grasper {
 public:
  // With the options of the robot's config (its `grasper` section), or with `options`.
  explicit Grasper(Robot& robot);
  Grasper(Robot& robot, GrasperOptions options);

  // Plans the request in `scene`, executing nothing. Planning happens in a copy of the robot's
  // collision world holding the scene; the robot's own world is left as it is.
  GraspResult plan(const Scene& scene, const Request& request);
  // Plans, executes on the robot's actuator and, where the actuator observes objects, checks
  // the result and re-plans from what it sees. `scene` is what is on the table now: a
  // simulator must have been set to it (resetSimulation) by the caller.
  GraspResult run(const Scene& scene, const Request& request);
  // The execution half of run(): executes `planned`, what plan() returned for `request` (or
  // for the same request as check_movable) in `scene`, and verifies it as run() does. The table
  // must not have changed since: a caller that planned to decide something (a game choosing a
  // square) need not plan the same move twice. A failed plan, or a plan-only `request`, is
  // handed back as it is.
  GraspResult execute(const Scene& scene, const Request& request, GraspResult planned);
  // Why `planned`, what plan() returned for `request` on another table, does not hold on
  // `scene`; empty when it does. For a table seen a few millimetres off the one planned on:
  // the plan must start at the scene's arm, and every phase be collision-free, as planning has
  // it (padding included), against where each object stands at that moment; a carried piece
  // is carried where it stands relative to the bracket when the carry begins, and must end
  // within half the placement tolerance of the target. A piece the plan takes seen closer to
  // the bracket's back plate than the plan's hold allows is a collision, like any other.
  // Sweeps are not checked (always a reason). When empty, execute(scene, request, planned)
  // runs it.
  std::string revalidate(const Scene& scene, const Request& request,
                         const GraspResult& planned) const;

  const GrasperOptions& options() const { return options_; }

 private:
  bool executePhases(GraspResult& result);  // false with result.fault and fault_phase set
  // Executes `planned` and verifies it, re-planning from what is seen when the piece slipped;
  // `current` becomes what is on the table afterwards.
  GraspResult follow(Scene& current, const Request& request, GraspResult planned);
  // A plan with relocations, one object's move at a time, each followed as above.
  GraspResult followSteps(Scene& current, const Request& request, GraspResult planned);
  // Step 6: whether the piece arrived; fills the error when it did not and cannot be re-planned.
  // Returns true when the result is final (arrived, or lost).
  bool verified(const Scene& scene, const Request& request, int attempt, GraspResult& result);

  Robot& robot_;
  GrasperOptions options_;
  double reach_ = 0.0;  // m, about the base: objects beyond it (and a carried piece) are left out
};

// "moved blue1 to (x, y), pushing green3 from (..) to (..) and back on the way", or
// "<request> <done>" for other requests.
MANIP_API std::string doneMessage(const Request& request, const GraspResult& result,
                                  const char* done);

// Sets a simulating actuator to the scene: the arm where the scene has it, exactly the scene's
// objects on the table. Any other actuator is left alone (a real table is what it is).
MANIP_API void resetSimulation(Robot& robot, const Scene& scene);

}  // namespace manip

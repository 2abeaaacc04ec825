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
//   manip::Grasper grasper(*robot);
//   auto result = grasper.run(manip::Scene::load("scene.yaml"), manip::Request::moveTo("blue1",
//   {0.23, -0.23}));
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
  actuator_fault
};
const char* toString(ErrorKind kind);

struct GrasperOptions {
  double heading_step = 5.0 * 3.141592653589793 / 180.0;  // rad, between sampled headings
  double approach_distance = 0.045;    // m, straight approach and retreat along the fingers
  double line_step = 0.005;            // m, between IK points on straight tool lines
  double padding = 0.001;              // m, added to every object while planning
  double placement_tolerance = 0.010;  // m, how far from the target a delivered piece may end
  int max_replans = 2;
  double max_joint_speed = 0.6;         // rad/s when executing
  double max_joint_acceleration = 2.0;  // rad/s^2 when executing
  PlanningParameters planning{0.1, 0.005, 1000000, 5.0, 1, true};
};

struct Phase {
  std::string name;  // grasp, deliver, disengage, rest, approach, sweep
  Path path;
  double planning_time = 0.0;     // s, planning and smoothing
  PlanningStatistics statistics;  // from the planner (empty for phases computed directly)
};

struct GraspResult {
  bool ok = false;
  RequestType request = RequestType::move_to;
  ErrorKind error = ErrorKind::none;
  std::string message;
  std::string failed_step;  // which of the steps above, for errors
  std::vector<Phase> phases;
  double planning_time = 0.0;  // s, all phases (and re-plans)
  int replans = 0;
  std::vector<ObjectState> objects;  // after run(), where the actuator saw them
};

class MANIP_API Grasper {
 public:
  explicit Grasper(Robot& robot, GrasperOptions options = {});
  ~Grasper();  // takes out of the collision world what it put in
  Grasper(const Grasper&) = delete;
  Grasper& operator=(const Grasper&) = delete;

  // Plans the request in `scene`, executing nothing.
  GraspResult plan(const Scene& scene, const Request& request);
  // Plans, executes on the robot's actuator and, where the actuator observes objects, checks
  // the result and re-plans from what it sees. A simulator is first set to `scene`.
  GraspResult run(const Scene& scene, const Request& request);

  const GrasperOptions& options() const { return options_; }

 private:
  void loadWorld(const Scene& scene);
  bool execute(const GraspResult& plan, std::string& fault);

  Robot& robot_;
  GrasperOptions options_;
  std::vector<std::string> loaded_;  // objects this Grasper put into the collision world
};

}  // namespace manip

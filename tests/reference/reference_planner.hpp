// An independent reference planner for move_to requests on planar 3R arms with a c-bracket,
// the judge of what can be solved: when it solves a scene, the product's planners must too. It
// shares no code with them and is meant to be simple and obviously correct, not fast:
//   grasp      joint-space RRT-Connect to a point 45 mm in front of the piece, then a straight
//              line of the tool along its fingers into it;
//   deliver    the piece attached, a search over the bracket pose: one tree grown forward from
//              the holds, one backward from the target, joined where a motion between them is
//              clear. Every edge turns in place about the bracket centre, pushes straight
//              within max_push_angle of the fingers and may turn in place again, mapped to
//              joints by closed-form IK at fine spacing on one elbow branch; every joint
//              segment is checked for collisions and judged by the data sheet's carrying rule
//              (reference_kinematics.hpp), and the whole carried path again by the re-checker's
//              judge (manip/check/push_rule.hpp) before it is returned;
//   disengage  the piece released, the tool backs out 45 mm along its fingers;
//   rest       joint-space RRT-Connect to the rest configuration (omitted for RestType::stay).
// Deterministic for a seed, as long as the time limit is not what stops it.
#pragma once

#include <cmath>

#include "manip/arm_model.hpp"
#include "manip/collision_world.hpp"
#include "manip/grasper.hpp"
#include "manip/scene.hpp"

namespace manip::reference {

struct ReferenceOptions {
  double time_limit = 20.0;  // s, for the whole request
  unsigned seed = 1;
  // Pushes are planned within max_push_angle of the fingers and each carried segment is judged
  // at carry_check_angle, both under the data sheet's 40 deg.
  double max_push_angle = 35.0 * M_PI / 180.0;
  double carry_check_angle = 37.0 * M_PI / 180.0;
  double heading_step = 5.0 * M_PI / 180.0;  // rad, between hold headings tried
  double approach_distance = 0.045;          // m, straight in along the fingers and back out
  double padding = 0.001;     // m, added to every object (the room the product plans with)
  double resolution = 0.001;  // rad, between collision checks along a joint segment
  double line_step = 0.001;   // m, between IK points on the approach and retreat lines
  double turn_step = 1.0 * M_PI / 180.0;  // rad, between IK points of a turn in place
  double max_joint_jump = 0.05;           // rad, the most a joint may change between IK points
  double max_push = 0.020;                // m, the longest push one tree edge adds
  double goal_bias = 0.2;         // share of samples at the target (forward tree), piece (backward)
  double goal_tolerance = 0.004;  // m, how near the target the bracket centre must end
  int max_carry_nodes = 200000;   // deliver tree nodes in all, at most
  int first_round_nodes = 2000;   // deliver tree nodes before the first restart
  int free_iterations = 20000;    // per RRT-Connect search
};

// Plans `request` (a move_to) in `scene`. `arm` must be a planar 3R arm; `empty_world` a
// collision world holding no objects, which is cloned and given the scene's objects. The
// result has the phases grasp, deliver, disengage and (unless the request stays) rest, or
// ok = false with the error kind and a message saying why.
GraspResult planMoveTo(const ArmModel& arm, const CollisionWorld& empty_world, const Scene& scene,
                       const Request& request, const ReferenceOptions& options = {});

}  // namespace manip::reference

// Requests for any arm: a joint goal (move_joints) and a tool pose (move_pose), each one
// unconstrained `move` phase, as MoveIt's joint and pose goals are. A pose goal becomes a goal
// set: every collision-free IK solution, the one nearest the start first, and the planner
// takes whichever it reaches.
#include <cmath>
#include <sstream>

#include "session.hpp"

namespace manip::grasper_detail {
namespace {

std::string describe(const JointVector& q) {
  std::ostringstream text;
  text << "[";
  for (int j = 0; j < q.size(); ++j) text << (j ? ", " : "") << q[j];
  text << "]";
  return text.str();
}

}  // namespace

bool Session::validateGoal(const std::string& step) {
  if (request_.type == RequestType::move_joints) {
    if (!request_.joint_goal)
      return fail(ErrorKind::invalid_request, step, "move_joints needs 'joints'");
    const JointVector& goal = *request_.joint_goal;
    if (goal.size() != arm_.dof())
      return fail(ErrorKind::invalid_request, step,
                  "joints: needs " + std::to_string(arm_.dof()) + " joint angles, got " +
                      std::to_string(goal.size()));
    for (int j = 0; j < arm_.dof(); ++j) {
      const JointInfo& joint = arm_.joints()[j];
      if (!(goal[j] >= joint.lower && goal[j] <= joint.upper))
        return fail(ErrorKind::invalid_request, step,
                    "joints: joint '" + joint.name + "' = " + std::to_string(goal[j]) +
                        " is outside its limits [" + std::to_string(joint.lower) + ", " +
                        std::to_string(joint.upper) + "]");
    }
    return true;
  }
  if (!request_.pose_goal)
    return fail(ErrorKind::invalid_request, step, "move_pose needs 'position'");
  const PoseGoal& goal = *request_.pose_goal;
  if (!goal.position.allFinite() || (!goal.position_only && !goal.orientation.coeffs().allFinite()))
    return fail(ErrorKind::invalid_request, step, "move_pose: the pose must be finite");
  if (!goal.position_only && std::abs(goal.orientation.norm() - 1.0) > 1e-3)
    return fail(ErrorKind::invalid_request, step,
                "move_pose: the orientation must be a unit quaternion (its norm is " +
                    std::to_string(goal.orientation.norm()) + ")");
  return true;
}

// A push in the table plane needs the plane's closed form; a spatial arm is told what it can
// do instead of failing somewhere inside the holds.
bool Session::validatePlanar(const std::string& step) {
  if (arm_.planarChain()) return true;
  return fail(ErrorKind::invalid_request, step,
              std::string(toString(request_.type)) +
                  " pushes objects in the table plane and needs a planar arm (every joint about "
                  "the base z axis); this arm has " +
                  std::to_string(arm_.dof()) +
                  " joints that are not all so: use move_joints, move_pose or rest");
}

void Session::moveJoints() {
  const JointVector& goal = *request_.joint_goal;
  if (const auto contact = world_->explain(goal)) {
    fail(ErrorKind::no_goal_state, toString(PhaseKind::move),
         "the joint goal " + describe(goal) + " is in collision: " + contact->describe());
    return;
  }
  if ((start_ - goal).norm() < 1e-12) return;  // already there
  if (auto phase = planPhase(PhaseKind::move, start_, {goal}, nullptr, ErrorKind::no_path, 0))
    result_.phases.push_back(std::move(*phase));
}

void Session::movePose() {
  IkSolutions solutions;
  ik_.solvePose(*request_.pose_goal, start_, solutions);
  const Eigen::Vector3d& p = request_.pose_goal->position;
  const std::string where = "the tool pose at (" + std::to_string(p.x()) + ", " +
                            std::to_string(p.y()) + ", " + std::to_string(p.z()) + ")";
  if (solutions.empty()) {
    fail(ErrorKind::no_goal_state, toString(PhaseKind::move),
         where + " has no IK solution: " + toString(solutions.failure));
    return;
  }
  std::vector<JointVector> goals;  // nearest the start first, as the solver ordered them
  std::optional<Contact> why;
  for (int s = 0; s < solutions.count; ++s) {
    if (auto contact = world_->explain(solutions.q[s]))
      why = why ? why : contact;
    else
      goals.push_back(solutions.q[s]);
  }
  if (goals.empty()) {
    fail(ErrorKind::no_goal_state, toString(PhaseKind::move),
         where + ": every one of its " + std::to_string(solutions.count) +
             " IK solutions is in collision (" + why->describe() + ")");
    return;
  }
  for (const JointVector& goal : goals)
    if ((start_ - goal).norm() < 1e-12) return;  // already there
  if (auto phase = planPhase(PhaseKind::move, start_, goals, nullptr, ErrorKind::no_path, 0))
    result_.phases.push_back(std::move(*phase));
}

}  // namespace manip::grasper_detail

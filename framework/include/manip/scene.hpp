// The scene file (spec/formats.md): what is on the table, where the arm is, and optionally
// what to do. Loading checks structure and values (file:line:column for every problem);
// whether a request makes sense for a robot is the Grasper's to say.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "manip/collision_world.hpp"
#include "manip/ik_solver.hpp"
#include "manip/types.hpp"

namespace manip {

// move_to, grasp, sweep and the checks push pieces in the table plane (planar arms);
// move_joints and move_pose take any arm to a joint goal or a tool pose.
enum class RequestType {
  move_to,
  grasp,
  rest,
  sweep,
  check_graspable,
  check_movable,
  move_joints,
  move_pose
};
const char* toString(RequestType type);

enum class RestType { stay, settle };

// Whether a move may first push other movable objects out of its way: never; aside (they may
// end elsewhere on the table); restore (each is pushed back to where it was afterwards).
enum class Relocate { never, aside, restore };
const char* toString(Relocate relocate);

struct Request {
  RequestType type = RequestType::move_to;
  std::string object;                     // move_to, grasp, check_graspable, check_movable
  std::optional<Eigen::Vector2d> target;  // move_to, check_movable
  std::optional<double> target_heading;   // optional for move_to: the bracket's final heading
  RestType rest = RestType::settle;
  Relocate relocate = Relocate::never;      // move_to, check_movable
  std::optional<JointVector> rest_state;    // default: all joints 0
  std::optional<JointVector> joint_goal;    // move_joints
  std::optional<PoseGoal> pose_goal;        // move_pose: the tool frame, in the base frame
  double sweep_start = 1.5707963267948966;  // sweep: shoulder angle to start from (elbow 0)
  double sweep_angle = -3.141592653589793;  // sweep: signed swing of the shoulder
  unsigned seed = 1;
  double time_limit = 5.0;  // s, for the whole request

  static Request moveTo(std::string object, Eigen::Vector2d target);
  static Request sweep(double start, double angle);
};

struct SceneObject {
  ObjectSpec spec;
  bool movable = true;  // false: a fixed obstacle
};

struct Scene {
  std::optional<JointVector> arm;  // default: all joints 0
  std::vector<SceneObject> objects;
  std::optional<Request> request;
  Eigen::Vector2d table_size{2.0, 2.0};  // centred on the base; objects must rest on it

  static Scene load(const std::string& path);
  const SceneObject* find(const std::string& name) const;
  bool onTable(const Eigen::Vector2d& point) const;
};

}  // namespace manip

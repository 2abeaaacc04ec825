// The deliver search of the reference planner: two task-space trees over the bracket pose with
// the piece attached, one grown forward from the holds, one backward from the target, joined
// when a motion between them is found. Every edge is a Motion: a turn in place about the
// bracket centre, a straight push at a fixed heading within max_push_angle of the fingers, and
// a turn in place, mapped to joints by IK on one elbow branch at fine spacing, each joint
// segment checked for joint jumps and collisions and judged by the carrying rule.
#pragma once

#include <optional>
#include <random>
#include <vector>

#include "manip/arm_model.hpp"
#include "manip/collision_world.hpp"
#include "reference_kinematics.hpp"
#include "reference_planner.hpp"

namespace manip::reference {

// One carried motion, forward in time: at `start`, turn in place by `first_turn` (signed, the
// way it turns); push the bracket centre in `pushes` equal steps straight to `end` at that
// heading; turn in place by `last_turn`.
struct Motion {
  PlanarPose start;
  double first_turn = 0.0;
  Eigen::Vector2d end = Eigen::Vector2d::Zero();
  int pushes = 0;
  double last_turn = 0.0;
};

// Where a carry may begin (a hold, the piece in the bracket at its place) or end (at the target).
struct CarryEnd {
  PlanarPose pose;
  JointVector q;
  int branch = 1;
  const CollisionWorld* world = nullptr;  // holds: the piece attached as held here
  bool alive = true;                      // false: no longer worth reaching
};

struct CarrySolution {
  int hold = -1;
  int goal = -1;  // -1: the forward tree arrived near the target by itself
  Path path;      // from the hold's configuration, verified
};

class CarrySearch {
 public:
  // `holds` and `goals` stay the caller's: it marks them dead when the rest of a move through
  // them fails. `goals` may be empty. `arrivals`: a forward node within goal_tolerance of the
  // target is a solution too (not when the bracket must end at a given heading).
  CarrySearch(const ArmModel& arm, const Planar3Ik& ik, const ReferenceOptions& options,
              const std::vector<CarryEnd>& holds, const std::vector<CarryEnd>& goals,
              const Eigen::Vector2d& target, bool arrivals, unsigned seed);

  // One round of growing both trees; a solution when the round found one.
  std::optional<CarrySolution> step();
  int size() const { return static_cast<int>(forward_.size() + backward_.size()); }
  bool exhausted() const { return exhausted_; }

 private:
  struct Node {
    PlanarPose pose;
    JointVector q;
    int branch = 1, parent = -1, origin = 0;  // origin: the hold (forward) or goal (backward)
    Motion edge;                              // forward: parent -> this; backward: this -> parent
    PlanarPose anchor;                        // forward: the carrying rule's anchor after this node
  };
  struct Built {
    Path path;   // the waypoints after the start
    int pushes;  // how many of the motion's pushes were made
  };

  std::optional<Built> build(const JointVector& from, const Motion& motion, int branch,
                             const CollisionWorld& world, bool partial) const;
  std::optional<PlanarPose> judge(const PlanarPose& anchor, const JointVector& from,
                                  const Path& path) const;
  PlanarPose sample(const Eigen::Vector2d& bias);
  int nearest(const std::vector<Node>& tree, const PlanarPose& to) const;
  std::vector<int> closest(const std::vector<Node>& tree, const Node& to) const;
  bool alive(const Node& node, bool backward) const;
  double pushHeading(double current, double direction, const PlanarPose& sample);
  double turnWithin(const PlanarPose& at, int branch, double wanted) const;
  std::optional<int> extendForward();
  std::optional<int> extendBackward();
  std::optional<CarrySolution> connect(int forward, int backward) const;
  std::optional<Path> chain(int forward) const;
  bool appendBackward(int backward, const CollisionWorld& world, Path& path) const;
  std::optional<CarrySolution> verified(int hold, int goal, Path path) const;

  const ArmModel& arm_;
  const Planar3Ik& ik_;
  const ReferenceOptions& options_;
  const std::vector<CarryEnd>& holds_;
  const std::vector<CarryEnd>& goals_;
  const Eigen::Vector2d target_;
  const bool arrivals_;
  std::mt19937 rng_;
  std::vector<Node> forward_, backward_;
  bool exhausted_ = false;
  bool branch_alive_[2] = {true, true};  // some hold on branch +1, -1 is still alive
  // Whether an arrival near the target on branch +1, -1 is worth finishing: when arrivals count,
  // not once every goal on the branch has been given up (no way to rest was found from there).
  bool arrivals_on_[2] = {true, true};
};

}  // namespace manip::reference

// The Grasper's planning of one request (grasper.hpp): the steps of the thesis as methods of a
// per-request context, each filling the result or failing with its error kind. Split by
// concern: request checks, phase planning, rest and sweep (grasper_session.cpp); holds around
// the object and at the target, and the grasp phase (grasper_holds.cpp); the move itself,
// branch by branch (grasper_move.cpp).
#pragma once

#include <chrono>
#include <optional>
#include <string>
#include <vector>

#include "manip/grasper.hpp"
#include "manip/motion_validator.hpp"

namespace manip::grasper_detail {

using Clock = std::chrono::steady_clock;

// A way to hold the object: the configuration around it and the one backed off along the
// fingers (the straight approach between them is checked once the planner reaches one).
struct GraspCandidate {
  JointVector grasp, pregrasp;
  double heading = 0.0;
  int branch = 0;  // the IK branch: a carried piece cannot change it
};

class Session {
 public:
  Session(Robot& robot, const GrasperOptions& options, const Scene& scene, const Request& request);
  GraspResult run();

 private:
  bool fail(ErrorKind kind, const std::string& step, const std::string& message);
  bool validate();
  bool startFree();
  double remaining() const;

  // Runs the planner for one phase; false (with `kind`) when it finds no path.
  bool planPhase(const std::string& name, const JointVector& start,
                 const std::vector<JointVector>& goals, const MotionConstraint* constraint,
                 ErrorKind kind, Path& path, double share = 1.0);
  MotionValidator validator(const MotionConstraint* constraint = nullptr) const;
  int headingCount() const;

  // Step 1: configurations with the object inside the bracket, every heading_step, each with
  // a clear straight approach along the fingers.
  // With `travel`, holds whose fingers point the way the piece will go come first: the
  // delivery then starts as a straight push instead of turning the bracket about the piece.
  bool graspCandidates(std::vector<GraspCandidate>& candidates, std::optional<double> travel);

  // Steps 1 and 2: the grasp phase, the planner's path followed by the straight approach.
  bool graspPhase(JointVector& grasped, std::optional<double> travel = std::nullopt);
  bool graspPhase(std::vector<GraspCandidate> candidates, JointVector& grasped, double share = 1.0);
  Eigen::Vector2d toolPose2(const JointVector& q) const;
  void graspOnly();

  // Steps 3 to 5. A carried piece keeps the arm on the IK branch it was grasped on, and a
  // delivery that is impossible on one branch may be a straight push on the other: holds are
  // tried branch by branch, the request's remaining time shared between them.
  void moveTo();

  // Grasp and delivery with the arm on one IK branch; on failure the phases are undone and the
  // piece is put back, the error kept.
  bool tryBranch(int branch, const std::vector<GraspCandidate>& candidates,
                 const std::vector<JointVector>& goals, const std::vector<int>& goal_branches,
                 double share);
  int branchOf(const JointVector& q) const;

  // Step 3: holds at the target, fingers pointing the way the piece travels first. The piece is
  // checked there as it will be: moved to the target, inside the bracket.
  bool deliverGoals(double travel, std::vector<JointVector>& goals);
  bool holdsAtTarget(double travel, std::vector<JointVector>& goals);

  // Steps 4 and 5 from `grasped`, within `share` of the remaining time.
  bool deliver(const JointVector& grasped, std::vector<JointVector> goals, double share);
  Eigen::Vector2d backedOff(const JointVector& q) const;

  // A cheap filter for deliver goals: IK reaches the backed-off pose near `q`.
  bool canBackOff(const JointVector& q) const;
  Path retreatFrom(const JointVector& q) const;

  // Step 5: after backing off along the fingers (leaving the piece), to the rest state.
  bool disengage(const Path& retreat);
  JointVector restState() const;
  void rest();

  // The seed's sweep: to the start pose (elbow straight, wrist turned 45 deg towards the
  // sweep), swing the shoulder, then back to rest. Movable objects are what the sweep pushes
  // away, so only fixed ones count during the swing and afterwards.
  void sweep();

  Robot& robot_;
  const ArmModel& arm_;
  const GrasperOptions& options_;
  const Scene& scene_;
  const Request& request_;
  const SceneObject* object_ = nullptr;
  Clock::time_point deadline_;
  JointVector start_;
  GraspResult result_;
  unsigned round_ = 0;  // attempts at the whole move so far: each plans with other seeds
};

}  // namespace manip::grasper_detail

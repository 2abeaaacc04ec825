// The Grasper's planning of one request (grasper.hpp): a per-request context that owns the
// world it plans in (a copy of the robot's, holding the scene) and fills one result. One unit
// per step: request checks (request_checks.cpp), holds around a point (holds.cpp), one phase
// from the planner (phases.cpp), the sequence of phases per request type (sequences.cpp).
// Execution and verification are the Grasper's own (execution.cpp).
#pragma once

#include <chrono>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "manip/grasper.hpp"
#include "manip/motion_validator.hpp"

namespace manip::grasper_detail {

using Clock = std::chrono::steady_clock;

// One way to hold something at a point: a configuration of the arm with the tool there.
struct Hold {
  JointVector q;
  double heading = 0.0;  // of the fingers
  int branch = 0;        // the IK branch: a carried piece cannot change it
};

// The holds found at a point, with what ruled out the others.
struct HoldSample {
  std::vector<Hold> holds;
  int reachable = 0;           // IK solutions before any filter
  std::optional<Contact> why;  // a contact that ruled one out, for messages
};

// A hold of the object to be moved and the configuration backed off from it along the
// fingers (the straight approach between them is checked once the planner reaches one).
struct GraspCandidate {
  Hold hold;
  JointVector pregrasp;
};

// Headings every `step` around the circle, from -pi: where holds are sampled.
std::vector<double> sampledHeadings(double step);
// A copy of `base` holding the scene's objects, each inflated by `padding`: the world a request
// is planned in.
std::unique_ptr<CollisionWorld> planningWorld(const CollisionWorld& base, const Scene& scene,
                                              double padding);

class Session {
 public:
  Session(Robot& robot, const GrasperOptions& options, const Scene& scene, const Request& request);
  GraspResult run();
  // The objects seen in the way, in the order first met: in contacts that ruled out a hold or
  // made a phase's start invalid.
  const std::vector<std::string>& blockers() const { return blockers_; }
  // How the arm reached the scene's arm pose (a path ending there), for a disengage that finds
  // no way home to retrace: after the request's own way in, this one.
  void setWayIn(Path way_in) { way_in_ = std::move(way_in); }

 private:
  // --- request checks (request_checks.cpp)
  bool fail(ErrorKind kind, const std::string& step, const std::string& message);
  // Forgets a failure that a later attempt made good.
  void clearError();
  bool validate();
  bool validateObject(const std::string& step);
  bool validateTarget(const std::string& step);
  bool validateSweep(const std::string& step);
  bool startFree();

  // --- joint and pose goals, for any arm (goals.cpp)
  bool validateGoal(const std::string& step);
  bool validatePlanar(const std::string& step);
  void moveJoints();
  void movePose();

  // --- holds (holds.cpp)
  // IK at `point` for each heading; a solution is kept when `contactOf` finds no contact.
  HoldSample sampleHolds(
      const Eigen::Vector2d& point, const std::vector<double>& headings,
      const std::function<std::optional<Contact>(const JointVector&)>& contactOf);
  std::vector<double> allHeadings() const;
  void noteContact(const Contact& contact);
  // Step 1: holds of the object with a clear straight approach along the fingers. With
  // `travel`, holds whose fingers point the way the piece will go come first: the delivery
  // then starts as a straight push instead of turning the bracket about the piece.
  bool graspCandidates(std::vector<GraspCandidate>& candidates, std::optional<double> travel);
  // Step 3: holds at the target, fingers pointing the way the piece travels first. The piece is
  // checked there as it will be: moved to the target, inside the bracket.
  bool deliverGoals(double travel, std::vector<Hold>& goals);
  // The configuration with the tool (at `tool`, the pose of `q`) backed off along the
  // fingers, on the same IK branch as `q`; nullopt when there is none.
  std::optional<JointVector> backedOffOnBranch(const JointVector& q, const PlanarPose& tool) const;
  Eigen::Vector2d backedOff(const PlanarPose& tool) const;

  // --- phases (phases.cpp)
  // The planner's path for one phase, or nullopt (with the error set to `kind`). `index` is the
  // phase's place in the plan, for its seed; `share` the part of the remaining time it may use.
  // `max_iterations` (> 0) caps the planner's iterations below the options'.
  std::optional<Phase> planPhase(PhaseKind phase, const JointVector& start,
                                 const std::vector<JointVector>& goals,
                                 const MotionConstraint* constraint, ErrorKind kind, size_t index,
                                 double share = 1.0, int max_iterations = 0);
  // Steps 1 and 2: the planner's path to a pre-grasp followed by the straight approach.
  std::optional<Phase> graspPhase(const std::vector<GraspCandidate>& candidates, size_t index,
                                  double share = 1.0);
  // Step 5: back off along the fingers (leaving the piece), then to the rest state; `carried`
  // is the deliver path that brought the arm there, `approached` the grasp path before it.
  std::optional<Phase> disengagePhase(const Path& retreat, const Path& carried,
                                      const Path& approached, size_t index);
  // The way home back along `carried`, then `approached`, then the way in (setWayIn), for when
  // planning from the retreat finds none.
  std::optional<Phase> retracePhase(const Path& retreat, const Path& carried,
                                    const Path& approached, size_t index);
  // A short delivery (at most the approach distance, roughly along the fingers) as one
  // straight push at the hold's heading, or nullopt: a search in pushes of its own step
  // length may not land on a target a few millimetres off.
  std::optional<Phase> straightPush(const JointVector& grasped) const;
  // Whether a delivery from a hold at `held` is such a push.
  bool pushesStraight(const PlanarPose& held) const;
  Path retreatFrom(const JointVector& q) const;
  MotionValidator validator(const MotionConstraint* constraint = nullptr) const;
  double remaining() const;

  // --- sequences (sequences.cpp)
  void graspOnly();
  // Steps 1 to 5. A carried piece keeps the arm on the IK branch it was grasped on, and a
  // delivery that is impossible on one branch may be a straight push on the other: holds are
  // tried branch by branch, the request's remaining time shared between them.
  void moveTo();
  // Grasp, delivery and disengage with the arm on one IK branch; the phases on success.
  std::optional<std::vector<Phase>> tryBranch(int branch,
                                              const std::vector<GraspCandidate>& candidates,
                                              const std::vector<Hold>& goals, double share);
  // Steps 4 and 5 from `grasped`; the piece is attached while the delivery is planned.
  bool deliver(const JointVector& grasped, std::vector<JointVector> goals, double share,
               std::vector<Phase>& phases);
  // Drops the goals from which the fingers cannot back off the piece left there (which is
  // moved about to check them).
  void dropBlockedRetreats(const JointVector& grasped, std::vector<JointVector>& goals);
  JointVector restState() const;
  void rest();
  // The seed's sweep: to the start pose (elbow straight, wrist turned 45 deg towards the
  // sweep), swing the shoulder, then back to rest. Movable objects are what the sweep pushes
  // away, so only fixed ones count during the swing and afterwards.
  void sweep();

  Robot& robot_;
  const ArmModel& arm_;
  const IkSolver& ik_;
  const GrasperOptions& options_;
  const Scene& scene_;
  const Request& request_;
  std::unique_ptr<CollisionWorld> world_;  // the scene, padded; this request's scratch
  const SceneObject* object_ = nullptr;
  Clock::time_point deadline_;
  JointVector start_;
  GraspResult result_;
  unsigned round_ = 0;      // attempts at the whole move so far: each plans with other seeds
  bool timed_out_ = false;  // a planner call ran out of its share of the time
  std::vector<std::string> blockers_;
  Path way_in_;
};

}  // namespace manip::grasper_detail

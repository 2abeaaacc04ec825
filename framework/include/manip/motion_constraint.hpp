// Role `motion_constraint`: which motions keep a carried object, and how to move so that they
// do. The seed thesis's c-bracket predicate judged a short step and repaired a bad one by
// turning the bracket (CreateNewQ); here the constraint judges a straight joint-space motion of
// any length on the continuous motion, and steers from one configuration to another along a
// motion the hand can make, so a planner never has to guess which small steps add up.
#pragma once

#include <memory>

#include "manip/plugin.hpp"
#include "manip/types.hpp"

namespace manip {

struct CarryingModel;  // manip/carrying.hpp

// Which way a motion will be executed. A planner's tree grown from the goal adds motions that
// the robot will later run backwards, from the new node to the node it grew from.
enum class Motion { forward, backward };

class MANIP_API MotionConstraint : public Plugin {
 public:
  static constexpr const char* kRole = "motion_constraint";

  // Is the straight joint-space motion from `from` to `to`, executed in that order, admissible
  // all along, whatever its length? Admissible motions joined end to end stay admissible.
  virtual bool admissible(const JointVector& from, const JointVector& to) const = 0;

  // A motion the carried object survives between `from` and exactly `to`: the joint waypoints
  // after `from`, the last one equal to `to`, are appended to `waypoints`, and each straight
  // piece between consecutive waypoints is admissible when executed the way `motion` says:
  // forward from -> to, backward to -> from (the waypoints are still listed from `from`).
  // False when the hand cannot get there that way (say, `to` is on another elbow branch); what
  // was appended is then still such a motion from `from` towards `to`, so a planner can grow
  // along it. Deterministic: the same arguments always give the same waypoints.
  virtual bool steer(const JointVector& from, const JointVector& to, Motion motion,
                     Path& waypoints) const = 0;

  // Like steer, but towards `target` without having to arrive at it exactly: the constraint
  // chooses how it arrives (for the c-bracket: at the target's position, fingers along the
  // last push, as a straight push does), so a planner can grow towards random samples without
  // the detours an exact arrival needs. The last waypoint is where the motion ends.
  virtual bool steerToward(const JointVector& from, const JointVector& target, Motion motion,
                           Path& waypoints) const = 0;

  // A turn in place by `turn` radians (counter-clockwise positive) about the carried object,
  // with whatever the constraint needs around it to keep the turn safe wherever the motion
  // before it ended (for the c-bracket: a short straight push along the fingers, the turn about
  // the bracket centre, a short push along the new heading; see carrying(), which gives their
  // lengths and the largest turn). The waypoints after `from` are appended as steer() does;
  // backward traces the motion back from `from`, which it then ends at. The waypoints are one
  // motion, vouched for by the constraint as a whole: their pieces need not each pass
  // admissible(), so a planner keeps them together (one tree edge) and never cuts into them.
  // False, with `waypoints` as it was, where the arm cannot make the turn there, or for a
  // constraint without turns in place (the default).
  virtual bool pivot(const JointVector& from, double turn, Motion motion, Path& waypoints) const {
    (void)from, (void)turn, (void)motion, (void)waypoints;
    return false;
  }

  // How a carried object may move in the plane (push offsets, tightest turn, branch jumps), for
  // planners that search over the tool's plane pose; null for a constraint that does not
  // describe its moves (planners then grow in joint space along steer()). The constraint stays
  // the judge: a planner's move is admissible only if admissible() says so.
  virtual const CarryingModel* carrying() const { return nullptr; }

  // An independent copy, for planning on another thread.
  virtual std::unique_ptr<MotionConstraint> clone() const = 0;
};

}  // namespace manip

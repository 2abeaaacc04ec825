// A Robot is the set of plugin instances one config names, created in dependency order.
#pragma once

#include <memory>
#include <string>

#include "manip/actuator.hpp"
#include "manip/arm_model.hpp"
#include "manip/camera.hpp"
#include "manip/collision_world.hpp"
#include "manip/config.hpp"
#include "manip/ik_solver.hpp"
#include "manip/motion_constraint.hpp"
#include "manip/planner.hpp"

namespace manip {

// What a program will use of a robot. `planning` creates the arm model, IK solver, collision
// world, constraint and planner and leaves out the actuator and the camera, so their libraries
// (a physics simulator, OpenCV) are never loaded: a planning-only command starts in about half
// the time. Their entries are then neither created nor checked (`manip check-config` checks
// everything).
enum class RobotUse { planning, everything };

class MANIP_API Robot {
 public:
  // Loads the config and every plugin it names that `use` needs. Throws ConfigError pointing at the
  // entry that failed (file:line:column), with the loader's explanation.
  static std::unique_ptr<Robot> load(const std::string& config_path,
                                     RobotUse use = RobotUse::everything);
  // The same from a loaded config, which the caller may have changed (manip-bench puts the
  // planner and collision world of its command line in the roles). Each role's messages name
  // its entry's source.
  static std::unique_ptr<Robot> create(RobotConfig config, RobotUse use = RobotUse::everything);

  const RobotConfig& config() const { return config_; }
  const ArmModel& arm() const { return *arm_; }
  const IkSolver& ik() const { return *ik_; }
  const CollisionWorld& world() const { return *world_; }
  Planner& planner() { return *planner_; }
  const MotionConstraint* constraint() const { return constraint_.get(); }  // may be null
  // Null when the config names none, or when the robot was loaded for planning only.
  Actuator* actuator() { return actuator_.get(); }
  Camera* camera() { return camera_.get(); }

  // Which plugin plays `role` ("" if none), as the config named it.
  std::string pluginName(const std::string& role) const;

 private:
  RobotConfig config_;
  std::unique_ptr<ArmModel> arm_;
  std::unique_ptr<IkSolver> ik_;
  std::unique_ptr<CollisionWorld> world_;
  std::unique_ptr<MotionConstraint> constraint_;
  std::unique_ptr<Planner> planner_;
  std::unique_ptr<Actuator> actuator_;
  std::unique_ptr<Camera> camera_;  // last: a simulated camera renders the actuator's table
};

}  // namespace manip

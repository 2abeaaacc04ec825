// Bookkeeping every collision world needs: objects by name, their mode, validation of specs,
// and the pose of an attached object relative to the tool frame. Plugins keep their own
// geometry in a vector parallel to entries().
#pragma once

#include <string>
#include <unordered_map>
#include <vector>

#include "manip/arm_model.hpp"
#include "manip/collision_world.hpp"

namespace manip {

struct ObjectEntry {
  ObjectSpec spec;
  ObjectMode mode = ObjectMode::obstacle;
  Eigen::Isometry2d in_tool = Eigen::Isometry2d::Identity();  // attached: pose in the tool frame
};

// Throws Error naming the object and the field for an empty name, a non-positive or non-finite
// size, a negative padding or a non-finite pose.
void validateObject(const ObjectSpec& object);

class MANIP_API ObjectTable {
 public:
  // Returns the new index; throws for invalid specs and duplicate names.
  int add(const ObjectSpec& object);
  // Returns the removed index; later indices shift down by one.
  int remove(const std::string& name);
  // Throws "unknown object 'x' (objects: ...)".
  int index(const std::string& name) const;
  void move(int index, const PlanarPose& pose);
  // Attaching records the object's pose relative to the tool frame at `q`.
  void setMode(int index, ObjectMode mode, const ArmModel& arm, const JointVector& q);
  PlanarPose pose(int index, const ArmModel& arm, const JointVector& q) const;

  const std::vector<ObjectEntry>& entries() const { return entries_; }
  const ObjectEntry& operator[](int index) const { return entries_[index]; }

 private:
  std::vector<ObjectEntry> entries_;
  std::unordered_map<std::string, int> by_name_;
};

// The projection of a frame onto the table plane (its position and its heading about z).
Eigen::Isometry2d planarPart(const Eigen::Isometry3d& frame);

}  // namespace manip

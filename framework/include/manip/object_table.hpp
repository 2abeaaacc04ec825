// Bookkeeping every collision world needs: objects by name, their mode, validation of specs,
// and the pose of an attached object relative to the tool frame; and TableWorld, the base that
// answers a collision world's object calls from the table, so a plugin supplies only its
// geometry (kept parallel to the table's entries) and its one check.
#pragma once

#include <optional>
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
  bool contains(const std::string& name) const { return by_name_.contains(name); }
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

class MANIP_API TableWorld : public CollisionWorld {
 public:
  void addObject(const ObjectSpec& object) final;
  void moveObject(const std::string& name, const PlanarPose& pose) final;
  void removeObject(const std::string& name) final;
  void setObjectMode(const std::string& name, ObjectMode mode, const JointVector& q) final;
  PlanarPose objectPose(const std::string& name, const JointVector& q) const final;
  bool inCollision(const JointVector& q) const final { return check(q, nullptr); }
  std::optional<Contact> explain(const JointVector& q) const final;

 protected:
  // Throws Error ("<plugin> needs an arm_model") when there is no arm.
  TableWorld(const ArmModel* arm, const std::string& plugin);

  // Appends the geometry of a new, valid object (nothing is added if this throws).
  virtual void appendGeometry(const ObjectSpec& object) = 0;
  virtual void eraseGeometry(int index) = 0;
  // Object `index` was added, moved, or changed mode: place its geometry again.
  virtual void placeObject(int index) = 0;
  // Whether `q` collides; with `contact`, which two bodies touch.
  virtual bool check(const JointVector& q, Contact* contact) const = 0;

  const ArmModel& arm() const { return *arm_; }
  const ObjectTable& table() const { return table_; }

 private:
  const ArmModel* arm_;
  ObjectTable table_;
};

// The projection of a frame onto the table plane (its position and its heading about z).
Eigen::Isometry2d planarPart(const Eigen::Isometry3d& frame);

}  // namespace manip

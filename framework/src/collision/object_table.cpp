#include "manip/object_table.hpp"

#include <cmath>

namespace manip {
namespace {

void requirePositive(const ObjectSpec& object, const char* field, double value) {
  if (!(std::isfinite(value) && value > 0.0))
    throw Error("object '" + object.name + "': " + field + " must be a positive number (got " +
                std::to_string(value) + ")");
}

}  // namespace

void validateObject(const ObjectSpec& object) {
  if (object.name.empty()) throw Error("an object needs a non-empty name");
  switch (object.shape.kind) {
    case Shape::Kind::box:
      for (int i = 0; i < 3; ++i) requirePositive(object, "box size", object.shape.box_size[i]);
      break;
    case Shape::Kind::cylinder:
      requirePositive(object, "radius", object.shape.radius);
      requirePositive(object, "height", object.shape.height);
      break;
    case Shape::Kind::sphere:
      requirePositive(object, "radius", object.shape.radius);
      break;
    case Shape::Kind::mesh:
      if (object.shape.hull_points.size() < 4)
        throw Error("object '" + object.name + "': a mesh needs at least 4 points");
      break;
  }
  if (!std::isfinite(object.pose.x) || !std::isfinite(object.pose.y) ||
      !std::isfinite(object.pose.heading))
    throw Error("object '" + object.name + "': the pose must be finite (got x=" +
                std::to_string(object.pose.x) + ", y=" + std::to_string(object.pose.y) +
                ", yaw=" + std::to_string(object.pose.heading) + ")");
  if (!std::isfinite(object.elevation))
    throw Error("object '" + object.name + "': the elevation must be finite");
  if (!(std::isfinite(object.padding) && object.padding >= 0.0))
    throw Error("object '" + object.name + "': padding must be zero or positive");
}

int ObjectTable::add(const ObjectSpec& object) {
  validateObject(object);
  if (by_name_.contains(object.name)) throw Error("duplicate object name '" + object.name + "'");
  entries_.push_back({object, ObjectMode::obstacle, Eigen::Isometry2d::Identity()});
  const int index = static_cast<int>(entries_.size()) - 1;
  by_name_[object.name] = index;
  return index;
}

int ObjectTable::remove(const std::string& name) {
  const int removed = index(name);
  entries_.erase(entries_.begin() + removed);
  by_name_.clear();
  for (int i = 0; i < static_cast<int>(entries_.size()); ++i) by_name_[entries_[i].spec.name] = i;
  return removed;
}

int ObjectTable::index(const std::string& name) const {
  const auto found = by_name_.find(name);
  if (found != by_name_.end()) return found->second;
  std::string known;
  for (const auto& entry : entries_) known += (known.empty() ? "" : ", ") + entry.spec.name;
  throw Error("unknown object '" + name + "' (objects: " + (known.empty() ? "none" : known) + ")");
}

void ObjectTable::move(int index, const PlanarPose& pose) {
  ObjectSpec moved = entries_[index].spec;
  moved.pose = pose;
  validateObject(moved);
  entries_[index].spec.pose = pose;
}

void ObjectTable::setMode(int index, ObjectMode mode, const ArmModel& arm, const JointVector& q) {
  ObjectEntry& entry = entries_[index];
  if (mode == ObjectMode::attached) {
    if (q.size() != arm.dof())
      throw Error("attaching '" + entry.spec.name + "' needs a joint vector of the arm's size");
    entry.in_tool = planarPart(arm.toolFrame(q)).inverse() * toIsometry(entry.spec.pose);
  } else if (entry.mode == ObjectMode::attached) {
    // Released where it is now carried to.
    entry.spec.pose = pose(index, arm, q);
  }
  entry.mode = mode;
}

PlanarPose ObjectTable::pose(int index, const ArmModel& arm, const JointVector& q) const {
  const ObjectEntry& entry = entries_[index];
  if (entry.mode != ObjectMode::attached) return entry.spec.pose;
  return toPose(planarPart(arm.toolFrame(q)) * entry.in_tool);
}

TableWorld::TableWorld(const ArmModel* arm, const std::string& plugin) : arm_(arm) {
  if (!arm_) throw Error(plugin + " needs an arm_model");
}

void TableWorld::addObject(const ObjectSpec& object) {
  validateObject(object);
  if (table_.contains(object.name)) throw Error("duplicate object name '" + object.name + "'");
  appendGeometry(object);
  placeObject(table_.add(object));
}

void TableWorld::moveObject(const std::string& name, const PlanarPose& pose) {
  const int i = table_.index(name);
  table_.move(i, pose);
  placeObject(i);
}

void TableWorld::removeObject(const std::string& name) { eraseGeometry(table_.remove(name)); }

void TableWorld::setObjectMode(const std::string& name, ObjectMode mode, const JointVector& q) {
  const int i = table_.index(name);
  table_.setMode(i, mode, *arm_, q);
  placeObject(i);
}

PlanarPose TableWorld::objectPose(const std::string& name, const JointVector& q) const {
  return table_.pose(table_.index(name), *arm_, q);
}

std::optional<Contact> TableWorld::explain(const JointVector& q) const {
  Contact contact;
  if (!check(q, &contact)) return std::nullopt;
  return contact;
}

Eigen::Isometry2d planarPart(const Eigen::Isometry3d& frame) {
  return toIsometry(planarPose(frame));
}

}  // namespace manip

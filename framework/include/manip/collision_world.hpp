// Role `collision_world`: objects on the table and the arm's own links; answers whether a
// joint vector collides and, when asked, explains which bodies touch.
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "manip/plugin.hpp"
#include "manip/types.hpp"

namespace manip {

struct ObjectSpec {
  std::string name;
  Shape shape;
  PlanarPose pose;         // where it stands, turned by pose.heading about +z
  double padding = 0.0;    // inflation in metres
  double elevation = 0.0;  // m, its bottom above the table (0: it rests on the table)
};

// How an object takes part in checks. An attached object moves rigidly with the tool frame
// (a carried piece) and is checked against the other objects and the arm's non-tool links.
enum class ObjectMode { obstacle, ignored, attached };

// Calls visit(k) for k = 1..steps, each once: `steps` first, then k at the coarsest spacing
// (the largest power of two below `steps`), then halving the spacing down to 1, each level the
// odd multiples of its spacing, the points the coarser levels have not visited. Stops early
// when visit returns true, and returns whether it did.
template <typename Visit>
bool coarseToFine(int steps, Visit&& visit) {
  if (steps < 1) return false;
  if (visit(steps)) return true;
  int spacing = 1;
  while (spacing * 2 < steps) spacing *= 2;
  for (; spacing >= 1; spacing /= 2)
    for (int k = spacing; k < steps; k += 2 * spacing)
      if (visit(k)) return true;
  return false;
}

struct Contact {
  std::string first;  // a link name, or "object:<name>"
  std::string second;
  std::string describe() const { return first + " touches " + second; }
};

class MANIP_API CollisionWorld : public Plugin {
 public:
  static constexpr const char* kRole = "collision_world";

  // Throws Error on a duplicate or empty name, a non-positive size, a NaN pose, or a shape
  // the plugin cannot represent.
  virtual void addObject(const ObjectSpec& object) = 0;
  virtual void moveObject(const std::string& name, const PlanarPose& pose) = 0;
  virtual void removeObject(const std::string& name) = 0;
  // For `attached`, `q` is the arm configuration at which the object is held; the object
  // keeps its pose relative to the tool frame from then on.
  virtual void setObjectMode(const std::string& name, ObjectMode mode, const JointVector& q) = 0;
  virtual PlanarPose objectPose(const std::string& name, const JointVector& q) const = 0;

  virtual bool inCollision(const JointVector& q) const = 0;
  virtual std::optional<Contact> explain(const JointVector& q) const = 0;

  // The straight joint-space motion from `from` to `to`, checked at the `steps` configurations
  // from + (to - from) * k / steps, k = 1..steps (`to` included, `from` not): whether one of
  // them collides, and how many were checked to find out. The default checks them one by one
  // in coarseToFine() order, so a colliding motion is usually found after a few checks; a
  // plugin may override it to check several at once, in any order, with the same answer.
  struct SegmentCheck {
    bool collides = false;
    int checked = 0;
  };
  virtual SegmentCheck checkSegment(const JointVector& from, const JointVector& to,
                                    int steps) const;

  // An independent copy, so each thread can own one.
  virtual std::unique_ptr<CollisionWorld> clone() const = 0;
};

}  // namespace manip

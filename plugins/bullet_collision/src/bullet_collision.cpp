// Role `collision_world` in 3D with Bullet: the arm's bodies and the objects as Bullet convex
// shapes (meshes as convex hulls). A query places the arm's bodies, rejects pairs whose
// axis-aligned boxes are apart, and decides the rest with Bullet's GJK pair detector (EPA for
// penetration), the detector its own convex narrow phase uses.
//
// Why not a btCollisionWorld: its broad phase and persistent manifolds cost more than they save
// for ten to a few hundred static objects and seven moving bodies (measured: 6.9 us against
// this file's figure for the tic-tac-toe scene), and its contact points lag a query behind.
// Built on Bullet's double-precision library: the single-precision GJK stops 0.1 mm short on
// curved shapes, more than the 0.5 mm the two collision plugins must agree to allows.
#include <BulletCollision/NarrowPhaseCollision/btGjkEpaPenetrationDepthSolver.h>
#include <BulletCollision/NarrowPhaseCollision/btGjkPairDetector.h>
#include <BulletCollision/NarrowPhaseCollision/btPointCollector.h>
#include <BulletCollision/NarrowPhaseCollision/btVoronoiSimplexSolver.h>
#include <btBulletCollisionCommon.h>
#include <memory>
#include <optional>

#include "bullet_shapes.hpp"
#include "manip/arm_model.hpp"
#include "manip/collision_world.hpp"
#include "manip/object_table.hpp"

namespace manip::bullet {
namespace {

using bullet_common::toBullet;

// Bullet rounds convex shapes by a margin; keep it well below the 0.5 mm agreement and below
// half the thinnest part of the c-bracket (a 2.5 mm finger).
constexpr btScalar kMargin = btScalar(1e-4);

std::shared_ptr<btConvexShape> makeShape(const Shape& shape, double padding) {
  return bullet_common::makeConvexShape(shape, padding, kMargin);
}

// A shape placed in the world, with its axis-aligned bounds. Shapes are immutable once made,
// so copies of a world share them.
struct Body {
  std::shared_ptr<btConvexShape> shape;
  btTransform pose = btTransform::getIdentity();
  btVector3 low{0, 0, 0}, high{0, 0, 0};

  void place(const btTransform& t) {
    pose = t;
    shape->getAabb(pose, low, high);
  }
  bool boundsOverlap(const Body& other, btScalar gap = 0) const {
    return low.x() <= other.high.x() + gap && other.low.x() <= high.x() + gap &&
           low.y() <= other.high.y() + gap && other.low.y() <= high.y() + gap &&
           low.z() <= other.high.z() + gap && other.low.z() <= high.z() + gap;
  }
};

class BulletCollision : public TableWorld {
 public:
  explicit BulletCollision(PluginContext& context) : TableWorld(context.arm, "bullet_collision") {
    // Links closer than this count as touching: a planner keeps the arm this far from itself,
    // as the Grasper's padding keeps it from objects, so that a path does not graze and a
    // finer re-check (by another checker) does not find the graze. 0 (the default) checks
    // contact itself.
    self_padding_ = context.params.number("self_padding", 0.0);
    context.params.requireRange("self_padding", self_padding_, 0.0, 0.05, " m");
    const auto& links = arm().links();
    for (size_t link = 0; link < links.size(); ++link) {
      for (const CollisionBody& body : links[link].bodies) {
        arm_bodies_.push_back({makeShape(body.shape, 0.0)});
        body_link_.push_back(static_cast<int>(link));
        body_origin_.push_back(body.origin);
      }
    }
    // The base never moves: place its bodies once.
    for (size_t b = 0; b < arm_bodies_.size(); ++b)
      if (body_link_[b] == 0) arm_bodies_[b].place(toBullet(body_origin_[b]));
  }

  std::unique_ptr<CollisionWorld> clone() const override {
    return std::make_unique<BulletCollision>(*this);
  }

 private:
  int toolLink() const { return static_cast<int>(arm().links().size()) - 1; }

  static btTransform restingPose(const ObjectSpec& spec, const PlanarPose& pose) {
    return bullet_common::restingPose(spec.shape, pose, spec.elevation);
  }

  void appendGeometry(const ObjectSpec& object) override {
    objects_.push_back({makeShape(object.shape, object.padding)});
    touches_base_.push_back(false);
  }

  void eraseGeometry(int i) override {
    objects_.erase(objects_.begin() + i);
    touches_base_.erase(touches_base_.begin() + i);
  }

  // Places a resting object and decides once whether it touches the (fixed) base.
  void placeObject(int i) override {
    const ObjectEntry& entry = table()[i];
    objects_[i].place(restingPose(entry.spec, entry.spec.pose));
    touches_base_[i] = false;
    for (size_t b = 0; b < arm_bodies_.size(); ++b)
      if (body_link_[b] == 0 && touching(arm_bodies_[b], objects_[i])) touches_base_[i] = true;
  }

  // Bullet's GJK pair detector measures the distance between the shapes, margins included.
  // (btGjkEpaSolver2::Distance alone was tried first: from a fixed first direction it reports
  // some overlapping thin boxes as apart.)
  bool touching(const Body& a, const Body& b, btScalar gap = 0) const {
    if (!a.boundsOverlap(b, gap)) return false;
    btGjkPairDetector detector(a.shape.get(), b.shape.get(), &simplex_, &penetration_);
    btGjkPairDetector::ClosestPointInput input;
    input.m_transformA = a.pose;
    input.m_transformB = b.pose;
    btPointCollector result;
    detector.getClosestPoints(input, result, nullptr);
    return result.m_hasResult && result.m_distance < gap;
  }

  // Names are only built when a caller asked why: plain queries allocate nothing.
  template <typename First, typename Second>
  static bool report(Contact* contact, First first, Second second) {
    if (contact) *contact = Contact{first(), second()};
    return true;
  }
  auto linkOf(size_t body) const {
    return [this, body] { return arm().links()[body_link_[body]].name; };
  }
  auto objectOf(size_t i) const {
    return [this, i] { return "object:" + table()[static_cast<int>(i)].spec.name; };
  }

  bool check(const JointVector& q, Contact* contact) const override {
    arm().linkFrames(q, frames_);
    for (size_t b = 0; b < arm_bodies_.size(); ++b)
      if (body_link_[b] != 0)
        arm_bodies_[b].place(toBullet(frames_[body_link_[b]] * body_origin_[b]));

    for (const auto& [link_a, link_b] : arm().selfCollisionPairs())
      for (size_t a = 0; a < arm_bodies_.size(); ++a)
        if (body_link_[a] == link_a)
          for (size_t b = 0; b < arm_bodies_.size(); ++b)
            if (body_link_[b] == link_b &&
                touching(arm_bodies_[a], arm_bodies_[b], btScalar(self_padding_)))
              return report(contact, linkOf(a), linkOf(b));

    const auto& entries = table().entries();
    for (size_t i = 0; i < entries.size(); ++i) {
      if (entries[i].mode != ObjectMode::obstacle) continue;
      if (touches_base_[i])
        return report(
            contact, [this] { return arm().links()[0].name; }, objectOf(i));
      for (size_t b = 0; b < arm_bodies_.size(); ++b)
        if (body_link_[b] != 0 && touching(arm_bodies_[b], objects_[i]))
          return report(contact, linkOf(b), objectOf(i));
    }
    // A carried object moves with the tool; it may touch the hand that carries it, nothing else.
    const Eigen::Isometry2d tool = planarPart(frames_.back() * arm().toolOffset());
    for (size_t i = 0; i < entries.size(); ++i) {
      if (entries[i].mode != ObjectMode::attached) continue;
      Body carried = objects_[i];
      carried.place(restingPose(entries[i].spec, toPose(tool * entries[i].in_tool)));
      for (size_t b = 0; b < arm_bodies_.size(); ++b)
        if (body_link_[b] != toolLink() && touching(arm_bodies_[b], carried))
          return report(contact, objectOf(i), linkOf(b));
      for (size_t k = 0; k < entries.size(); ++k)
        if (k != i && entries[k].mode == ObjectMode::obstacle && touching(carried, objects_[k]))
          return report(contact, objectOf(i), objectOf(k));
    }
    return false;
  }

  double self_padding_ = 0.0;                   // m, see the constructor
  std::vector<int> body_link_;                  // for each arm body, its link
  std::vector<Eigen::Isometry3d> body_origin_;  // for each arm body, its pose in the link
  std::vector<Body> objects_;                   // parallel to table().entries()
  std::vector<bool> touches_base_;              // parallel to table().entries()
  // Scratch for one query.
  mutable std::vector<Body> arm_bodies_;
  mutable std::vector<Eigen::Isometry3d> frames_;
  mutable btVoronoiSimplexSolver simplex_;
  mutable btGjkEpaPenetrationDepthSolver penetration_;
};

}  // namespace
}  // namespace manip::bullet

MANIP_PLUGIN(manip::CollisionWorld, "bullet_collision", manip::bullet::BulletCollision)

// Role `collision_world` in 3D with Bullet's btCollisionWorld: the arm's bodies and the objects
// as Bullet shapes (meshes as convex hulls), a dynamic AABB tree as the broad phase, and a
// pair filter that encodes which bodies may meet (self-collision pairs from the arm model,
// obstacles, attached and ignored objects). A query moves the arm's bodies, updates the broad
// phase and decides each proposed pair with GJK (see touching()). Built on Bullet's double
// precision library: the single-precision GJK stops 0.1 mm short on curved shapes.
#include <BulletCollision/NarrowPhaseCollision/btGjkEpaPenetrationDepthSolver.h>
#include <BulletCollision/NarrowPhaseCollision/btGjkPairDetector.h>
#include <BulletCollision/NarrowPhaseCollision/btPointCollector.h>
#include <BulletCollision/NarrowPhaseCollision/btVoronoiSimplexSolver.h>
#include <btBulletCollisionCommon.h>
#include <deque>
#include <memory>
#include <optional>

#include "manip/arm_model.hpp"
#include "manip/collision_world.hpp"
#include "manip/object_table.hpp"

namespace manip::bullet {
namespace {

// Bullet rounds convex shapes by a margin; keep it well below the 0.5 mm the plugins must agree
// to, and below half the thinnest part of the c-bracket (a 2.5 mm finger).
constexpr btScalar kMargin = btScalar(1e-4);

btTransform toBullet(const Eigen::Isometry3d& t) {
  const Eigen::Matrix3d& r = t.linear();
  return btTransform(btMatrix3x3(btScalar(r(0, 0)), btScalar(r(0, 1)), btScalar(r(0, 2)), btScalar(r(1, 0)),
                                 btScalar(r(1, 1)), btScalar(r(1, 2)), btScalar(r(2, 0)), btScalar(r(2, 1)),
                                 btScalar(r(2, 2))),
                     btVector3(btScalar(t.translation().x()), btScalar(t.translation().y()),
                               btScalar(t.translation().z())));
}

std::unique_ptr<btCollisionShape> makeShape(const Shape& shape, double padding) {
  std::unique_ptr<btCollisionShape> result;
  const auto p = btScalar(padding);
  switch (shape.kind) {
    case Shape::Kind::box:
      result = std::make_unique<btBoxShape>(btVector3(btScalar(shape.box_size.x() / 2) + p,
                                                      btScalar(shape.box_size.y() / 2) + p, btScalar(shape.box_size.z() / 2)));
      break;
    case Shape::Kind::cylinder:
      result = std::make_unique<btCylinderShapeZ>(
          btVector3(btScalar(shape.radius) + p, btScalar(shape.radius) + p, btScalar(shape.height / 2)));
      break;
    case Shape::Kind::sphere:
      return std::make_unique<btSphereShape>(btScalar(shape.radius) + p);  // its margin is its radius
    case Shape::Kind::mesh: {
      auto hull = std::make_unique<btConvexHullShape>();
      for (const auto& point : shape.hull_points)
        hull->addPoint(btVector3(btScalar(point.x()), btScalar(point.y()), btScalar(point.z())), false);
      hull->recalcLocalAabb();
      hull->optimizeConvexHull();
      hull->setMargin(kMargin + p);
      return hull;
    }
  }
  result->setMargin(std::min(result->getMargin(), kMargin));
  return result;
}

// The lowest point of a shape in its own frame, so objects can rest on the table.
double bottomOf(const Shape& shape) {
  switch (shape.kind) {
    case Shape::Kind::box: return -shape.box_size.z() / 2;
    case Shape::Kind::cylinder: return -shape.height / 2;
    case Shape::Kind::sphere: return -shape.radius;
    case Shape::Kind::mesh: break;
  }
  double lowest = 0.0;
  for (const auto& point : shape.hull_points) lowest = std::min(lowest, point.z());
  return lowest;
}

// What a collision object stands for: a body of arm link `link`, or object `object`.
struct Tag {
  int link = -1;
  int object = -1;
};

class BulletCollision;

struct PairFilter : btOverlapFilterCallback {
  const BulletCollision* world = nullptr;
  bool needBroadphaseCollision(btBroadphaseProxy* a, btBroadphaseProxy* b) const override;
};

class BulletCollision : public CollisionWorld {
 public:
  explicit BulletCollision(PluginContext& context) : arm_(context.arm) {
    if (!arm_) throw Error("bullet_collision needs an arm_model");
    build();
  }

  // A copy has its own Bullet world with the same objects, modes and attachments.
  BulletCollision(const BulletCollision& other) : CollisionWorld(), arm_(other.arm_), table_(other.table_) {
    build();
    for (int i = 0; i < static_cast<int>(table_.entries().size()); ++i) createBody(i);
  }

  ~BulletCollision() override {
    for (auto& object : arm_objects_) world_->removeCollisionObject(object.get());
    for (auto& object : objects_) world_->removeCollisionObject(object.get());
  }

  void addObject(const ObjectSpec& object) override {
    validateObject(object);
    createBody(table_.add(object));
  }

  void moveObject(const std::string& name, const PlanarPose& pose) override {
    const int i = table_.index(name);
    table_.move(i, pose);
    refreshObject(i);
  }

  void removeObject(const std::string& name) override {
    const int i = table_.remove(name);
    world_->removeCollisionObject(objects_[i].get());
    objects_.erase(objects_.begin() + i);
    object_shapes_.erase(object_shapes_.begin() + i);
    object_tags_.erase(object_tags_.begin() + i);
    retag();
  }

  void setObjectMode(const std::string& name, ObjectMode mode, const JointVector& q) override {
    const int i = table_.index(name);
    table_.setMode(i, mode, *arm_, q);
    refreshObject(i);
  }

  PlanarPose objectPose(const std::string& name, const JointVector& q) const override {
    return table_.pose(table_.index(name), *arm_, q);
  }

  bool inCollision(const JointVector& q) const override { return check(q, nullptr); }

  std::optional<Contact> explain(const JointVector& q) const override {
    Contact contact;
    if (!check(q, &contact)) return std::nullopt;
    return contact;
  }

  std::unique_ptr<CollisionWorld> clone() const override { return std::make_unique<BulletCollision>(*this); }

  bool mayMeet(const Tag& a, const Tag& b) const {
    if (a.link >= 0 && b.link >= 0) return self_pairs_[std::min(a.link, b.link)][std::max(a.link, b.link)];
    if (a.link >= 0 || b.link >= 0) {
      const Tag& link = a.link >= 0 ? a : b;
      const ObjectMode mode = table_[a.link >= 0 ? b.object : a.object].mode;
      return mode == ObjectMode::obstacle || (mode == ObjectMode::attached && link.link != toolLink());
    }
    const ObjectMode ma = table_[a.object].mode, mb = table_[b.object].mode;
    return (ma == ObjectMode::attached && mb == ObjectMode::obstacle) ||
           (mb == ObjectMode::attached && ma == ObjectMode::obstacle);
  }

 private:
  int toolLink() const { return static_cast<int>(arm_->links().size()) - 1; }

  void build() {
    configuration_ = std::make_unique<btDefaultCollisionConfiguration>();
    dispatcher_ = std::make_unique<btCollisionDispatcher>(configuration_.get());
    broadphase_ = std::make_unique<btDbvtBroadphase>();
    world_ = std::make_unique<btCollisionWorld>(dispatcher_.get(), broadphase_.get(), configuration_.get());
    filter_.world = this;
    world_->getPairCache()->setOverlapFilterCallback(&filter_);
    world_->setForceUpdateAllAabbs(false);

    const auto& links = arm_->links();
    self_pairs_.assign(links.size(), std::vector<bool>(links.size(), false));
    for (const auto& [a, b] : arm_->selfCollisionPairs()) self_pairs_[a][b] = true;
    for (size_t link = 0; link < links.size(); ++link) {
      for (const CollisionBody& body : links[link].bodies) {
        arm_shapes_.push_back(makeShape(body.shape, 0.0));
        auto object = std::make_unique<btCollisionObject>();
        object->setCollisionShape(arm_shapes_.back().get());
        object->setCollisionFlags(btCollisionObject::CF_KINEMATIC_OBJECT);
        object->setActivationState(DISABLE_DEACTIVATION);
        arm_tags_.push_back(std::make_unique<Tag>(Tag{static_cast<int>(link), -1}));
        object->setUserPointer(arm_tags_.back().get());
        world_->addCollisionObject(object.get());
        arm_objects_.push_back(std::move(object));
        arm_body_link_.push_back(static_cast<int>(link));
        arm_body_origin_.push_back(body.origin);
      }
    }
  }

  void createBody(int i) {
    const ObjectEntry& entry = table_[i];
    object_shapes_.push_back(makeShape(entry.spec.shape, entry.spec.padding));
    auto body = std::make_unique<btCollisionObject>();
    body->setCollisionShape(object_shapes_.back().get());
    objects_.push_back(std::move(body));
    object_tags_.push_back(std::make_unique<Tag>());
    retag();
    refreshObject(i);
  }

  void retag() {
    for (size_t i = 0; i < objects_.size(); ++i) {
      object_tags_[i]->object = static_cast<int>(i);
      objects_[i]->setUserPointer(object_tags_[i].get());
    }
  }

  // Re-adds the object so the broad phase filters its pairs again under its new mode or pose.
  void refreshObject(int i) {
    btCollisionObject* body = objects_[i].get();
    if (body->getBroadphaseHandle()) world_->removeCollisionObject(body);
    const ObjectEntry& entry = table_[i];
    if (entry.mode == ObjectMode::ignored) return;
    const PlanarPose& pose = entry.spec.pose;
    Eigen::Isometry3d placed = Eigen::Isometry3d::Identity();
    placed.translation() = Eigen::Vector3d(pose.x, pose.y, -bottomOf(entry.spec.shape));
    placed.rotate(Eigen::AngleAxisd(pose.heading, Eigen::Vector3d::UnitZ()));
    body->setWorldTransform(toBullet(placed));
    const bool attached = entry.mode == ObjectMode::attached;
    body->setCollisionFlags(attached ? btCollisionObject::CF_KINEMATIC_OBJECT : btCollisionObject::CF_STATIC_OBJECT);
    body->setActivationState(attached ? DISABLE_DEACTIVATION : ISLAND_SLEEPING);
    world_->addCollisionObject(body);
  }

  bool check(const JointVector& q, Contact* contact) const {
    arm_->linkFrames(q, frames_);
    for (size_t b = 0; b < arm_objects_.size(); ++b)
      arm_objects_[b]->setWorldTransform(toBullet(frames_[arm_body_link_[b]] * arm_body_origin_[b]));
    const Eigen::Isometry3d tool = frames_.back() * arm_->toolOffset();
    for (size_t i = 0; i < objects_.size(); ++i) {
      const ObjectEntry& entry = table_[static_cast<int>(i)];
      if (entry.mode != ObjectMode::attached) continue;
      const PlanarPose pose = toPose(planarPart(tool) * entry.in_tool);
      Eigen::Isometry3d placed = Eigen::Isometry3d::Identity();
      placed.translation() = Eigen::Vector3d(pose.x, pose.y, -bottomOf(entry.spec.shape));
      placed.rotate(Eigen::AngleAxisd(pose.heading, Eigen::Vector3d::UnitZ()));
      objects_[i]->setWorldTransform(toBullet(placed));
    }
    // The broad phase (AABB tree and pair filter) proposes pairs; GJK decides each one.
    world_->updateAabbs();
    world_->computeOverlappingPairs();
    const btBroadphasePairArray& pairs = world_->getPairCache()->getOverlappingPairArray();
    for (int p = 0; p < pairs.size(); ++p) {
      const auto* a = static_cast<const btCollisionObject*>(pairs[p].m_pProxy0->m_clientObject);
      const auto* b = static_cast<const btCollisionObject*>(pairs[p].m_pProxy1->m_clientObject);
      const auto* tag_a = static_cast<const Tag*>(a->getUserPointer());
      const auto* tag_b = static_cast<const Tag*>(b->getUserPointer());
      if (!mayMeet(*tag_a, *tag_b) || !touching(*a, *b)) continue;
      if (contact) *contact = Contact{name(*tag_a), name(*tag_b)};
      return true;
    }
    return false;
  }

  // Each proposed pair is decided by Bullet's GJK pair detector (with EPA for penetration),
  // the same one its convex-convex narrow phase uses, measuring the distance between the
  // shapes including their margins. (btGjkEpaSolver2::Distance alone was tried first: with a
  // fixed initial direction it reports some overlapping thin boxes as apart.)
  bool touching(const btCollisionObject& a, const btCollisionObject& b) const {
    const auto* shape_a = static_cast<const btConvexShape*>(a.getCollisionShape());
    const auto* shape_b = static_cast<const btConvexShape*>(b.getCollisionShape());
    btGjkPairDetector detector(shape_a, shape_b, &simplex_, &penetration_);
    btGjkPairDetector::ClosestPointInput input;
    input.m_transformA = a.getWorldTransform();
    input.m_transformB = b.getWorldTransform();
    btPointCollector result;
    detector.getClosestPoints(input, result, nullptr);
    return result.m_hasResult && result.m_distance < 0;
  }

  std::string name(const Tag& tag) const {
    return tag.link >= 0 ? arm_->links()[tag.link].name : "object:" + table_[tag.object].spec.name;
  }

  const ArmModel* arm_;
  ObjectTable table_;
  std::unique_ptr<btDefaultCollisionConfiguration> configuration_;
  std::unique_ptr<btCollisionDispatcher> dispatcher_;
  std::unique_ptr<btDbvtBroadphase> broadphase_;
  std::unique_ptr<btCollisionWorld> world_;
  PairFilter filter_;
  std::vector<std::vector<bool>> self_pairs_;
  std::vector<std::unique_ptr<btCollisionShape>> arm_shapes_;
  std::vector<std::unique_ptr<btCollisionObject>> arm_objects_;
  std::vector<std::unique_ptr<Tag>> arm_tags_;
  std::vector<int> arm_body_link_;
  std::vector<Eigen::Isometry3d> arm_body_origin_;
  std::vector<std::unique_ptr<btCollisionShape>> object_shapes_;
  std::vector<std::unique_ptr<btCollisionObject>> objects_;
  std::vector<std::unique_ptr<Tag>> object_tags_;
  mutable std::vector<Eigen::Isometry3d> frames_;
  mutable btVoronoiSimplexSolver simplex_;
  mutable btGjkEpaPenetrationDepthSolver penetration_;
};

bool PairFilter::needBroadphaseCollision(btBroadphaseProxy* a, btBroadphaseProxy* b) const {
  const auto* tag_a = static_cast<const Tag*>(static_cast<btCollisionObject*>(a->m_clientObject)->getUserPointer());
  const auto* tag_b = static_cast<const Tag*>(static_cast<btCollisionObject*>(b->m_clientObject)->getUserPointer());
  return tag_a && tag_b && world->mayMeet(*tag_a, *tag_b);
}

}  // namespace
}  // namespace manip::bullet

MANIP_PLUGIN(manip::CollisionWorld, "bullet_collision", manip::bullet::BulletCollision)

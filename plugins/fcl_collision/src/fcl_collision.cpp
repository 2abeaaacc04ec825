// Role `collision_world` in 3D with FCL 0.7, MoveIt's default checker: the arm's bodies and the
// objects as FCL primitives (box, cylinder, sphere) and meshes as bounding volume trees of
// their triangles (OBBRSS, as MoveIt builds them). A query places the arm's bodies, rejects
// pairs whose tight axis-aligned bounds are apart, and asks fcl::collide for a yes or no on
// the rest.
//
// Why pairs and not an FCL broad-phase manager: the scenes are seven or so moving bodies and ten
// to a few hundred static objects, and a manager's tree would be refitted on every query; a
// manager was not measured here, but pairs with tight bounds check the six-axis arm among ten
// boxes in about 3 us (BM_CollisionCheck_SixAxis/fcl), a quarter of bullet_collision's time.
// Unlike bullet_collision, a query may allocate: FCL's GJK path (libccd, used for cylinders
// against boxes and cylinders) makes its support objects on the heap on each call.
//
// A mesh is its surface to FCL: a primitive wholly inside a mesh, touching no triangle, is not
// a collision (MoveIt has the same limit). Everything else follows bullet_collision: padding
// grows shapes on every side, objects rest at their elevation, carried objects move with the
// tool, the fixed base is checked against an object once per placement.
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/collision_request.h>
#include <fcl/narrowphase/collision_result.h>
#include <memory>
#include <optional>

#include "fcl_shapes.hpp"
#include "manip/arm_model.hpp"
#include "manip/collision_world.hpp"
#include "manip/object_table.hpp"

namespace manip::fcl_plugin {
namespace {

// A geometry placed in the world, with its bounds.
struct Body {
  explicit Body(std::shared_ptr<const Geometry> shape) : geometry(std::move(shape)) {}

  std::shared_ptr<const Geometry> geometry;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  Bounds bounds;

  void place(const Eigen::Isometry3d& at) {
    pose = at;
    bounds = boundsOf(*geometry, pose);
  }
};

class FclCollision : public TableWorld {
 public:
  explicit FclCollision(PluginContext& context) : TableWorld(context.arm, "fcl_collision") {
    // Links closer than this count as touching: a planner keeps the arm this far from itself,
    // as the Grasper's padding keeps it from objects, so that a path does not graze and a
    // finer re-check (by another checker) does not find the graze. 0 (the default) checks
    // contact itself. Each body of a self-collision pair is grown by half of it on every side
    // (as padding grows objects: a box's corners a little more, a mesh about its box).
    const double self_padding = context.params.number("self_padding", 0.0);
    context.params.requireRange("self_padding", self_padding, 0.0, 0.05, " m");
    pads_self_ = self_padding > 0;
    const auto& links = arm().links();
    for (size_t link = 0; link < links.size(); ++link)
      for (const CollisionBody& body : links[link].bodies) {
        const std::string what = "link '" + links[link].name + "'";
        arm_bodies_.emplace_back(makeGeometry(body.shape, 0.0, what));
        self_bodies_.emplace_back(self_padding > 0
                                      ? makeGeometry(body.shape, self_padding / 2, what)
                                      : arm_bodies_.back().geometry);
        body_link_.push_back(static_cast<int>(link));
        body_origin_.push_back(body.origin);
      }
    // The base never moves: its bodies are placed once.
    for (size_t b = 0; b < arm_bodies_.size(); ++b)
      if (body_link_[b] == 0) {
        arm_bodies_[b].place(body_origin_[b]);
        self_bodies_[b].place(body_origin_[b]);
      }
    // A yes or no is all a query needs: FCL stops at the first contact and computes no
    // contact points.
    request_.num_max_contacts = 1;
    request_.enable_contact = false;
  }

  std::unique_ptr<CollisionWorld> clone() const override {
    return std::make_unique<FclCollision>(*this);
  }

 private:
  int toolLink() const { return static_cast<int>(arm().links().size()) - 1; }

  void appendGeometry(const ObjectSpec& object) override {
    objects_.emplace_back(
        makeGeometry(object.shape, object.padding, "object '" + object.name + "'"));
    touches_base_.push_back(false);
  }

  void eraseGeometry(int i) override {
    objects_.erase(objects_.begin() + i);
    touches_base_.erase(touches_base_.begin() + i);
  }

  void placeObject(int i) override {
    const ObjectSpec& spec = table()[i].spec;
    objects_[i].place(restingPose(spec.shape, spec.pose, spec.elevation));
    touches_base_[i] = false;
    for (size_t b = 0; b < arm_bodies_.size(); ++b)
      if (body_link_[b] == 0 && touching(arm_bodies_[b], objects_[i])) touches_base_[i] = true;
  }

  bool touching(const Body& a, const Body& b) const {
    if (!a.bounds.overlaps(b.bounds)) return false;
    result_.clear();
    return fcl::collide(a.geometry->fcl.get(), a.pose, b.geometry->fcl.get(), b.pose, request_,
                        result_) > 0;
  }

  // Names are built only when a caller asks why.
  std::string linkName(size_t body) const { return arm().links()[body_link_[body]].name; }
  std::string objectName(size_t i) const {
    return "object:" + table()[static_cast<int>(i)].spec.name;
  }
  static bool found(Contact* contact, std::string first, std::string second) {
    if (contact) *contact = Contact{std::move(first), std::move(second)};
    return true;
  }

  bool check(const JointVector& q, Contact* contact) const override {
    arm().linkFrames(q, frames_);
    for (size_t b = 0; b < arm_bodies_.size(); ++b)
      if (body_link_[b] != 0) {
        arm_bodies_[b].place(frames_[body_link_[b]] * body_origin_[b]);
        if (pads_self_) self_bodies_[b].place(arm_bodies_[b].pose);
      }
    return selfCollides(contact) || hitsObstacle(contact) || carriedCollides(contact);
  }

  const Body& self(size_t body) const {
    return pads_self_ ? self_bodies_[body] : arm_bodies_[body];
  }

  bool selfCollides(Contact* contact) const {
    for (const auto& [link_a, link_b] : arm().selfCollisionPairs())
      for (size_t a = 0; a < arm_bodies_.size(); ++a) {
        if (body_link_[a] != link_a) continue;
        for (size_t b = 0; b < arm_bodies_.size(); ++b)
          if (body_link_[b] == link_b && touching(self(a), self(b)))
            return contact ? found(contact, linkName(a), linkName(b)) : true;
      }
    return false;
  }

  bool hitsObstacle(Contact* contact) const {
    const auto& entries = table().entries();
    for (size_t i = 0; i < entries.size(); ++i) {
      if (entries[i].mode != ObjectMode::obstacle) continue;
      if (touches_base_[i])
        return contact ? found(contact, arm().links()[0].name, objectName(i)) : true;
      for (size_t b = 0; b < arm_bodies_.size(); ++b)
        if (body_link_[b] != 0 && touching(arm_bodies_[b], objects_[i]))
          return contact ? found(contact, linkName(b), objectName(i)) : true;
    }
    return false;
  }

  // A carried object moves with the tool as a planar transform; it may touch the tool link
  // holding it, and nothing else.
  bool carriedCollides(Contact* contact) const {
    const auto& entries = table().entries();
    const Eigen::Isometry2d tool = planarPart(frames_.back() * arm().toolOffset());
    for (size_t i = 0; i < entries.size(); ++i) {
      if (entries[i].mode != ObjectMode::attached) continue;
      const ObjectSpec& spec = entries[i].spec;
      Body carried(objects_[i].geometry);
      carried.place(restingPose(spec.shape, toPose(tool * entries[i].in_tool), spec.elevation));
      for (size_t b = 0; b < arm_bodies_.size(); ++b)
        if (body_link_[b] != toolLink() && touching(arm_bodies_[b], carried))
          return contact ? found(contact, objectName(i), linkName(b)) : true;
      for (size_t k = 0; k < entries.size(); ++k)
        if (k != i && entries[k].mode == ObjectMode::obstacle && touching(carried, objects_[k]))
          return contact ? found(contact, objectName(i), objectName(k)) : true;
    }
    return false;
  }

  bool pads_self_ = false;                      // self_padding > 0
  std::vector<int> body_link_;                  // for each arm body, its link
  std::vector<Eigen::Isometry3d> body_origin_;  // for each arm body, its pose in the link
  std::vector<Body> objects_;                   // parallel to table().entries()
  std::vector<bool> touches_base_;              // parallel to table().entries()
  fcl::CollisionRequestd request_;
  // Scratch for one query (each thread owns its clone).
  mutable std::vector<Body> arm_bodies_;
  mutable std::vector<Body> self_bodies_;  // the same, grown for self-collision checks
  mutable std::vector<Eigen::Isometry3d> frames_;
  mutable fcl::CollisionResultd result_;
};

}  // namespace
}  // namespace manip::fcl_plugin

MANIP_PLUGIN(manip::CollisionWorld, "fcl_collision", manip::fcl_plugin::FclCollision)

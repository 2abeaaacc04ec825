// Role `collision_world` in the arm's plane: links and objects as oriented rectangles and
// circles, compared pair by pair with the separating axis test (manip/planar_geometry.hpp). A
// bounding circle per link and per object rejects far pairs first, so many objects stay cheap.
// Queries allocate nothing: all shapes live in vectors sized when the world changes.
#include <limits>
#include <optional>

#include "manip/arm_model.hpp"
#include "manip/collision_world.hpp"
#include "manip/object_table.hpp"
#include "manip/planar_geometry.hpp"

namespace manip::sat2d {
using namespace manip::planar;
namespace {

bool isUpright(const Eigen::Matrix3d& r) { return std::abs(r(2, 2) - 1.0) < 1e-9; }

Frame2 toFrame2(const Eigen::Isometry3d& t) {
  const PlanarPose pose = planarPose(t);
  return Frame2::fromAngle(pose.heading, {pose.x, pose.y});
}

struct LinkGeometry {
  std::string name;
  std::vector<Shape2> bodies;  // in the link frame
  Eigen::Vector2d bound_centre = Eigen::Vector2d::Zero();
  double bound = 0.0;
};

class Sat2dCollision : public TableWorld {
 public:
  explicit Sat2dCollision(PluginContext& context)
      : TableWorld(context.arm, "sat2d_collision"), chain_(requirePlanar(arm())) {
    if (arm().links().size() != static_cast<size_t>(arm().dof()) + 1)
      throw Error("sat2d_collision: the arm model must list one link per joint plus the base");
    for (const LinkInfo& link : arm().links()) links_.push_back(toLinkGeometry(link));
    link_frames_.resize(links_.size());
    bound_centres_.resize(links_.size());
    placed_.resize(links_.size());
    world_bodies_.resize(links_.size());
    for (size_t i = 0; i < links_.size(); ++i) world_bodies_[i].resize(links_[i].bodies.size());
  }

  std::unique_ptr<CollisionWorld> clone() const override {
    return std::make_unique<Sat2dCollision>(*this);
  }

  // Coarse to fine, as the default, with the arm placed at each step by the closed form's
  // walk: the whole segment takes the sines and cosines of three configurations.
  SegmentCheck checkSegment(const JointVector& from, const JointVector& to,
                            int steps) const override {
    SegmentCheck result;
    result.collides =
        chain_.visitCoarseToFine(from, to, steps, [&](const PlanarChain::Frames& frames) {
          ++result.checked;
          placeArm(frames);
          return checkPlaced(nullptr);
        });
    return result;
  }

 private:
  Shape2 toShape2(const Shape& shape, const Eigen::Isometry3d& origin, const std::string& owner,
                  double padding) const {
    if (shape.kind == Shape::Kind::mesh)
      throw Error("sat2d_collision cannot represent the mesh of " + owner +
                  " in the plane (use bullet_collision)");
    if (shape.kind == Shape::Kind::sphere)
      return Shape2::circle(shape.radius + padding, toFrame2(origin));
    if (!isUpright(origin.linear()) &&
        !(shape.kind == Shape::Kind::cylinder && std::abs(origin.linear()(2, 2) + 1.0) < 1e-9))
      throw Error("sat2d_collision: the " + std::string(toString(shape.kind)) + " of " + owner +
                  " is tilted out of the plane (use bullet_collision)");
    if (shape.kind == Shape::Kind::cylinder)
      return Shape2::circle(shape.radius + padding, toFrame2(origin));
    return Shape2::rectangle(shape.box_size.x() / 2 + padding, shape.box_size.y() / 2 + padding,
                             toFrame2(origin));
  }

  void appendGeometry(const ObjectSpec& object) override {
    // Footprints stand on the table, where the arm's plane meets them; a raised object might
    // pass above or below it, which a plane cannot tell.
    if (object.elevation != 0.0)
      throw Error("sat2d_collision: object '" + object.name + "' is raised " +
                  std::to_string(object.elevation) +
                  " m off the table; the planar checker takes only objects standing on it "
                  "(use bullet_collision or fcl_collision)");
    const Shape2 shape = toShape(object);
    local_shapes_.push_back(shape);
    world_shapes_.push_back(shape);
    touches_base_.push_back(false);
    obstacle_x_.push_back(0.0);
    obstacle_y_.push_back(0.0);
    obstacle_bound_.push_back(0.0);
  }

  void eraseGeometry(int i) override {
    local_shapes_.erase(local_shapes_.begin() + i);
    world_shapes_.erase(world_shapes_.begin() + i);
    touches_base_.erase(touches_base_.begin() + i);
    obstacle_x_.erase(obstacle_x_.begin() + i);
    obstacle_y_.erase(obstacle_y_.begin() + i);
    obstacle_bound_.erase(obstacle_bound_.begin() + i);
  }

  Shape2 toShape(const ObjectSpec& object) const {
    return toShape2(object.shape, Eigen::Isometry3d::Identity(), "object '" + object.name + "'",
                    object.padding);
  }

  LinkGeometry toLinkGeometry(const LinkInfo& link) const {
    LinkGeometry geometry{link.name, {}, Eigen::Vector2d::Zero(), 0.0};
    for (const CollisionBody& body : link.bodies)
      geometry.bodies.push_back(toShape2(body.shape, body.origin, "link '" + link.name + "'", 0.0));
    if (geometry.bodies.empty()) return geometry;
    for (const Shape2& body : geometry.bodies) geometry.bound_centre += body.pose.t;
    geometry.bound_centre /= static_cast<double>(geometry.bodies.size());
    for (const Shape2& body : geometry.bodies)
      geometry.bound =
          std::max(geometry.bound, (body.pose.t - geometry.bound_centre).norm() + body.bound);
    return geometry;
  }

  static PlanarChain requirePlanar(const ArmModel& arm) {
    if (std::optional<PlanarChain> chain = manip::planarChainOf(arm)) return *chain;
    throw Error(
        "sat2d_collision: the arm is not planar (every joint must turn about the base z axis and "
        "every link frame stay upright); use bullet_collision");
  }

  // The arm's link frames and bounding circles. Bodies are placed lazily, only for links whose
  // bounding circle meets something.
  void placeArm(const PlanarChain::Frames& frames) const {
    for (size_t i = 0; i < links_.size(); ++i) {
      link_frames_[i] = frames[i];
      bound_centres_[i] = link_frames_[i].apply(links_[i].bound_centre);
      placed_[i] = false;
    }
    tool_frame_ = frames[links_.size()];
  }

  const std::vector<Shape2>& bodiesOf(size_t link) const {
    if (!placed_[link]) {
      for (size_t b = 0; b < links_[link].bodies.size(); ++b)
        world_bodies_[link][b] = links_[link].bodies[b].placed(link_frames_[link]);
      placed_[link] = true;
    }
    return world_bodies_[link];
  }

  bool linkTouches(size_t link, const Shape2& shape) const {
    const LinkGeometry& geometry = links_[link];
    if (geometry.bodies.empty()) return false;
    const double reach = geometry.bound + shape.bound;
    if ((bound_centres_[link] - shape.pose.t).squaredNorm() > reach * reach) return false;
    for (const Shape2& body : bodiesOf(link))
      if (overlap(body, shape)) return true;
    return false;
  }

  // Names are only built when a caller asked why: plain queries allocate nothing.
  template <typename First, typename Second>
  static bool report(Contact* contact, First first, Second second) {
    if (contact) *contact = Contact{first(), second()};
    return true;
  }
  auto linkOf(size_t link) const {
    return [this, link] { return links_[link].name; };
  }
  auto objectOf(size_t i) const {
    return [this, i] { return "object:" + table()[static_cast<int>(i)].spec.name; };
  }

  // The base (link 0) never moves, so whether a resting object touches it is decided once.
  // Objects that are not obstacles get a NaN position in the flat arrays: no circle meets it.
  void placeObject(int i) override {
    const PlanarPose& pose = table()[i].spec.pose;
    world_shapes_[i] = local_shapes_[i].placed(Frame2::fromAngle(pose.heading, {pose.x, pose.y}));
    const bool obstacle = table()[i].mode == ObjectMode::obstacle;
    obstacle_x_[i] =
        obstacle ? world_shapes_[i].pose.t.x() : std::numeric_limits<double>::quiet_NaN();
    obstacle_y_[i] = world_shapes_[i].pose.t.y();
    obstacle_bound_[i] = world_shapes_[i].bound;
    link_frames_[0] = Frame2{};
    bound_centres_[0] = links_[0].bound_centre;
    placed_[0] = false;
    touches_base_[i] = linkTouches(0, world_shapes_[i]);
  }

  bool check(const JointVector& q, Contact* contact) const override {
    chain_.frames(q, frames_);
    placeArm(frames_);
    return checkPlaced(contact);
  }

  bool checkPlaced(Contact* contact) const {
    const size_t tool_link = links_.size() - 1;
    for (const auto& [a, b] : arm().selfCollisionPairs()) {
      const double reach = links_[a].bound + links_[b].bound;
      if ((bound_centres_[a] - bound_centres_[b]).squaredNorm() > reach * reach) continue;
      for (const Shape2& body : bodiesOf(b))
        if (linkTouches(a, body)) return report(contact, linkOf(a), linkOf(b));
    }
    const auto& entries = table().entries();
    for (size_t i = 0; i < entries.size(); ++i)
      if (entries[i].mode == ObjectMode::obstacle && touches_base_[i])
        return report(contact, linkOf(0), objectOf(i));
    // Bounding circles first, over flat arrays the compiler can vectorise; the exact test only
    // for the few pairs that pass.
    const size_t count = obstacle_x_.size();
    for (size_t link = 1; link < links_.size(); ++link) {
      if (links_[link].bodies.empty()) continue;
      const double cx = bound_centres_[link].x(), cy = bound_centres_[link].y(),
                   r = links_[link].bound;
      for (size_t i = 0; i < count; ++i) {
        const double dx = obstacle_x_[i] - cx, dy = obstacle_y_[i] - cy,
                     reach = r + obstacle_bound_[i];
        if (dx * dx + dy * dy > reach * reach || !(dx == dx)) continue;
        for (const Shape2& body : bodiesOf(link))
          if (overlap(body, world_shapes_[i])) return report(contact, linkOf(link), objectOf(i));
      }
    }
    // A carried object moves with the tool; it may touch the hand that carries it, nothing else.
    for (size_t i = 0; i < entries.size(); ++i) {
      if (entries[i].mode != ObjectMode::attached) continue;
      const Eigen::Isometry2d& in_tool = entries[i].in_tool;
      const Frame2 carried = tool_frame_ * Frame2{in_tool.linear()(0, 0), in_tool.linear()(1, 0),
                                                  in_tool.translation()};
      const Shape2 shape = local_shapes_[i].placed(carried);
      for (size_t link = 0; link < tool_link; ++link)
        if (linkTouches(link, shape)) return report(contact, objectOf(i), linkOf(link));
      for (size_t k = 0; k < entries.size(); ++k)
        if (k != i && entries[k].mode == ObjectMode::obstacle && overlap(shape, world_shapes_[k]))
          return report(contact, objectOf(i), objectOf(k));
    }
    return false;
  }

  PlanarChain chain_;
  std::vector<LinkGeometry> links_;
  std::vector<Shape2> local_shapes_;  // objects in their own frame, padding included
  std::vector<Shape2> world_shapes_;  // objects where they rest
  // Scratch for one query, sized once: queries allocate nothing.
  mutable PlanarChain::Frames frames_;
  mutable std::vector<Frame2> link_frames_;
  mutable Frame2 tool_frame_;
  mutable std::vector<std::vector<Shape2>> world_bodies_;
  mutable std::vector<Eigen::Vector2d> bound_centres_;
  mutable std::vector<char> placed_;
  // Parallel to the objects.
  std::vector<char> touches_base_;
  std::vector<double> obstacle_x_, obstacle_y_, obstacle_bound_;
};

}  // namespace
}  // namespace manip::sat2d

MANIP_PLUGIN(manip::CollisionWorld, "sat2d_collision", manip::sat2d::Sat2dCollision)

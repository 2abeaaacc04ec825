#include "manip/scene.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <string>
#include <unordered_map>
#include <unordered_set>

#include "config/yaml_reader.hpp"
#include "manip/planar_geometry.hpp"

namespace manip {
namespace {

constexpr double kMaxTimeLimit = 3600.0;  // s, a request's time_limit
constexpr double kMaxElevation = 10.0;    // m, an object's bottom above or below the table

// A JointVector holds at most kMaxJoints values in place: more would be written past its end.
JointVector toJoints(const YamlReader& r, const YAML::Node& node, const std::string& what) {
  const std::vector<double> values = r.numbers(node, what);
  if (values.size() > static_cast<size_t>(kMaxJoints))
    r.fail(node, what + " has " + std::to_string(values.size()) +
                     " joint values; an arm has at most " + std::to_string(kMaxJoints));
  JointVector q(static_cast<int>(values.size()));
  for (size_t j = 0; j < values.size(); ++j) q[static_cast<int>(j)] = values[j];
  return q;
}

// Footprints binned in a uniform grid, so checking each new object against those before it is
// near constant time: a scene of 100,000 objects loads in seconds, not hours.
class FootprintGrid {
 public:
  // Indices of earlier footprints whose cells `shape` touches, in increasing order.
  std::vector<int> near(const planar::Shape2& shape) const {
    std::vector<int> found = large_;
    if (large(shape)) {  // every earlier object may be under it
      found.resize(static_cast<size_t>(count_));
      std::iota(found.begin(), found.end(), 0);
      return found;
    }
    forCells(shape, [&](long key) {
      if (const auto cell = cells_.find(key); cell != cells_.end())
        found.insert(found.end(), cell->second.begin(), cell->second.end());
    });
    std::sort(found.begin(), found.end());
    found.erase(std::unique(found.begin(), found.end()), found.end());
    return found;
  }
  void add(const planar::Shape2& shape, int index) {
    ++count_;
    if (large(shape))
      large_.push_back(index);
    else
      forCells(shape, [&](long key) { cells_[key].push_back(index); });
  }

 private:
  static constexpr double kCell = 0.05;  // m, about a game piece's diameter
  // Objects wider than this many cells (a metre) are kept in a list every object is checked
  // against: binning them would take as long as their area, unbounded for a hostile radius.
  static constexpr double kLargeSpan = 20.0;
  static constexpr double kMaxCell = 1e6;
  static bool large(const planar::Shape2& shape) { return 2.0 * shape.bound / kCell > kLargeSpan; }
  template <typename Visit>
  static void forCells(const planar::Shape2& shape, Visit&& visit) {
    // Clamped to +-50 km: an object farther out shares the border cells (the grid only picks
    // the pairs to check exactly), and the index stays far from overflowing a long.
    const auto cell = [](double v) {
      return static_cast<long>(std::clamp(std::floor(v / kCell), -kMaxCell, kMaxCell));
    };
    for (long ix = cell(shape.pose.t.x() - shape.bound); ix <= cell(shape.pose.t.x() + shape.bound);
         ++ix)
      for (long iy = cell(shape.pose.t.y() - shape.bound);
           iy <= cell(shape.pose.t.y() + shape.bound); ++iy)
        visit(ix * 1'000'003 + iy);
  }
  std::unordered_map<long, std::vector<int>> cells_;
  std::vector<int> large_;
  int count_ = 0;
};

planar::Shape2 footprint(const ObjectSpec& o) {
  const auto pose = planar::Frame2::fromAngle(o.pose.heading, {o.pose.x, o.pose.y});
  if (o.shape.kind == Shape::Kind::box)
    return planar::Shape2::rectangle(o.shape.box_size.x() / 2, o.shape.box_size.y() / 2, pose);
  return planar::Shape2::circle(o.shape.radius, pose);
}

// Whether two objects share some height above the table: footprints that overlap only
// collide if they do (a box on a shelf above another).
bool shareHeight(const ObjectSpec& a, const ObjectSpec& b) {
  // A scene's shapes (box, cylinder, sphere) are centred on their origin: the top is as far
  // above it as the bottom is below.
  const auto top = [](const ObjectSpec& o) { return o.elevation - 2.0 * lowestPoint(o.shape); };
  return a.elevation < top(b) && b.elevation < top(a);
}

SceneObject readObject(const YamlReader& r, const YAML::Node& node) {
  r.rejectUnknownKeys(node,
                      {"name", "shape", "radius", "height", "size", "position", "yaw", "movable"},
                      "an object");
  SceneObject object;
  ObjectSpec& spec = object.spec;
  spec.name = r.text(r.required(node, "name", "object"), "name");
  const std::string what = "object '" + spec.name + "'";
  const YAML::Node shape = r.required(node, "shape", what);
  const std::string kind = r.text(shape, "shape");
  auto reject = [&](const char* key) {
    if (node[key]) r.fail(node[key], what + ": '" + key + "' does not apply to a " + kind);
  };
  if (kind == "cylinder") {
    spec.shape = Shape::cylinder(r.positive(r.required(node, "radius", what), what + " radius"),
                                 r.positive(r.required(node, "height", what), what + " height"));
    reject("size");
  } else if (kind == "sphere") {
    spec.shape = Shape::sphere(r.positive(r.required(node, "radius", what), what + " radius"));
    reject("size");
    reject("height");
  } else if (kind == "box") {
    const YAML::Node size = r.required(node, "size", what);
    const auto extents = r.numbers(size, what + " size", 3);
    for (double e : extents)
      if (e <= 0.0) r.fail(size, what + ": every box size must be positive");
    spec.shape = Shape::box({extents[0], extents[1], extents[2]});
    reject("radius");
    reject("height");
  } else {
    r.fail(shape, what + ": unknown shape '" + kind + "' (expected cylinder, box or sphere)");
  }
  // [x, y] stands on the table; [x, y, z] is raised, its bottom z above it (a shelf).
  const YAML::Node position_node = r.required(node, "position", what);
  const auto position = r.numbers(position_node, what + " position");
  if (position.size() != 2 && position.size() != 3)
    r.fail(position_node, what + " position must be [x, y] or [x, y, z] (got " +
                              std::to_string(position.size()) +
                              (position.size() == 1 ? " number)" : " numbers)"));
  spec.pose = {position[0], position[1], node["yaw"] ? r.number(node["yaw"], what + " yaw") : 0.0};
  if (position.size() == 3) {
    // Ten metres either way is far past any arm; beyond, heights lose their millimetres.
    if (std::abs(position[2]) > kMaxElevation)
      r.fail(position_node, what + " is " + std::to_string(position[2]) +
                                " m above the table; at most " +
                                std::to_string(static_cast<int>(kMaxElevation)) + " m either way");
    spec.elevation = position[2];
  }
  if (const YAML::Node movable = node["movable"])
    object.movable = r.flag(movable, what + ": 'movable'");
  return object;
}

// The budget the request's planner calls and relocation attempts share: an hour is far past
// any move (the shipped scenes give 30 s), and far beyond it the deadline overflows the clock
// (1e300 s wraps round to a time already past).
double readTimeLimit(const YamlReader& r, const YAML::Node& node) {
  const double limit = r.positive(node, "request time_limit");
  if (limit > kMaxTimeLimit)
    r.fail(node, "request time_limit must be at most " +
                     std::to_string(static_cast<int>(kMaxTimeLimit)) + " s (got " + node.Scalar() +
                     ")");
  return limit;
}

// move_joints' `joints`, move_pose's `position` and `orientation` (a quaternion [x, y, z, w],
// as ROS writes them; without it, any orientation will do). Each belongs to its type only, so
// a goal meant for one is not silently ignored by another.
void readGoals(const YamlReader& r, const YAML::Node& node, Request& request) {
  const bool joints = request.type == RequestType::move_joints;
  const bool pose = request.type == RequestType::move_pose;
  for (const char* key : {"joints", "position", "orientation"})
    if (node[key] && (std::string(key) == "joints" ? !joints : !pose))
      r.fail(node[key], std::string("request ") + key + " does not apply to " +
                            toString(request.type) + " (it belongs to " +
                            (std::string(key) == "joints" ? "move_joints" : "move_pose") + ")");
  if (joints) request.joint_goal = toJoints(r, r.required(node, "joints", "move_joints"), "joints");
  if (!pose) return;
  PoseGoal goal;
  const auto position = r.numbers(r.required(node, "position", "move_pose"), "request position", 3);
  goal.position = {position[0], position[1], position[2]};
  goal.position_only = !node["orientation"];
  if (const YAML::Node orientation = node["orientation"]) {
    const auto q = r.numbers(orientation, "request orientation [x, y, z, w]", 4);
    const Eigen::Quaterniond quaternion(q[3], q[0], q[1], q[2]);
    if (std::abs(quaternion.norm() - 1.0) > 1e-3)
      r.fail(orientation,
             "request orientation must be a unit quaternion [x, y, z, w] (its norm is " +
                 std::to_string(quaternion.norm()) + ")");
    goal.orientation = quaternion.normalized();
  }
  request.pose_goal = goal;
}

Request readRequest(const YamlReader& r, const YAML::Node& node) {
  r.rejectUnknownKeys(
      node,
      {"type", "object", "target", "target_heading", "rest", "rest_state", "relocate",
       "sweep_start", "sweep_angle", "seed", "time_limit", "joints", "position", "orientation"},
      "the request");
  static const std::map<std::string, RequestType> types = {
      {"move_to", RequestType::move_to},
      {"grasp", RequestType::grasp},
      {"rest", RequestType::rest},
      {"sweep", RequestType::sweep},
      {"check_graspable", RequestType::check_graspable},
      {"check_movable", RequestType::check_movable},
      {"move_joints", RequestType::move_joints},
      {"move_pose", RequestType::move_pose}};
  Request request;
  const YAML::Node type = r.required(node, "type", "request");
  const auto found = types.find(r.text(type, "request type"));
  if (found == types.end())
    r.fail(type, "unknown request type '" + type.Scalar() +
                     "' (expected move_to, grasp, rest, sweep, check_graspable, check_movable, "
                     "move_joints or move_pose)");
  request.type = found->second;
  if (node["object"]) request.object = r.text(node["object"], "request object");
  if (node["target"]) {
    const auto target = r.numbers(node["target"], "request target", 2);
    request.target = Eigen::Vector2d(target[0], target[1]);
  }
  if (node["target_heading"])
    request.target_heading = r.number(node["target_heading"], "request target_heading");
  if (const YAML::Node rest = node["rest"]) {
    const std::string value = r.text(rest, "request rest");
    if (value != "stay" && value != "settle")
      r.fail(rest, "request rest must be 'stay' or 'settle' (got '" + value + "')");
    request.rest = value == "stay" ? RestType::stay : RestType::settle;
  }
  if (const YAML::Node relocate = node["relocate"]) {
    static const std::map<std::string, Relocate> modes = {
        {"never", Relocate::never}, {"aside", Relocate::aside}, {"restore", Relocate::restore}};
    const auto mode = modes.find(r.text(relocate, "request relocate"));
    if (mode == modes.end())
      r.fail(relocate, "request relocate must be 'never', 'aside' or 'restore' (got '" +
                           relocate.Scalar() + "')");
    request.relocate = mode->second;
  }
  if (node["rest_state"])
    request.rest_state = toJoints(r, node["rest_state"], "request rest_state");
  if (node["sweep_start"])
    request.sweep_start = r.number(node["sweep_start"], "request sweep_start");
  if (node["sweep_angle"])
    request.sweep_angle = r.number(node["sweep_angle"], "request sweep_angle");
  if (const YAML::Node seed = node["seed"]) {
    const double value = r.number(seed, "request seed");
    if (value < 0 || value != std::floor(value) || value > 4294967295.0)
      r.fail(seed, "request seed must be a whole number >= 0");
    request.seed = static_cast<unsigned>(value);
  }
  if (const YAML::Node limit = node["time_limit"]) request.time_limit = readTimeLimit(r, limit);
  readGoals(r, node, request);
  return request;
}

}  // namespace

const char* toString(RequestType type) {
  switch (type) {
    case RequestType::move_to:
      return "move_to";
    case RequestType::grasp:
      return "grasp";
    case RequestType::rest:
      return "rest";
    case RequestType::sweep:
      return "sweep";
    case RequestType::check_graspable:
      return "check_graspable";
    case RequestType::check_movable:
      return "check_movable";
    case RequestType::move_joints:
      return "move_joints";
    case RequestType::move_pose:
      return "move_pose";
  }
  return "?";
}

const char* toString(Relocate relocate) {
  switch (relocate) {
    case Relocate::never:
      return "never";
    case Relocate::aside:
      return "aside";
    case Relocate::restore:
      return "restore";
  }
  return "?";
}

Request Request::moveTo(std::string object, Eigen::Vector2d target) {
  Request request;
  request.type = RequestType::move_to;
  request.object = std::move(object);
  request.target = target;
  return request;
}

Request Request::sweep(double start, double angle) {
  Request request;
  request.type = RequestType::sweep;
  request.sweep_start = start;
  request.sweep_angle = angle;
  return request;
}

Scene Scene::load(const std::string& path) {
  const YamlReader r(path);
  const YAML::Node root = r.load();
  if (!root || root.IsNull()) throw ConfigError(path, 1, 1, "the scene file is empty");
  r.rejectUnknownKeys(root, {"arm", "objects", "request", "table"}, "the scene file");
  Scene scene;
  if (root["arm"]) scene.arm = toJoints(r, root["arm"], "arm");
  if (const YAML::Node table = root["table"]) {
    r.rejectUnknownKeys(table, {"size"}, "'table'");
    const auto size = r.numbers(r.required(table, "size", "table"), "table size", 2);
    if (size[0] <= 0 || size[1] <= 0) r.fail(table["size"], "table size must be positive");
    scene.table_size = {size[0], size[1]};
  }
  if (const YAML::Node objects = root["objects"]) {
    if (!objects.IsSequence() && !objects.IsNull()) r.fail(objects, "'objects' must be a list");
    std::vector<YAML::Node> nodes;
    std::unordered_set<std::string> names;
    FootprintGrid grid;
    for (const auto& node : objects) {
      SceneObject object = readObject(r, node);
      if (!names.insert(object.spec.name).second)
        r.fail(node["name"], "duplicate object name '" + object.spec.name + "'");
      const planar::Shape2 shape = footprint(object.spec);
      for (const int k : grid.near(shape)) {
        const ObjectSpec& other = scene.objects[static_cast<size_t>(k)].spec;
        if (shareHeight(other, object.spec) && planar::overlap(footprint(other), shape))
          r.fail(node, "object '" + object.spec.name + "' overlaps object '" + other.name + "' (" +
                           r.where(nodes[static_cast<size_t>(k)]) + "is the other)");
      }
      grid.add(shape, static_cast<int>(scene.objects.size()));
      if (!scene.onTable({object.spec.pose.x, object.spec.pose.y}))
        r.fail(node["position"], "object '" + object.spec.name + "' is off the table (a " +
                                     std::to_string(scene.table_size.x()) + " x " +
                                     std::to_string(scene.table_size.y()) +
                                     " m square around the base)");
      nodes.push_back(node);
      scene.objects.push_back(std::move(object));
    }
  }
  if (root["request"]) scene.request = readRequest(r, root["request"]);
  return scene;
}

const SceneObject* Scene::find(const std::string& name) const {
  for (const auto& object : objects)
    if (object.spec.name == name) return &object;
  return nullptr;
}

bool Scene::onTable(const Eigen::Vector2d& point) const {
  return std::abs(point.x()) <= table_size.x() / 2 && std::abs(point.y()) <= table_size.y() / 2;
}

}  // namespace manip

#include "replay.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>

namespace manip {
namespace {

nlohmann::json joints(const JointVector& q) {
  nlohmann::json values = nlohmann::json::array();
  for (int j = 0; j < q.size(); ++j) values.push_back(q[j]);
  return values;
}

nlohmann::json planarFrame(const Eigen::Isometry3d& t) {
  const PlanarPose pose = planarPose(t);
  return {pose.x, pose.y, pose.heading};
}

// The 3D fields are rounded, positions to 0.1 um and quaternions to 1e-8, far below what a
// viewer shows: the shortest decimal of a rounded number is short, which keeps a long
// replay's frames (a pose per link) about a third smaller than at full precision.
// Dividing by the scale (not multiplying by its inverse) gives the double nearest the decimal.
double rounded(double value, double scale) { return std::round(value * scale) / scale; }

nlohmann::json point3d(const Eigen::Vector3d& p) {
  return {rounded(p.x(), 1e7), rounded(p.y(), 1e7), rounded(p.z(), 1e7)};
}

// A pose in 3D for the viewer's 3D view: [x, y, z, qx, qy, qz, qw].
nlohmann::json pose3d(const Eigen::Isometry3d& t) {
  const Eigen::Quaterniond q(t.rotation());
  nlohmann::json pose = point3d(t.translation());
  for (const double c : {q.x(), q.y(), q.z(), q.w()}) pose.push_back(rounded(c, 1e8));
  return pose;
}

// Meshes with more triangles or vertices than this are described by their bounding box only,
// so that a replay of an arm with detailed meshes stays small.
constexpr std::size_t kMaxMeshTriangles = 2000;
constexpr std::size_t kMaxMeshVertices = 2000;

// A shape's full 3D form in its own frame (a cylinder's length is along its z axis).
nlohmann::json solidJson(const Shape& shape) {
  nlohmann::json solid = {{"shape", toString(shape.kind)}};
  switch (shape.kind) {
    case Shape::Kind::box:
      solid["size"] = point3d(shape.box_size);
      break;
    case Shape::Kind::cylinder:
      solid["radius"] = shape.radius;
      solid["length"] = shape.height;
      break;
    case Shape::Kind::sphere:
      solid["radius"] = shape.radius;
      break;
    case Shape::Kind::mesh:
      if (!shape.hull_points.empty() && shape.triangles.size() <= kMaxMeshTriangles &&
          shape.hull_points.size() <= kMaxMeshVertices) {
        nlohmann::json vertices = nlohmann::json::array(), triangles = nlohmann::json::array();
        for (const auto& p : shape.hull_points) vertices.push_back(point3d(p));
        for (const auto& t : shape.triangles) triangles.push_back({t[0], t[1], t[2]});
        solid["vertices"] = vertices;
        solid["triangles"] = triangles;  // empty: draw the hull of the vertices
      } else if (!shape.hull_points.empty()) {
        Eigen::Vector3d low = shape.hull_points.front(), high = low;
        for (const auto& p : shape.hull_points) {
          low = low.cwiseMin(p);
          high = high.cwiseMax(p);
        }
        solid["bounds"] = {point3d(low), point3d(high)};
      }
      break;
  }
  return solid;
}

nlohmann::json objectsJson(const std::vector<ObjectState>& objects) {
  nlohmann::json list = nlohmann::json::array();
  for (const auto& o : objects)
    list.push_back({{"name", o.name}, {"position", {o.pose.x, o.pose.y}}, {"yaw", o.pose.heading}});
  return list;
}

nlohmann::json relocationsJson(const std::vector<Relocation>& relocations) {
  nlohmann::json list = nlohmann::json::array();
  for (const Relocation& r : relocations)
    list.push_back({{"object", r.object},
                    {"from", {r.from.x, r.from.y}},
                    {"to", {r.to.x, r.to.y}},
                    {"restored", r.restored},
                    {"nudged", r.nudged}});
  return list;
}

}  // namespace

nlohmann::json resultJson(const ArmModel& arm, const GraspResult& result, bool executed) {
  nlohmann::json out;
  out["ok"] = result.ok;
  out["request"] = toString(result.request);
  out["error"] = result.ok ? nlohmann::json(nullptr) : nlohmann::json(toString(result.error));
  out["message"] = result.message;
  if (!result.ok) out["failed_step"] = result.failed_step;
  nlohmann::json names = nlohmann::json::array();
  for (const auto& joint : arm.joints()) names.push_back(joint.name);
  out["joint_names"] = names;
  nlohmann::json phases = nlohmann::json::array();
  for (const Phase& phase : result.phases) {
    nlohmann::json path = nlohmann::json::array();
    for (const auto& q : phase.path) path.push_back(joints(q));
    const PlanningStatistics& stats = phase.statistics;
    phases.push_back({{"name", toString(phase.kind)},
                      {"object", phase.object},
                      {"path", path},
                      {"planning_time_s", phase.planning_time},
                      {"statistics",
                       {{"iterations", stats.iterations},
                        {"restarts", stats.restarts},
                        {"start_tree_size", stats.start_tree_size},
                        {"goal_tree_size", stats.goal_tree_size},
                        {"collision_checks", stats.collision_checks}}}});
  }
  out["phases"] = phases;
  out["relocations"] = relocationsJson(result.relocations);
  out["planning_time_s"] = result.planning_time;
  out["replans"] = result.replans;
  if (executed) out["objects"] = objectsJson(result.objects);
  if (result.error == ErrorKind::actuator_fault || result.error == ErrorKind::interrupted) {
    const ExecutionResult& fault = result.fault;
    out["fault"] = {
        {"phase", result.fault_phase},
        {"servo", fault.servo >= 0 ? nlohmann::json(fault.servo) : nlohmann::json(nullptr)},
        {"joint", fault.joint.empty() ? nlohmann::json(nullptr) : nlohmann::json(fault.joint)},
        {"joint_state",
         fault.joint_state.size() ? joints(fault.joint_state) : nlohmann::json(nullptr)}};
  }
  return out;
}

Replay::Replay(const ArmModel& arm, const Scene& scene) : arm_(arm) {
  nlohmann::json links = nlohmann::json::array();
  for (const LinkInfo& link : arm.links()) {
    nlohmann::json bodies = nlohmann::json::array();
    for (const CollisionBody& body : link.bodies) {
      nlohmann::json b = {{"shape", toString(body.shape.kind)},
                          {"origin", planarFrame(body.origin)},
                          {"origin3d", pose3d(body.origin)},
                          {"solid", solidJson(body.shape)}};
      if (body.shape.kind == Shape::Kind::box)
        b["size"] = {body.shape.box_size.x(), body.shape.box_size.y()};
      else
        b["radius"] = body.shape.radius;
      bodies.push_back(b);
    }
    links.push_back({{"name", link.name}, {"bodies", bodies}});
  }
  json_ = {{"format", "manip-replay-1"},
           {"spatial", arm.planarChain() == nullptr},  // the viewer opens in 3D
           {"links", links},
           {"tool_offset", pose3d(arm.toolOffset())},
           {"objects", nlohmann::json::array()},
           {"frames", nlohmann::json::array()},
           {"events", nlohmann::json::array()}};
  addObjects(scene);
}

void Replay::addObjects(const Scene& scene) {
  for (const auto& object : scene.objects) {
    if (!object_names_.insert(object.spec.name).second) continue;
    nlohmann::json o = {{"name", object.spec.name},
                        {"shape", toString(object.spec.shape.kind)},
                        {"movable", object.movable},
                        {"position", {object.spec.pose.x, object.spec.pose.y}},
                        {"yaw", object.spec.pose.heading},
                        {"elevation", object.spec.elevation},
                        {"z", object.spec.elevation - lowestPoint(object.spec.shape)},
                        {"solid", solidJson(object.spec.shape)}};
    if (object.spec.shape.kind == Shape::Kind::box)
      o["size"] = {object.spec.shape.box_size.x(), object.spec.shape.box_size.y()};
    else
      o["radius"] = object.spec.shape.radius;
    json_["objects"].push_back(o);
  }
}

void Replay::setBoard(const Eigen::Vector2d& centre, double pitch, double angle) {
  json_["board"] = {{"centre", {centre.x(), centre.y()}}, {"pitch", pitch}, {"angle", angle}};
}

double Replay::lastTime() const {
  return json_["frames"].empty() ? 0.0 : json_["frames"].back()["t"].get<double>();
}

void Replay::addMessage(const std::string& message) {
  json_["events"].push_back(
      {{"t", lastTime()}, {"message", message}, {"ok", true}, {"paths", nlohmann::json::array()}});
}

void Replay::addFrame(double time, const JointVector& q, const std::vector<ObjectState>& objects) {
  std::vector<Eigen::Isometry3d> frames;
  arm_.linkFrames(q, frames);
  nlohmann::json links = nlohmann::json::array(), links3d = nlohmann::json::array();
  for (const auto& frame : frames) {
    links.push_back(planarFrame(frame));
    links3d.push_back(pose3d(frame));
  }
  const Eigen::Isometry3d tool = arm_.toolFrame(q);
  json_["frames"].push_back({{"t", time},
                             {"q", joints(q)},
                             {"links", links},
                             {"links3d", links3d},
                             {"tool", planarFrame(tool)},
                             {"tool3d", pose3d(tool)},
                             {"objects", objectsJson(objects)}});
}

void Replay::addResult(const GraspResult& result) {
  nlohmann::json tool_paths = nlohmann::json::array();
  for (const Phase& phase : result.phases) {
    nlohmann::json points = nlohmann::json::array(), points3d = nlohmann::json::array();
    for (const auto& q : phase.path) {
      const Eigen::Vector3d p = arm_.toolFrame(q).translation();
      points.push_back({p.x(), p.y()});
      points3d.push_back(point3d(p));
    }
    tool_paths.push_back({{"name", toString(phase.kind)},
                          {"object", phase.object},
                          {"points", points},
                          {"points3d", points3d}});
  }
  json_["events"].push_back(
      {{"t", lastTime()},
       {"message",
        result.ok ? result.message : std::string(toString(result.error)) + ": " + result.message},
       {"ok", result.ok},
       {"relocations", relocationsJson(result.relocations)},
       {"paths", tool_paths}});
}

std::string jsonText(const nlohmann::json& json, int indent) {
  return json.dump(indent, ' ', false, nlohmann::json::error_handler_t::replace);
}

void requireWritable(const std::string& file) {
  std::ofstream out(file, std::ios::app);
  if (!out) throw Error("cannot write " + file + ": " + std::strerror(errno));
}

void Replay::write(const std::string& file) const {
  std::ofstream out(file);
  if (!out) throw Error("cannot write the replay to " + file + ": " + std::strerror(errno));
  out << jsonText(json_) << "\n";
  out.close();
  if (!out) throw Error("writing the replay to " + file + " failed: " + std::strerror(errno));
}

}  // namespace manip

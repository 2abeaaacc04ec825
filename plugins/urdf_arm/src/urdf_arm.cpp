// Role `arm_model` from a URDF: the serial chain from the config's base_link to tool_link.
//
// Fixed joints are folded into the moving link before them (as URDF tools "lump" links), so
// every link here carries one frame: link 0 is the base, link i+1 is moved by joint i. Links
// hanging off the chain by fixed joints are folded in too; moving side branches are ignored.
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <assimp/Importer.hpp>
#include <cmath>
#include <filesystem>
#include <initializer_list>
#include <map>
#include <optional>
#include <set>

#include "manip/arm_model.hpp"
#include "manip/config.hpp"
#include "urdf_source.hpp"

namespace manip::urdf_arm {
namespace {

Eigen::Isometry3d toEigen(const urdf::Pose& pose) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
  t.linear() =
      Eigen::Quaterniond(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z)
          .normalized()
          .toRotationMatrix();
  return t;
}

// The mesh's vertices and triangles (for the collision plugins: Bullet takes the hull of the
// vertices, FCL the triangles).
void loadMesh(const std::string& file, const Eigen::Vector3d& scale, const std::string& where,
              Shape& shape) {
  Assimp::Importer importer;
  const aiScene* scene =
      importer.ReadFile(file, aiProcess_JoinIdenticalVertices | aiProcess_Triangulate);
  if (!scene || !scene->mRootNode)
    throw Error(where + "cannot read mesh " + file + ": " + importer.GetErrorString());
  std::vector<Eigen::Vector3d>& points = shape.hull_points;
  std::size_t faces = 0;
  // Meshes sit in a node hierarchy; each node's transform applies to the meshes below it.
  // Every point is checked here: the collision libraries spin forever on a hull with an
  // infinite vertex.
  auto visit = [&](auto&& self, const aiNode* node, const aiMatrix4x4& parent, int depth) -> void {
    if (depth > 64) throw Error(where + "mesh " + file + ": nodes nested more than 64 deep");
    const aiMatrix4x4 transform = parent * node->mTransformation;
    for (unsigned m = 0; m < node->mNumMeshes; ++m) {
      const aiMesh* mesh = scene->mMeshes[node->mMeshes[m]];
      faces += mesh->mNumFaces;
      const int first = static_cast<int>(points.size());
      for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
        const aiFace& face = mesh->mFaces[f];
        if (face.mNumIndices != 3) continue;  // points and lines: no area to collide with
        shape.triangles.push_back({first + static_cast<int>(face.mIndices[0]),
                                   first + static_cast<int>(face.mIndices[1]),
                                   first + static_cast<int>(face.mIndices[2])});
      }
      for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
        const aiVector3D p = transform * mesh->mVertices[v];
        const Eigen::Vector3d point(p.x * scale.x(), p.y * scale.y(), p.z * scale.z());
        if (!point.allFinite())
          throw Error(where + "mesh " + file + ": vertex " + std::to_string(v) + " of mesh " +
                      std::to_string(node->mMeshes[m]) + " is not finite");
        points.push_back(point);
      }
    }
    for (unsigned c = 0; c < node->mNumChildren; ++c)
      self(self, node->mChildren[c], transform, depth + 1);
  };
  visit(visit, scene->mRootNode, aiMatrix4x4(), 0);
  if (faces == 0) throw Error(where + "mesh " + file + " has no faces");
  if (points.size() < 4) throw Error(where + "mesh " + file + " has fewer than 4 vertices");
}

// A collision shape of zero, negative or non-finite size is a broken file, not a point.
void requirePositive(const std::string& at, const std::string& link, const std::string& what,
                     std::initializer_list<double> values) {
  for (const double value : values)
    if (!std::isfinite(value) || value <= 0.0)
      throw Error(at + "link '" + link + "': " + what + " must be positive and finite (got " +
                  std::to_string(value) + ")");
}

class UrdfArm : public ArmModel {
 public:
  explicit UrdfArm(PluginContext& context) {
    if (!context.robot) throw Error("urdf_arm needs the config's robot section");
    const RobotDescription& robot = *context.robot;
    const UrdfSource source(robot.urdf);
    buildChain(source, robot.base_link, robot.tool_link);
    buildCollisionPairs(context.params);
    planar_ = planarChainOf(*this);  // planar_ is still empty: read off the frames
  }

  const PlanarChain* planarChain() const override { return planar_ ? &*planar_ : nullptr; }

  const std::vector<JointInfo>& joints() const override { return joints_; }
  const std::vector<LinkInfo>& links() const override { return links_; }
  const std::vector<std::pair<int, int>>& selfCollisionPairs() const override { return pairs_; }
  const Eigen::Isometry3d& toolOffset() const override { return tool_offset_; }

  void linkFrames(const JointVector& q, std::vector<Eigen::Isometry3d>& frames) const override {
    frames.resize(links_.size());
    frames[0].setIdentity();
    for (size_t j = 0; j < origins_.size(); ++j)
      frames[j + 1] = frames[j] * origins_[j] * Eigen::AngleAxisd(q[static_cast<int>(j)], axes_[j]);
  }

  Eigen::Isometry3d toolFrame(const JointVector& q) const override {
    Eigen::Isometry3d frame = Eigen::Isometry3d::Identity();
    for (size_t j = 0; j < origins_.size(); ++j)
      frame = frame * origins_[j] * Eigen::AngleAxisd(q[static_cast<int>(j)], axes_[j]);
    return frame * tool_offset_;
  }

 private:
  void buildChain(const UrdfSource& source, const std::string& base, const std::string& tool) {
    const urdf::ModelInterface& model = source.model();
    for (const auto& name : {base, tool}) {
      if (!model.getLink(name)) {
        std::string known;
        for (const auto& [link_name, link] : model.links_) known += " " + link_name;
        throw Error(source.path() + ": no link named '" + name + "' (links:" + known + ")");
      }
    }
    // Walk up from the tool to the base, then read the chain base first.
    std::vector<urdf::LinkConstSharedPtr> chain;
    for (urdf::LinkConstSharedPtr link = model.getLink(tool); link; link = link->getParent()) {
      chain.insert(chain.begin(), link);
      if (link->name == base) break;
    }
    if (chain.front()->name != base)
      throw Error(source.path() + ": the chain is broken: link '" + tool + "' is not below link '" +
                  base + "'");

    links_.push_back({base, {}});
    Eigen::Isometry3d offset =
        Eigen::Isometry3d::Identity();  // chain link frame -> current URDF link
    for (size_t i = 0; i < chain.size(); ++i) {
      const urdf::LinkConstSharedPtr& link = chain[i];
      const std::string next = i + 1 < chain.size() ? chain[i + 1]->name : "";
      addBodies(source, *link, offset, next);
      if (next.empty()) break;
      const urdf::Joint& joint = *chain[i + 1]->parent_joint;
      const Eigen::Isometry3d origin = toEigen(joint.parent_to_joint_origin_transform);
      if (joint.type == urdf::Joint::FIXED) {
        offset = offset * origin;
        continue;
      }
      if (joint.type != urdf::Joint::REVOLUTE) {
        const char* kind = joint.type == urdf::Joint::CONTINUOUS  ? "continuous"
                           : joint.type == urdf::Joint::PRISMATIC ? "prismatic"
                                                                  : "floating or planar";
        throw Error(source.where("joint", joint.name) + "joint '" + joint.name + "' is " + kind +
                    "; urdf_arm supports revolute and fixed joints only");
      }
      if (!joint.limits || joint.limits->lower >= joint.limits->upper)
        throw Error(source.where("joint", joint.name) + "revolute joint '" + joint.name +
                    "' needs <limit lower upper> with lower < upper");
      const Eigen::Vector3d axis(joint.axis.x, joint.axis.y, joint.axis.z);  // not zero: checked
      joints_.push_back({joint.name, joint.limits->lower, joint.limits->upper,
                         joint.limits->velocity, axis.normalized()});
      origins_.push_back(offset * origin);
      axes_.push_back(axis.normalized());
      links_.push_back({chain[i + 1]->name, {}});
      link_index_[chain[i + 1]->name] = static_cast<int>(links_.size()) - 1;
      offset.setIdentity();
    }
    if (joints_.empty())
      throw Error(source.path() + ": no revolute joint between '" + base + "' and '" + tool + "'");
    if (static_cast<int>(joints_.size()) > kMaxJoints)
      throw Error(source.path() + ": " + std::to_string(joints_.size()) + " joints; at most " +
                  std::to_string(kMaxJoints) + " are supported");
    tool_offset_ = offset;
  }

  // Adds the collision bodies of `link`, and of links fixed to it off the chain, to the newest
  // chain link; `offset` is the pose of `link` in that chain link's frame.
  void addBodies(const UrdfSource& source, const urdf::Link& link, const Eigen::Isometry3d& offset,
                 const std::string& next_on_chain) {
    link_index_[link.name] = static_cast<int>(links_.size()) - 1;
    for (const auto& collision : link.collision_array) {
      if (!collision || !collision->geometry) continue;
      links_.back().bodies.push_back(
          {toShape(source, link.name, *collision->geometry), offset * toEigen(collision->origin)});
    }
    for (const auto& joint : link.child_joints) {
      if (joint->child_link_name == next_on_chain || joint->type != urdf::Joint::FIXED) continue;
      addBodies(source, *source.model().getLink(joint->child_link_name),
                offset * toEigen(joint->parent_to_joint_origin_transform), "");
    }
  }

  Shape toShape(const UrdfSource& source, const std::string& link, const urdf::Geometry& geometry) {
    const std::string at = source.where("link", link);
    switch (geometry.type) {
      case urdf::Geometry::BOX: {
        const auto& box = static_cast<const urdf::Box&>(geometry);
        requirePositive(at, link, "box size", {box.dim.x, box.dim.y, box.dim.z});
        return Shape::box({box.dim.x, box.dim.y, box.dim.z});
      }
      case urdf::Geometry::CYLINDER: {
        const auto& cylinder = static_cast<const urdf::Cylinder&>(geometry);
        requirePositive(at, link, "cylinder radius and length", {cylinder.radius, cylinder.length});
        return Shape::cylinder(cylinder.radius, cylinder.length);
      }
      case urdf::Geometry::SPHERE: {
        const double radius = static_cast<const urdf::Sphere&>(geometry).radius;
        requirePositive(at, link, "sphere radius", {radius});
        return Shape::sphere(radius);
      }
      case urdf::Geometry::MESH: {
        const auto& mesh = static_cast<const urdf::Mesh&>(geometry);
        std::string file = mesh.filename;
        if (file.starts_with("package://"))
          throw Error(
              at + "link '" + link + "': mesh '" + file +
              "' uses package://, which needs ROS; give a path relative to the URDF instead");
        if (file.starts_with("file://")) file = file.substr(7);
        if (std::filesystem::path(file).is_relative())
          file = (std::filesystem::path(source.path()).parent_path() / file)
                     .lexically_normal()
                     .string();
        requirePositive(at, link, "mesh scale", {mesh.scale.x, mesh.scale.y, mesh.scale.z});
        Shape shape;
        shape.kind = Shape::Kind::mesh;
        shape.source = file;
        loadMesh(file, {mesh.scale.x, mesh.scale.y, mesh.scale.z}, at, shape);
        return shape;
      }
    }
    throw Error(at + "link '" + link + "': unknown geometry type");
  }

  // Adjacent links share a joint and always touch; every other pair with bodies is checked,
  // unless the config disables it (as an SRDF's disable_collisions does).
  void buildCollisionPairs(PluginParams& params) {
    std::set<std::pair<int, int>> disabled;
    if (const YAML::Node list = params.node("disabled_collisions")) {
      if (!list.IsSequence())
        params.fail("disabled_collisions",
                    "'disabled_collisions' must be a list of [link, link] pairs");
      for (const auto& pair : list) {
        if (!pair.IsSequence() || pair.size() != 2)
          failAt(params.file(), pair, "disabled_collisions: each entry must be [link, link]");
        int index[2];
        for (int k = 0; k < 2; ++k) {
          const auto found = link_index_.find(pair[k].as<std::string>());
          if (found == link_index_.end())
            failAt(params.file(), pair[k],
                   "disabled_collisions: no link '" + pair[k].as<std::string>() + "' on the chain");
          index[k] = found->second;
        }
        disabled.insert(std::minmax(index[0], index[1]));
      }
    }
    const int n = static_cast<int>(links_.size());
    for (int a = 0; a < n; ++a)
      for (int b = a + 2; b < n; ++b)
        if (!links_[a].bodies.empty() && !links_[b].bodies.empty() && !disabled.contains({a, b}))
          pairs_.emplace_back(a, b);
  }

  std::vector<JointInfo> joints_;
  std::vector<LinkInfo> links_;
  std::vector<std::pair<int, int>> pairs_;
  std::vector<Eigen::Isometry3d> origins_;  // joint j's frame in link j's frame at q = 0
  std::vector<Eigen::Vector3d> axes_;
  std::map<std::string, int> link_index_;  // every URDF link folded into a chain link
  Eigen::Isometry3d tool_offset_ = Eigen::Isometry3d::Identity();
  std::optional<PlanarChain> planar_;
};

}  // namespace
}  // namespace manip::urdf_arm

MANIP_PLUGIN(manip::ArmModel, "urdf_arm", manip::urdf_arm::UrdfArm)

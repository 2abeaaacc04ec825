// Basic value types shared by every interface: joint vectors, planar poses, shapes, errors.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <stdexcept>
#include <string>
#include <vector>

#define MANIP_API __attribute__((visibility("default")))

namespace manip {

// The largest arm the framework plans for. Joint vectors are sized at run time but never
// touch the heap, so planners, IK and collision checks stay allocation-free in their hot loops.
inline constexpr int kMaxJoints = 8;
using JointVector = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, kMaxJoints, 1>;
using Path = std::vector<JointVector>;

// A pose in the table plane: position in metres, heading in radians about +z (REP 103).
struct PlanarPose {
  double x = 0.0;
  double y = 0.0;
  double heading = 0.0;
};

// Wraps an angle into (-pi, pi].
double wrapAngle(double angle);

// The projection of a frame onto the table plane: its position and its heading about +z.
PlanarPose planarPose(const Eigen::Isometry3d& frame);
// A planar pose as a 2-D rigid transform, and back.
Eigen::Isometry2d toIsometry(const PlanarPose& pose);
PlanarPose toPose(const Eigen::Isometry2d& transform);

// Geometry of one collision body. Boxes are given by full extents; cylinders stand along the
// local z axis. Meshes are kept as the vertices of their convex hull.
struct Shape {
  enum class Kind { box, cylinder, sphere, mesh };
  Kind kind = Kind::box;
  Eigen::Vector3d box_size = Eigen::Vector3d::Zero();
  double radius = 0.0;
  double height = 0.0;
  std::vector<Eigen::Vector3d> hull_points;  // mesh only, in the shape's frame: every vertex
  // Mesh only: its triangles, as indices into hull_points (a plugin may use the hull of the
  // points, as Bullet does, or the triangles themselves, as FCL does).
  std::vector<std::array<int, 3>> triangles;
  std::string source;  // mesh file, for messages

  static Shape box(const Eigen::Vector3d& size);
  static Shape cylinder(double radius, double height);
  static Shape sphere(double radius);
};
const char* toString(Shape::Kind kind);
// The farthest any point of `shape` is from its own origin.
MANIP_API double boundingRadius(const Shape& shape);
// The height of the lowest point of `shape` in its own frame (a mesh's lowest vertex): an
// object whose bottom is at `elevation` has its origin at elevation - lowestPoint(shape).
MANIP_API double lowestPoint(const Shape& shape);
// Where an object of `shape` stands: at `pose` in the plane, turned about +z, its bottom
// `elevation` above the table (z = 0).
MANIP_API Eigen::Isometry3d restingPose(const Shape& shape, const PlanarPose& pose,
                                        double elevation);

// Every failure the framework reports is an Error with a message a user can act on.
class MANIP_API Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
  ~Error() override;
};

// A problem in an input file; the message starts with "file:line:column: ", or "file: " when
// the problem is the whole file (line 0).
class MANIP_API ConfigError : public Error {
 public:
  ConfigError(const std::string& file, int line, int column, const std::string& what);
  ~ConfigError() override;
  const std::string& file() const { return file_; }
  int line() const { return line_; }

 private:
  std::string file_;
  int line_;
};

}  // namespace manip

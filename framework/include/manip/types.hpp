// Basic value types shared by every interface: joint vectors, planar poses, shapes, errors.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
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
  std::vector<Eigen::Vector3d> hull_points;  // mesh only, in the shape's frame
  std::string source;                        // mesh file, for messages

  static Shape box(const Eigen::Vector3d& size);
  static Shape cylinder(double radius, double height);
  static Shape sphere(double radius);
};
const char* toString(Shape::Kind kind);
// The farthest any point of `shape` is from its own origin.
MANIP_API double boundingRadius(const Shape& shape);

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

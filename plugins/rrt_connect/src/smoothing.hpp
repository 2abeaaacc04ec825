// Smoothing of a planned path, as the seed thesis does it: waypoints that their neighbours can
// reach by one valid motion are dropped (halving the path until each piece is one motion), then
// random shortcuts, 2N attempts for an N-point path, each replacing a stretch by one valid
// motion of the same validator when that is shorter; then dropping again. With a motion
// constraint each motion is the constraint's steered one, so the result keeps the rule.
#pragma once

#include <random>
#include <vector>

#include "manip/motion_validator.hpp"

namespace manip::rrt {

class PathSmoother {
 public:
  // `nodes` are the path's configurations; edges[k] the executed waypoints from nodes[k] to
  // nodes[k + 1] (the last one nodes[k + 1]). Both are replaced by the smoothed path.
  void smooth(const MotionValidator& validator, std::mt19937& rng, Path& nodes,
              std::vector<Path>& edges);

 private:
  void dropRedundant();
  // Marks the nodes between i and j that the path needs; a valid direct motion from a node is
  // kept in direct_, to become its edge.
  void keepNeeded(size_t i, size_t j);
  // Nodes i+1 .. j-1 go; `motion` becomes the edge from i to j.
  void replace(size_t i, size_t j, const Path& motion);

  // Per call.
  const MotionValidator* validator_ = nullptr;
  Path* nodes_ = nullptr;
  std::vector<Path>* edges_ = nullptr;
  // Scratch kept between calls.
  std::vector<char> keep_;
  std::vector<Path> direct_;  // per node, the direct motion keepNeeded found valid
  Path shortcut_;
};

}  // namespace manip::rrt

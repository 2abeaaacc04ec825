// A search tree stored flat: node coordinates in one contiguous array, parents beside them.
// Memory is kept between queries (clear() keeps capacity), so a warm planner allocates nothing.
// With a motion constraint each node also keeps the waypoints of the motion from its parent
// (listed from the parent), so that the path returned is exactly the one that was checked.
#pragma once

#include <limits>
#include <span>
#include <vector>

#include "manip/types.hpp"

namespace manip::rrt {

class Tree {
 public:
  void reset(int dof, size_t capacity) {
    dof_ = dof;
    coordinates_.clear();
    parents_.clear();
    edge_begin_.clear();
    waypoints_.clear();
    if (coordinates_.capacity() < capacity * dof) coordinates_.reserve(capacity * dof);
    if (parents_.capacity() < capacity) parents_.reserve(capacity);
    if (edge_begin_.capacity() < capacity + 1) edge_begin_.reserve(capacity + 1);
  }

  // Keeps the first `count` nodes (roots come first, so they stay).
  void truncate(int count) {
    if (count >= size()) return;
    waypoints_.resize(edge_begin_[count]);
    edge_end_ = waypoints_.size();
    coordinates_.resize(static_cast<size_t>(count) * dof_);
    parents_.resize(static_cast<size_t>(count));
    edge_begin_.resize(static_cast<size_t>(count));
  }

  // `edge`: the waypoints after the parent up to and including q, when the motion is not the
  // straight line.
  int add(const JointVector& q, int parent, std::span<const JointVector> edge = {}) {
    for (int j = 0; j < dof_; ++j) coordinates_.push_back(q[j]);
    parents_.push_back(parent);
    edge_begin_.push_back(waypoints_.size());
    waypoints_.insert(waypoints_.end(), edge.begin(), edge.end());
    edge_end_ = waypoints_.size();
    return size() - 1;
  }

  int size() const { return static_cast<int>(parents_.size()); }
  int parent(int node) const { return parents_[node]; }
  const JointVector& get(int node, JointVector& q) const {
    q.resize(dof_);
    for (int j = 0; j < dof_; ++j) q[j] = coordinates_[static_cast<size_t>(node) * dof_ + j];
    return q;
  }
  // The waypoints of the motion from the node's parent (empty: the straight line).
  std::span<const JointVector> edge(int node) const {
    return {waypoints_.data() + edge_begin_[node], edgeLength(node)};
  }

  // Nearest node by Euclidean joint distance: a linear scan over contiguous memory, which for
  // the few thousand nodes these problems need beats any tree structure.
  int nearest(const JointVector& q) const {
    int best = -1;
    double best_distance = std::numeric_limits<double>::infinity();
    const double* node = coordinates_.data();
    for (int i = 0; i < size(); ++i, node += dof_) {
      double d = 0.0;
      for (int j = 0; j < dof_; ++j) {
        const double delta = node[j] - q[j];
        d += delta * delta;
      }
      if (d < best_distance) {
        best_distance = d;
        best = i;
      }
    }
    return best;
  }

 private:
  size_t edgeLength(int node) const {
    const size_t end =
        static_cast<size_t>(node) + 1 < edge_begin_.size() ? edge_begin_[node + 1] : edge_end_;
    return end - edge_begin_[node];
  }

  int dof_ = 0;
  std::vector<double> coordinates_;
  std::vector<int> parents_;
  std::vector<size_t> edge_begin_;
  std::vector<JointVector> waypoints_;
  size_t edge_end_ = 0;
};

}  // namespace manip::rrt

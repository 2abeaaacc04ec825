// A search tree stored flat: node coordinates in one contiguous array, parents beside them.
// Memory is kept between queries (clear() keeps capacity), so a warm planner allocates nothing.
#pragma once

#include <limits>
#include <vector>

#include "manip/types.hpp"

namespace manip::rrt {

class Tree {
 public:
  void reset(int dof, size_t capacity) {
    dof_ = dof;
    coordinates_.clear();
    parents_.clear();
    if (coordinates_.capacity() < capacity * dof) coordinates_.reserve(capacity * dof);
    if (parents_.capacity() < capacity) parents_.reserve(capacity);
  }

  // Keeps the first `count` nodes (roots come first, so they stay).
  void truncate(int count) {
    coordinates_.resize(static_cast<size_t>(count) * dof_);
    parents_.resize(static_cast<size_t>(count));
  }

  int add(const JointVector& q, int parent) {
    for (int j = 0; j < dof_; ++j) coordinates_.push_back(q[j]);
    parents_.push_back(parent);
    return size() - 1;
  }

  int size() const { return static_cast<int>(parents_.size()); }
  int parent(int node) const { return parents_[node]; }
  void get(int node, JointVector& q) const {
    q.resize(dof_);
    for (int j = 0; j < dof_; ++j) q[j] = coordinates_[static_cast<size_t>(node) * dof_ + j];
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
  int dof_ = 0;
  std::vector<double> coordinates_;
  std::vector<int> parents_;
};

}  // namespace manip::rrt

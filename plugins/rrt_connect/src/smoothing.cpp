#include "smoothing.hpp"

namespace manip::rrt {
namespace {

// Joint-space length of the motion from `from` through `waypoints`.
double length(const JointVector& from, const Path& waypoints) {
  double total = 0.0;
  for (size_t k = 0; k < waypoints.size(); ++k)
    total += (waypoints[k] - (k == 0 ? from : waypoints[k - 1])).norm();
  return total;
}

}  // namespace

void PathSmoother::smooth(const MotionValidator& validator, std::mt19937& rng, Path& nodes,
                          std::vector<Path>& edges) {
  validator_ = &validator;
  nodes_ = &nodes;
  edges_ = &edges;
  dropRedundant();
  const int attempts = 2 * static_cast<int>(nodes.size());
  for (int attempt = 0; attempt < attempts && nodes.size() > 2; ++attempt) {
    const int last = static_cast<int>(nodes.size()) - 1;
    const int i = std::uniform_int_distribution<int>(0, last - 2)(rng);
    const int j = std::uniform_int_distribution<int>(i + 2, last)(rng);
    double old_length = 0.0;
    for (int k = i; k < j; ++k) old_length += length(nodes[k], edges[k]);
    shortcut_.clear();
    if (validator.checkMotion(nodes[i], nodes[j], &shortcut_) != MotionCheck::valid) continue;
    if (length(nodes[i], shortcut_) >= old_length) continue;
    replace(i, j, shortcut_);
  }
  dropRedundant();
}

void PathSmoother::replace(size_t i, size_t j, const Path& motion) {
  nodes_->erase(nodes_->begin() + i + 1, nodes_->begin() + j);
  edges_->erase(edges_->begin() + i + 1, edges_->begin() + j);
  (*edges_)[i] = motion;
}

void PathSmoother::dropRedundant() {
  Path& path = *nodes_;
  if (path.size() < 3) return;
  keep_.assign(path.size(), 0);
  direct_.resize(path.size());
  keep_.front() = keep_.back() = 1;
  keepNeeded(0, path.size() - 1);
  // Between consecutive kept nodes either nothing was dropped, or keepNeeded found the direct
  // motion valid: it becomes their edge.
  Path nodes{path.front()};
  std::vector<Path> edges;
  size_t previous = 0;
  for (size_t k = 1; k < path.size(); ++k) {
    if (!keep_[k]) continue;
    edges.push_back(std::move(k == previous + 1 ? (*edges_)[previous] : direct_[previous]));
    nodes.push_back(path[k]);
    previous = k;
  }
  path = std::move(nodes);
  *edges_ = std::move(edges);
}

void PathSmoother::keepNeeded(size_t i, size_t j) {
  if (j - i < 2) return;
  direct_[i].clear();
  if (validator_->checkMotion((*nodes_)[i], (*nodes_)[j], &direct_[i]) == MotionCheck::valid)
    return;
  const size_t middle = (i + j) / 2;
  keep_[middle] = 1;
  keepNeeded(i, middle);
  keepNeeded(middle, j);
}

}  // namespace manip::rrt

// Free (unconstrained) joint-space motion for the reference planner: the straight segment when
// it is clear, else RRT-Connect (J. Kuffner, S. LaValle 2000). Every edge is checked for
// collisions at a fixed joint resolution; no smoothing.
#pragma once

#include <chrono>
#include <optional>
#include <random>

#include "manip/arm_model.hpp"
#include "manip/collision_world.hpp"

namespace manip::reference {

using Clock = std::chrono::steady_clock;

// Whether the straight motion a -> b (b included, a not) is clear of `world`, checked at joint
// steps of at most `resolution`.
bool segmentClear(const CollisionWorld& world, const JointVector& a, const JointVector& b,
                  double resolution);

struct FreeMotionOptions {
  double resolution = 0.001;  // rad, between collision checks along an edge
  double step = 0.1;          // rad, the longest edge one extension adds
  int max_iterations = 20000;
};

// What a search that failed explored: the configurations each of its trees reached. A
// configuration joined to one side by a clear straight segment is, as far as the search could
// tell, as cut off from the other side.
struct Explored {
  Path start_side, goal_side;
};

// A clear path start -> goal (both included), or nullopt when none was found within the
// iterations or before `deadline` (then `explored`, if given, says what was reached). Draws its
// samples from `rng`.
std::optional<Path> planFreeMotion(const ArmModel& arm, const CollisionWorld& world,
                                   const JointVector& start, const JointVector& goal,
                                   const FreeMotionOptions& options, std::mt19937& rng,
                                   Clock::time_point deadline, Explored* explored = nullptr);

// Whether `q` is joined by a clear straight segment to one of the `tries` configurations of
// `reached` nearest it.
bool joinsAny(const CollisionWorld& world, const JointVector& q, const Path& reached, int tries,
              double resolution);

}  // namespace manip::reference

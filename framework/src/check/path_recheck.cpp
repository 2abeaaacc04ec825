#include "manip/check/path_recheck.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iomanip>
#include <memory>
#include <sstream>

namespace manip::check {

std::optional<std::string> recheckPushRule(const ArmModel& arm, const Path& path,
                                           const PushRule& rule) {
  const PushReport report = checkPushRule(path, toolPoseOf(arm), rule);
  if (report.ok()) return std::nullopt;
  std::ostringstream what;
  what << "c-bracket rule broken: " << report.violation->describe() << std::fixed
       << std::setprecision(1) << " (worst " << report.worst_deviation * 180 / M_PI << " deg over "
       << report.chords << " chords)";
  return what.str();
}

std::optional<std::string> recheckPath(const ArmModel& arm, const CollisionWorld& world,
                                       const Path& path, double resolution,
                                       const std::optional<PushRule>& rule) {
  auto fail = [](const std::string& what, size_t segment, double t) {
    std::ostringstream out;
    out << what << " on segment " << segment << " at t = " << t;
    return std::optional<std::string>(out.str());
  };
  if (path.empty()) return std::string("empty path");
  for (size_t s = 0; s + 1 < path.size(); ++s) {
    const JointVector& a = path[s];
    const JointVector& b = path[s + 1];
    const int steps =
        std::max(1, static_cast<int>(std::ceil((b - a).cwiseAbs().maxCoeff() / resolution)));
    for (int k = 0; k <= steps; ++k) {
      const double t = static_cast<double>(k) / steps;
      const JointVector q = a + (b - a) * t;
      for (int j = 0; j < arm.dof(); ++j)
        if (q[j] < arm.joints()[j].lower - 1e-12 || q[j] > arm.joints()[j].upper + 1e-12)
          return fail("joint limit", s, t);
      if (world.inCollision(q))
        return fail("collision (" + world.explain(q)->describe() + ")", s, t);
    }
  }
  // The carrying rule is one continuous motion: judged over the whole path, not per segment.
  if (rule) return recheckPushRule(arm, path, *rule);
  return std::nullopt;
}

std::vector<std::string> recheckResult(const ArmModel& arm, const CollisionWorld& empty,
                                       const Scene& table, const Request& request,
                                       const GraspResult& result, double resolution,
                                       const std::optional<PushRule>& rule) {
  const std::unique_ptr<CollisionWorld> world = empty.clone();
  for (const SceneObject& object : table.objects) world->addObject(object.spec);
  std::vector<std::string> problems;
  const JointVector* previous_end = nullptr;  // where the phase before left the arm
  for (const Phase& phase : result.phases) {
    const std::string& object = phase.object.empty() ? request.object : phase.object;
    const std::string name = toString(phase.kind);
    if (phase.path.empty()) {
      problems.push_back(object + " " + name + ": the phase has no waypoints");
      continue;
    }
    // The arm runs the phases one after another: a gap between them would be a jump.
    if (previous_end && (phase.path.front() - *previous_end).cwiseAbs().maxCoeff() > 1e-9) {
      char gap[96];
      std::snprintf(gap, sizeof gap, ": starts %.6f rad from where the phase before ended",
                    (phase.path.front() - *previous_end).cwiseAbs().maxCoeff());
      problems.push_back(object + " " + name + gap);
    }
    previous_end = &phase.path.back();
    if (phase.kind == PhaseKind::sweep)
      for (const SceneObject& swept : table.objects)
        if (swept.movable)
          world->setObjectMode(swept.spec.name, ObjectMode::ignored, phase.path.front());
    const bool carries = phase.kind == PhaseKind::deliver;
    if (carries && !table.find(object)) {
      problems.push_back(object + " " + name + ": the table has no object '" + object + "'");
      continue;
    }
    if (carries) world->setObjectMode(object, ObjectMode::attached, phase.path.front());
    if (const auto problem =
            recheckPath(arm, *world, phase.path, resolution, carries ? rule : std::nullopt))
      problems.push_back(object + " " + name + ": " + *problem);
    // Released where it was carried to: the next phases see it there.
    if (carries) world->setObjectMode(object, ObjectMode::obstacle, phase.path.back());
  }
  return problems;
}

}  // namespace manip::check

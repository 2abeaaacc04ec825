// The JSON the `manip` tool writes: the result of `plan` and `run` (spec/formats.md) and the
// replay that `--record` saves for the viewer (apps/viewer/): the arm's collision bodies in
// the plane, then frames of link poses and object poses over time.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <unordered_set>

#include "manip/grasper.hpp"

namespace manip {

nlohmann::json resultJson(const ArmModel& arm, const GraspResult& result, bool executed);

// The JSON text of `json`: invalid UTF-8 in a string (a name from a source that was not
// checked) becomes U+FFFD instead of an exception after the work is done.
std::string jsonText(const nlohmann::json& json, int indent = -1);

// Throws Error unless `file` can be written, before anything is moved: creates it (empty) now.
void requireWritable(const std::string& file);

class Replay {
 public:
  Replay(const ArmModel& arm, const Scene& scene);
  // Objects that appear later (a piece put down) are described once, when first added.
  void addObjects(const Scene& scene);
  void addFrame(double time, const JointVector& q, const std::vector<ObjectState>& objects);
  // An event at the time of the last frame: a message, and the tool paths of a result.
  void addResult(const GraspResult& result);
  void addMessage(const std::string& message);
  // A tic-tac-toe board to draw: 3 x 3 squares of `pitch` metres, centred and turned.
  void setBoard(const Eigen::Vector2d& centre, double pitch, double angle);
  void write(const std::string& file) const;  // throws Error when it cannot
  const nlohmann::json& json() const { return json_; }

 private:
  double lastTime() const;

  const ArmModel& arm_;
  nlohmann::json json_;
  std::unordered_set<std::string> object_names_;  // those in json_["objects"]
};

}  // namespace manip

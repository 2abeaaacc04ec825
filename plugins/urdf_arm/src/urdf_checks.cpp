#include "urdf_checks.hpp"

#include <tinyxml.h>
#include <cmath>
#include <cstdlib>
#include <map>
#include <set>
#include <sstream>
#include <unordered_map>
#include <vector>

#include "manip/types.hpp"

namespace manip::urdf_arm {
namespace {

// The numeric attributes of the elements urdfdom reads inside <link> and <joint>.
const std::map<std::string, std::set<std::string>> kNumeric = {
    {"origin", {"xyz", "rpy"}},
    {"axis", {"xyz"}},
    {"limit", {"lower", "upper", "effort", "velocity"}},
    {"safety_controller", {"soft_lower_limit", "soft_upper_limit", "k_position", "k_velocity"}},
    {"dynamics", {"damping", "friction"}},
    {"calibration", {"rising", "falling", "reference_position"}},
    {"mimic", {"multiplier", "offset"}},
    {"box", {"size"}},
    {"cylinder", {"radius", "length"}},
    {"capsule", {"radius", "length"}},
    {"sphere", {"radius"}},
    {"mesh", {"scale"}},
    {"mass", {"value"}},
    {"inertia", {"ixx", "ixy", "ixz", "iyy", "iyz", "izz"}},
};

struct JointEdge {
  std::string name, parent, child;
  int line;
};

class Checker {
 public:
  explicit Checker(const std::string& path) : path_(path) {}

  [[noreturn]] void fail(const TiXmlElement& at, const std::string& what) const {
    throw Error(path_ + ":" + std::to_string(at.Row()) + ": " + what);
  }

  std::string nameOf(const TiXmlElement& element) const {
    const char* name = element.Attribute("name");
    if (!name || !*name) fail(element, "<" + std::string(element.Value()) + "> without a name");
    return name;
  }

  // Every number below `element` (a <link> or <joint>) is finite; `owner` names it.
  void checkNumbers(const TiXmlElement& element, const std::string& owner) const {
    const auto numeric = kNumeric.find(element.Value());
    if (numeric != kNumeric.end()) {
      for (const std::string& attribute : numeric->second)
        if (const char* text = element.Attribute(attribute.c_str()))
          numbers(element, owner, attribute, text);
    }
    for (const TiXmlElement* child = element.FirstChildElement(); child;
         child = child->NextSiblingElement())
      checkNumbers(*child, owner);
  }

  // The numbers of one attribute; throws unless each is a finite number.
  std::vector<double> numbers(const TiXmlElement& element, const std::string& owner,
                              const std::string& attribute, const std::string& text) const {
    std::vector<double> values;
    std::istringstream tokens(text);
    for (std::string token; tokens >> token;) {
      char* end = nullptr;
      const double value = std::strtod(token.c_str(), &end);
      const std::string what = owner + ": <" + element.Value() + "> " + attribute + " '" + text;
      if (end == token.c_str() || *end != '\0') fail(element, what + "' is not a list of numbers");
      if (!std::isfinite(value)) fail(element, what + "' has a number that is not finite");
      values.push_back(value);
    }
    return values;
  }

  // The link named by <parent link> or <child link> of a joint.
  std::string endOf(const TiXmlElement& joint, const std::string& owner, const char* tag) const {
    const TiXmlElement* end = joint.FirstChildElement(tag);
    const char* link = end ? end->Attribute("link") : nullptr;
    if (!link || !*link) fail(joint, owner + " has no <" + tag + " link=\"...\">");
    if (!links_.contains(link))
      fail(*end, owner + ": " + tag + " link '" + link + "' is not defined");
    return link;
  }

  void check(const TiXmlElement& robot) {
    for (const TiXmlElement* link = robot.FirstChildElement("link"); link;
         link = link->NextSiblingElement("link")) {
      const std::string name = nameOf(*link);
      if (!links_.emplace(name, link->Row()).second)
        fail(*link, "link '" + name + "' is defined twice (first at line " +
                        std::to_string(links_[name]) + ")");
      checkNumbers(*link, "link '" + name + "'");
    }
    std::map<std::string, int> joint_lines;
    for (const TiXmlElement* joint = robot.FirstChildElement("joint"); joint;
         joint = joint->NextSiblingElement("joint")) {
      const std::string name = nameOf(*joint);
      const std::string owner = "joint '" + name + "'";
      if (!joint_lines.emplace(name, joint->Row()).second)
        fail(*joint,
             owner + " is defined twice (first at line " + std::to_string(joint_lines[name]) + ")");
      checkNumbers(*joint, owner);
      checkAxis(*joint, owner);
      joints_.push_back(
          {name, endOf(*joint, owner, "parent"), endOf(*joint, owner, "child"), joint->Row()});
    }
    checkLoops();
    std::map<std::string, const JointEdge*> parent_joint;
    for (const JointEdge& joint : joints_) {
      const auto [first, fresh] = parent_joint.emplace(joint.child, &joint);
      if (!fresh)
        throw Error(path_ + ":" + std::to_string(joint.line) + ": joint '" + joint.name +
                    "': link '" + joint.child + "' already has the parent joint '" +
                    first->second->name + "' (line " + std::to_string(first->second->line) +
                    "); a link has one parent");
    }
  }

  // A moving joint turns about (or slides along) its axis: a zero one has no direction.
  void checkAxis(const TiXmlElement& joint, const std::string& owner) const {
    const char* type = joint.Attribute("type");
    const TiXmlElement* axis = joint.FirstChildElement("axis");
    if (!axis || !axis->Attribute("xyz") || (type && std::string(type) == "fixed")) return;
    double length = 0;
    for (const double v : numbers(*axis, owner, "xyz", axis->Attribute("xyz"))) length += v * v;
    if (std::sqrt(length) < 1e-9) fail(*axis, owner + " has a zero-length axis");
  }

  // Depth-first over parent -> child joints, without recursion (a hostile file may chain
  // thousands of links): reaching a link still open on the walk closes a loop.
  void checkLoops() const {
    std::unordered_map<std::string, std::vector<const JointEdge*>> children;
    for (const JointEdge& joint : joints_) children[joint.parent].push_back(&joint);
    enum class Mark { unseen, open, done };
    std::unordered_map<std::string, Mark> marks;
    for (const auto& [start, line] : links_) {
      if (marks[start] != Mark::unseen) continue;
      marks[start] = Mark::open;
      std::vector<std::pair<std::string, size_t>> walk = {{start, 0}};  // link, next child
      while (!walk.empty()) {
        const std::string link = walk.back().first;
        const std::vector<const JointEdge*>& below = children[link];
        if (walk.back().second == below.size()) {
          marks[link] = Mark::done;
          walk.pop_back();
          continue;
        }
        const JointEdge& joint = *below[walk.back().second++];
        Mark& mark = marks[joint.child];
        if (mark == Mark::open) loop(walk, joint);
        if (mark == Mark::unseen) {
          mark = Mark::open;
          walk.emplace_back(joint.child, 0);
        }
      }
    }
  }

  [[noreturn]] void loop(const std::vector<std::pair<std::string, size_t>>& walk,
                         const JointEdge& joint) const {
    std::string cycle;
    bool in_cycle = false;
    for (const auto& [link, next] : walk) {
      in_cycle = in_cycle || link == joint.child;
      if (in_cycle) cycle += link + " -> ";
    }
    throw Error(path_ + ":" + std::to_string(joint.line) + ": joint '" + joint.name +
                "' makes a loop: link '" + joint.child + "' is its own ancestor (" + cycle +
                joint.child + ")");
  }

 private:
  std::string path_;
  std::map<std::string, int> links_;  // name -> line
  std::vector<JointEdge> joints_;
};

}  // namespace

void checkUrdfXml(const TiXmlElement& robot, const std::string& path) {
  Checker(path).check(robot);
}

}  // namespace manip::urdf_arm

// Checks of a URDF's XML made before urdfdom builds its model: urdfdom accepts a joint whose
// parent is its own child (and anything that loops back up the tree) and links a model in
// which every walk up from a link runs forever; it rejects non-finite numbers and missing
// links without saying where. Here each such fault is an error at its file:line.
#pragma once

#include <string>

class TiXmlElement;

namespace manip::urdf_arm {

// Throws manip::Error "file:line: ..." for: a <link> or <joint> without a name or defined
// twice, a joint without <parent link> or <child link> or naming a link that does not exist,
// a loop (a link that is its own ancestor), a link that is the child of two joints, a number
// that is not finite (or not a number) in a numeric attribute, and a zero axis on a moving
// joint.
void checkUrdfXml(const TiXmlElement& robot, const std::string& path);

}  // namespace manip::urdf_arm

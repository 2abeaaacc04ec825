// Seeded random serial arms of revolute joints for the spatial IK tests: every joint gets a
// random unit axis and a random offset and turn from the link before, so no two axes need be
// parallel or meet, and nothing about the arm is known to the solver but its URDF.
#pragma once

#include <cmath>
#include <random>
#include <sstream>
#include <string>

namespace manip::test {

struct RandomArmSpec {
  int joints = 6;
  unsigned seed = 1;
};

// A URDF with links base, l1 ... lN and the tool frame `tool` fixed to the last link.
inline std::string randomSerialArmUrdf(const RandomArmSpec& spec) {
  std::mt19937 rng(spec.seed);
  std::uniform_real_distribution<double> offset(-0.2, 0.2), turn(-M_PI, M_PI), unit(-1.0, 1.0);
  // Limits of at least +-2 rad, up to a full turn either way.
  std::uniform_real_distribution<double> limit(2.0, M_PI);
  auto xyz = [&](double a, double b, double c) {
    std::ostringstream s;
    s.precision(17);
    s << a << ' ' << b << ' ' << c;
    return s.str();
  };
  std::ostringstream urdf;
  urdf << "<?xml version=\"1.0\"?>\n<robot name=\"random" << spec.seed << "\">\n"
       << "  <link name=\"base\"/>\n";
  std::string parent = "base";
  for (int j = 1; j <= spec.joints; ++j) {
    double ax = 0.0, ay = 0.0, az = 0.0;
    while (std::sqrt(ax * ax + ay * ay + az * az) < 0.2)
      ax = unit(rng), ay = unit(rng), az = unit(rng);
    const std::string child = "l" + std::to_string(j);
    const double lower = -limit(rng), upper = limit(rng);
    urdf << "  <joint name=\"j" << j << "\" type=\"revolute\"><parent link=\"" << parent
         << "\"/><child link=\"" << child << "\"/>\n"
         << "    <origin xyz=\"" << xyz(offset(rng), offset(rng), offset(rng) + 0.1) << "\" rpy=\""
         << xyz(turn(rng), turn(rng), turn(rng)) << "\"/>\n"
         << "    <axis xyz=\"" << xyz(ax, ay, az) << "\"/>\n"
         << "    <limit lower=\"" << lower << "\" upper=\"" << upper
         << "\" effort=\"1\" velocity=\"1\"/></joint>\n"
         << "  <link name=\"" << child << "\"/>\n";
    parent = child;
  }
  urdf << "  <joint name=\"tool_mount\" type=\"fixed\"><parent link=\"" << parent
       << "\"/><child link=\"tool\"/>\n"
       << "    <origin xyz=\"" << xyz(offset(rng), offset(rng), 0.1) << "\" rpy=\""
       << xyz(turn(rng), turn(rng), turn(rng)) << "\"/></joint>\n"
       << "  <link name=\"tool\"/>\n</robot>\n";
  return urdf.str();
}

}  // namespace manip::test

#include "lib/control/filmstrip.h"

#include <cmath>
#include <cstdio>
#include <vector>

namespace control {

FilmstripRecorder::FilmstripRecorder(const robot::RobotModel& model, const FilmstripOptions& options)
    : model_(model), options_(options) {}

void FilmstripRecorder::control_step(const robot::Observation& obs, const robot::Angles&,
                                     const robot::Simulation& sim) {
  // The frames fall on control steps: a step within a thousandth of a frame's spacing.
  const double k = (obs.time - options_.from) / options_.every;
  const double frame = std::round(k);
  if (k < -1e-6 || k > options_.frames - 1 + 1e-6 || std::abs(k - frame) > 1e-3) return;
  const std::vector<robot::LinkPose> links = sim.link_poses();
  const double shift = frame * options_.gap + sim.body_pose().position[0];  // the walk goes toward -x: -x drawn right
  char line[96];
  // Right legs first (colour 2), then the left legs and the body over them.
  for (int pass = 2; pass >= 1; --pass)
  for (auto link = links.rbegin(); link != links.rend(); ++link) {
    const std::string& name = link->name;
    const int colour = name.rfind("FR", 0) == 0 || name.rfind("RR", 0) == 0 ? 2 : 1;
    if (colour != pass) continue;
    const std::string kind = name == "body" ? name : name.substr(3);
    const robot::Size3& size = kind == "body"    ? model_.body
                               : kind == "thigh" ? model_.thigh
                               : kind == "shin"  ? model_.shin
                                                 : model_.paw;
    const std::array<double, 9>& r = link->pose.rotation;  // row-major, body to world
    const std::array<double, 3>& c = link->pose.position;
    const double a = size.x / 2, b = size.y / 2;
    for (int corner = 0; corner <= 4; ++corner) {
      const double sx = corner == 1 || corner == 2 ? 1 : -1, sy = corner >= 2 && corner <= 3 ? 1 : -1;
      const double px = c[0] + sx * a * r[0] + sy * b * r[1];
      const double py = c[1] + sx * a * r[3] + sy * b * r[4];
      std::snprintf(line, sizeof line, "%.5f\t%.5f\t%d\n", shift - px, py, colour);
      text_ += line;
    }
    text_ += "\n";
  }
}

}  // namespace control

#include "lib/control/floor_tsv.h"

#include <cstdio>

#include "lib/robot/robot_model.h"

namespace control {

std::string floor_tsv(const std::vector<robot::FloorBox>& boxes) {
  std::string text = "x_m\ty_m\tz_m\tsize_x_m\tsize_y_m\tsize_z_m\tangle_deg\n";
  char row[160];
  // 10 µm and 1e-4 deg: finer than the viewer's 2 mm pixels.
  for (const robot::FloorBox& b : boxes) {
    std::snprintf(row, sizeof row, "%.5f\t%.5f\t%.5f\t%.5f\t%.5f\t%.5f\t%.4f\n", b.x, b.y, b.z, b.size_x, b.size_y,
                  b.size_z, robot::deg(b.angle));
    text += row;
  }
  return text;
}

}  // namespace control

#pragma once
// The static floor boxes of a walk as TSV, for the walk viewer
// (ode-runner --record-floor, samples/viewer/make-viewer.sh --floor).
// Header line, then one row per box of robot::floor_boxes, in its order:
//   x_m y_m z_m               centre (world: y up, head toward -x, left +z)
//   size_x_m size_y_m size_z_m  edge lengths along the box's own axes
//   angle_deg                 rotation about world +z (the ramp's slopes)
#include <string>
#include <vector>

#include "lib/robot/terrain.h"

namespace control {

std::string floor_tsv(const std::vector<robot::FloorBox>& boxes);

}  // namespace control

// The floor: the plane and the terrain's boxes (terrain.h), and the robot's
// own broad phase against them.
#include "lib/robot/simulation.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "lib/robot/simulation_ode.h"

namespace robot {

void Simulation::build_floor() {
  Ode& o = *ode_;
  dCreatePlane(o.floor_space, 0, 1, 0, 0);
  for (const FloorBox& b : floor_boxes(options_.terrain)) {
    dGeomID g = dCreateBox(o.floor_space, b.size_x, b.size_y, b.size_z);
    dGeomSetPosition(g, b.x, b.y, b.z);
    if (b.angle != 0) {
      dMatrix3 R;
      dRFromAxisAndAngle(R, 0, 0, 1, b.angle);
      dGeomSetRotation(g, R);
    }
  }
}

void Simulation::index_floor() {
  Ode& o = *ode_;
  const int n = dSpaceGetNumGeoms(o.floor_space);
  for (int i = 0; i < n; ++i) {
    Ode::FloorGeom f{dSpaceGetGeom(o.floor_space, i), i, {}};
    dGeomGetAABB(f.geom, f.aabb);
    if (std::isfinite(f.aabb[0]) && std::isfinite(f.aabb[1])) {
      o.floor_by_x.push_back(f);
      o.widest_x = std::max(o.widest_x, f.aabb[1] - f.aabb[0]);
    } else {
      o.unbounded.push_back(f);
    }
  }
  std::sort(o.floor_by_x.begin(), o.floor_by_x.end(),
            [](const Ode::FloorGeom& a, const Ode::FloorGeom& b) { return a.aabb[0] < b.aabb[0]; });
}

// ODE's hash space tests a geom against every geom in it (its collide2 is a
// linear scan): 13 x 1000 box tests a step, 28% of a rough-floor walk. This
// finds the few floor geoms under the robot by their x range instead, and
// calls collide_pair for the same pairs in the same order as
// dSpaceCollide2(robot space, floor space): robot geoms in their list
// order, floor geoms in theirs, where the bounding boxes overlap.
void Simulation::collide_floor() {
  Ode& o = *ode_;
  const int robot_geoms = dSpaceGetNumGeoms(o.robot_space);
  std::array<std::array<dReal, 6>, 1 + 3 * kLegs> boxes;
  dReal lo_x = dInfinity, hi_x = -dInfinity;
  for (int i = 0; i < robot_geoms; ++i) {
    dGeomGetAABB(dSpaceGetGeom(o.robot_space, i), boxes[i].data());
    lo_x = std::min(lo_x, boxes[i][0]);
    hi_x = std::max(hi_x, boxes[i][1]);
  }
  std::vector<const Ode::FloorGeom*>& near = o.near;
  near.clear();
  for (const Ode::FloorGeom& f : o.unbounded) near.push_back(&f);
  const auto first = std::lower_bound(o.floor_by_x.begin(), o.floor_by_x.end(), lo_x - o.widest_x,
                                      [](const Ode::FloorGeom& f, dReal x) { return f.aabb[0] < x; });
  for (auto f = first; f != o.floor_by_x.end() && f->aabb[0] <= hi_x; ++f)
    if (f->aabb[1] >= lo_x) near.push_back(&*f);
  std::sort(near.begin(), near.end(), [](const Ode::FloorGeom* a, const Ode::FloorGeom* b) { return a->order < b->order; });
  for (int i = 0; i < robot_geoms; ++i) {
    const dReal* a = boxes[i].data();
    for (const Ode::FloorGeom* f : near) {
      const dReal* b = f->aabb;
      if (a[0] > b[1] || a[1] < b[0] || a[2] > b[3] || a[3] < b[2] || a[4] > b[5] || a[5] < b[4]) continue;
      collide_pair(dSpaceGetGeom(o.robot_space, i), f->geom);
    }
  }
}

}  // namespace robot

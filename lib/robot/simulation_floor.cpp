// The floor: the plane and the rough floor's seeded boxes, and the robot's
// own broad phase against them.
#include "lib/robot/simulation.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

#include "lib/robot/simulation_ode.h"

namespace robot {

void Simulation::build_floor() {
  Ode& o = *ode_;
  dCreatePlane(o.floor_space, 0, 1, 0, 0);
  const RoughFloor& r = options_.rough;
  if (r.max_height <= 0) return;
  if (r.boxes < 0 || !(r.min_footprint > 0) || r.max_footprint < r.min_footprint || !(r.x_max > r.x_min) ||
      !(r.z_half_width > 0))
    throw std::invalid_argument("bad rough floor parameters");
  // Own mapping from the 64-bit engine, so a seed gives the same floor with
  // any standard library.
  std::mt19937_64 rng(r.seed);
  auto uniform = [&](double lo, double hi) { return lo + (hi - lo) * ((rng() >> 11) * 0x1.0p-53); };
  int placed = 0;
  for (long tries = 0; placed < r.boxes && tries < 100L * r.boxes + 1000; ++tries) {
    const double sx = uniform(r.min_footprint, r.max_footprint), sz = uniform(r.min_footprint, r.max_footprint);
    const double height = uniform(0.2 * r.max_height, r.max_height);
    const double x = uniform(r.x_min, r.x_max), z = uniform(-r.z_half_width, r.z_half_width);
    // Keep the start area flat: no part of the box within flat_radius.
    const double dx = std::max(0.0, std::abs(x) - sx / 2), dz = std::max(0.0, std::abs(z) - sz / 2);
    if (std::hypot(dx, dz) < r.flat_radius) continue;
    dGeomID g = dCreateBox(o.floor_space, sx, height, sz);
    dGeomSetPosition(g, x, height / 2, z);
    ++placed;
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

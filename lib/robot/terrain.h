#pragma once
// What the robot walks on besides the floor plane, as plain data, and the
// static boxes it is made of (floor_boxes): the simulation builds its floor
// geoms from that list, the viewer draws it (ode-runner --record-floor) and
// the tests check its geometry without ODE.
//
// Distances along the path are "ahead": toward -x (the robot walks toward -x,
// KNOWN-GOOD §2), from the body centre's start position at x = 0. The front
// paws start about 0.17 m ahead of it.
#include <cstdint>
#include <optional>
#include <vector>

namespace robot {

// A scatter of static boxes on the floor (KNOWN-GOOD §8): footprints uniform
// in [min_footprint, max_footprint], heights uniform in [0.2 H, H], centres
// uniform over the strip, none within flat_radius of the start position.
struct RoughFloor {
  double max_height = 0;  // H, m; 0 = flat floor
  int boxes = 1000;
  double min_footprint = 0.10, max_footprint = 0.30;  // m
  double x_min = -25.5, x_max = 1.0;                  // m, along the path (toward -x)
  double z_half_width = 1.5;                          // m
  double flat_radius = 0.6;                           // m, around the start
  std::uint64_t seed = 1;
};

// A flight up and then down: `steps` risers of `rise` up, a top tread, and
// `steps` risers down, every tread `tread` long, the first riser `start`
// ahead. Defaults (issue 23): 3 up and 3 down with 25 cm treads 0.5 m ahead
// end 1.75 m ahead; a 60 s walk at the teacher's 7.4 cm/s covers 4.4 m.
struct Stairs {
  double rise = 0;       // m per step; 0 = no stairs
  int steps = 3;         // up, and as many down
  double tread = 0.25;   // m
  double start = 0.5;    // m ahead
  double width = 3.0;    // m across the path, centred on it
  bool operator==(const Stairs& o) const {
    return rise == o.rise && steps == o.steps && tread == o.tread && start == o.start && width == o.width;
  }
};

// A ramp up at `angle`, a level top, and a ramp down at the same angle, each
// ramp `run` long over the floor, the first `start` ahead. The 0.75 m runs
// match the stairs' three treads: 6.6 cm high at 5 degrees, 13.2 cm at 10.
struct Ramp {
  double angle_deg = 0;  // deg; 0 = no ramp
  double run = 0.75;     // m, horizontal length of each slope
  double top = 0.25;     // m, the level top
  double start = 0.5;    // m ahead
  double width = 3.0;    // m
  double thickness = 0.2;  // m, the slope boxes' (their undersides are below the floor)
  bool operator==(const Ramp& o) const {
    return angle_deg == o.angle_deg && run == o.run && top == o.top && start == o.start && width == o.width &&
           thickness == o.thickness;
  }
};

struct Terrain {
  RoughFloor rough;
  Stairs stairs;
  Ramp ramp;
};

// One static box: centre (m, world), edge lengths along its own axes (x, y,
// z before rotation) and a rotation about world +z.
struct FloorBox {
  double x, y, z;
  double size_x, size_y, size_z;
  double angle = 0;  // rad, about +z: the up slope is turned by -angle (it rises toward -x)
};

// Every box of the terrain: the rough floor's (drawn from its seed; own
// mapping from the 64-bit engine, so a seed gives the same floor with any
// standard library), then the stairs' (one per tread, bottom on the floor),
// then the ramp's (up slope, top, down slope). Throws std::invalid_argument
// for impossible parameters.
std::vector<FloorBox> floor_boxes(const Terrain& terrain);

// How far ahead the stairs or the ramp end (the last riser, or the foot of
// the down slope); nullopt when there are neither. With both, the farther.
std::optional<double> flight_end(const Terrain& terrain);

// Height of the terrain's surface (stairs and ramp, not the rough floor) at
// `ahead` m along the path, m above the floor.
double surface_height(const Terrain& terrain, double ahead);

}  // namespace robot

#include "lib/robot/terrain.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

namespace robot {
namespace {

constexpr double kPi = 3.14159265358979323846;

void rough_boxes(const RoughFloor& r, std::vector<FloorBox>& boxes) {
  if (r.max_height <= 0) return;
  if (r.boxes < 0 || !(r.min_footprint > 0) || r.max_footprint < r.min_footprint || !(r.x_max > r.x_min) ||
      !(r.z_half_width > 0))
    throw std::invalid_argument("bad rough floor parameters");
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
    boxes.push_back({x, height / 2, z, sx, height, sz, 0});
    ++placed;
  }
}

void check_common(double start, double width, const char* what) {
  if (!(start >= 0) || !std::isfinite(start) || !(width > 0) || !std::isfinite(width))
    throw std::invalid_argument(std::string(what) + ": the start must not be negative and the width must be positive");
}

// The tread heights, in steps of `rise`, from the first riser on: 1, 2, ...,
// steps, ..., 2, 1.
int stair_level(const Stairs& s, int tread) { return tread < s.steps ? tread + 1 : 2 * s.steps - 1 - tread; }

void stair_boxes(const Stairs& s, std::vector<FloorBox>& boxes) {
  if (s.rise == 0) return;
  check_common(s.start, s.width, "stairs");
  if (!(s.rise > 0) || !std::isfinite(s.rise) || s.steps < 1 || s.steps > 100 || !(s.tread > 0) ||
      !std::isfinite(s.tread))
    throw std::invalid_argument("stairs: the rise and tread must be positive and the steps in 1..100");
  for (int t = 0; t < 2 * s.steps - 1; ++t) {
    const double height = stair_level(s, t) * s.rise;
    const double ahead = s.start + (t + 0.5) * s.tread;
    boxes.push_back({-ahead, height / 2, 0, s.tread, height, s.width, 0});
  }
}

void ramp_boxes(const Ramp& r, std::vector<FloorBox>& boxes) {
  if (r.angle_deg == 0) return;
  check_common(r.start, r.width, "ramp");
  if (!(r.angle_deg > 0 && r.angle_deg < 45) || !(r.run > 0) || !std::isfinite(r.run) || !(r.top >= 0) ||
      !std::isfinite(r.top) || !(r.thickness > 0))
    throw std::invalid_argument("ramp: the angle must be in (0, 45) deg, the runs and thickness positive");
  const double a = r.angle_deg * kPi / 180, height = r.run * std::tan(a), length = r.run / std::cos(a);
  // A slope box's top face runs from the floor to the top's edge; its centre
  // lies half its thickness below the face's middle, along the face's normal.
  auto slope = [&](double foot_ahead, double top_ahead, double turn) {
    const double mid_ahead = (foot_ahead + top_ahead) / 2, mid_y = height / 2;
    const double nx = -std::sin(turn), ny = std::cos(turn);  // the face's normal, world (x, y)
    boxes.push_back({-mid_ahead - r.thickness / 2 * nx, mid_y - r.thickness / 2 * ny, 0, length, r.thickness,
                     r.width, turn});
  };
  const double up_top = r.start + r.run, down_top = up_top + r.top;
  slope(r.start, up_top, -a);
  if (r.top > 0) boxes.push_back({-(up_top + r.top / 2), height / 2, 0, r.top, height, r.width, 0});
  slope(down_top + r.run, down_top, a);
}

}  // namespace

std::vector<FloorBox> floor_boxes(const Terrain& terrain) {
  std::vector<FloorBox> boxes;
  rough_boxes(terrain.rough, boxes);
  stair_boxes(terrain.stairs, boxes);
  ramp_boxes(terrain.ramp, boxes);
  return boxes;
}

std::optional<double> flight_end(const Terrain& terrain) {
  std::optional<double> end;
  const Stairs& s = terrain.stairs;
  if (s.rise != 0) end = s.start + (2 * s.steps - 1) * s.tread;
  const Ramp& r = terrain.ramp;
  if (r.angle_deg != 0) end = std::max(end.value_or(0), r.start + 2 * r.run + r.top);
  return end;
}

double surface_height(const Terrain& terrain, double ahead) {
  double h = 0;
  const Stairs& s = terrain.stairs;
  if (s.rise != 0 && ahead >= s.start) {
    const int t = static_cast<int>(std::floor((ahead - s.start) / s.tread));
    if (t < 2 * s.steps - 1) h = std::max(h, stair_level(s, t) * s.rise);
  }
  const Ramp& r = terrain.ramp;
  if (r.angle_deg != 0) {
    const double slope = std::tan(r.angle_deg * kPi / 180), top = r.start + r.run, down = top + r.top;
    if (ahead >= r.start && ahead < top) h = std::max(h, (ahead - r.start) * slope);
    else if (ahead >= top && ahead < down) h = std::max(h, r.run * slope);
    else if (ahead >= down && ahead < down + r.run) h = std::max(h, (down + r.run - ahead) * slope);
  }
  return h;
}

}  // namespace robot

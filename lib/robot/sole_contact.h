#pragma once
// A paw standing flat on the floor as one contact at the centre of its sole
// that carries the same wrench as the sole's corners: the normal force,
// Coulomb friction on it, and the torques a flat sole can take before it
// tips (centre of pressure inside the sole: |torque| <= half-width x normal
// force about each sole axis) or spins. ODE solves this as 6 constraint rows
// where the corners cost 12 (4 points x normal and two friction rows), and
// the rows it adds are the solver's cost (docs/physics.md).
// Pure geometry: the simulation turns the result into an ODE contact with
// rolling friction.
#include <optional>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>  // cross

namespace robot {

struct ContactPoint {
  Eigen::Vector3d position;  // m, world
  Eigen::Vector3d normal;    // unit, pointing into the paw
  double depth = 0;          // m, penetration
};

struct SoleWrench {
  Eigen::Vector3d centre;  // m, world: the mean of the merged points
  Eigen::Vector3d normal;  // unit, the mean of their normals
  Eigen::Vector3d axis1;   // unit, the paw's x axis in the contact plane; axis2 = normal x axis1
  double depth = 0;        // m, the mean of their depths
  // Tipping bounds, m (torque per newton of normal force): about axis1 the
  // sole reaches across axis2 by half_width2 either way, and vice versa.
  double half_width1 = 0, half_width2 = 0;
  double mean_radius = 0;    // m, the points' mean distance from the centre (spin)
  std::vector<int> merged;   // indices into the points, in order; the others stay points
};

// The flat patch among one paw's contact points (from any floor geoms): the
// points whose normals lie within 18 degrees of the normal most of them
// share (of equals, the deepest point's). Returns
// nothing when fewer than 3 points qualify or when they span less than 5 mm
// either way around their centre: then the paw stands on an edge or a corner,
// which its points describe as they are (a rolling row with no width would
// be an empty row in the solver).
std::optional<SoleWrench> sole_wrench(const std::vector<ContactPoint>& points, const Eigen::Vector3d& paw_x);

}  // namespace robot

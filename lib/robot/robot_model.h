#pragma once
// Plain-data description of the quadruped: what the paper fixes (sizes, joint
// limits) plus the choices it leaves open, with the defaults measured to walk
// (shared/robot/KNOWN-GOOD.md). Algorithms read a RobotModel, never modify it.
//
// Conventions (KNOWN-GOOD §2): world y is up, the head is at -x and the robot
// walks toward -x, left is +z. A joint angle is the child's rotation about +z
// relative to its parent (right-hand rule); 0 = link straight down, paw level.
// A positive hip angle swings the foot toward +x (backward).
#include <array>
#include <string>

namespace robot {

enum Leg { FL = 0, FR = 1, RL = 2, RR = 3 };
enum JointKind { Hip = 0, Knee = 1, Ankle = 2 };
constexpr int kLegs = 4;
constexpr int kJointsPerLeg = 3;
constexpr int kJoints = kLegs * kJointsPerLeg;

// Joint j of leg l has index 3 l + j: FL, FR, RL, RR × (hip, knee, ankle).
using Angles = std::array<double, kJoints>;
using LegAngles = std::array<double, kJointsPerLeg>;
using Bumpers = std::array<bool, kLegs>;

constexpr int joint_index(int leg, int joint) { return leg * kJointsPerLeg + joint; }
constexpr bool is_front(int leg) { return leg == FL || leg == FR; }
constexpr bool is_left(int leg) { return leg == FL || leg == RL; }
const char* leg_name(int leg);      // "FL", ...
const char* joint_name(int joint);  // "hip", ...

struct Size3 {
  double x, y, z;  // m, box edge lengths along the world axes in the zero pose
};

struct Range {
  double lo, hi;  // rad
};

// How a paw's contact with the floor enters the solver.
enum class PawContact {
  Corners,  // every point ODE finds (up to max_points per geom pair), 3 rows each
  Sole,     // a flat paw's points as one wrench at its sole's centre (sole_contact.h), 6 rows
};
// "corners" or "sole"; throws std::invalid_argument otherwise.
PawContact paw_contact_by_name(const std::string& name);

// Contact and solver parameters (KNOWN-GOOD §6).
struct ContactModel {
  // Sole: the same support (tipping and spin bounds of the whole sole) at
  // half the rows, so the same walks at a fraction of the cost
  // (docs/physics.md). Corners: the physics before.
  PawContact paw_contact = PawContact::Sole;
  // Contact points per geom pair. With Corners, fewer points are cheaper but
  // a paw on them rolls over more easily under pushes (docs/physics.md);
  // Sole needs all 4 to see the sole's extent.
  int max_points = 4;
  double friction = 1.0;          // Coulomb mu (dContactApprox1: a ratio, not newtons)
  double stiffness = 1e5;         // kp per point, N/m
  double damping = 1e3;           // kd per point, N·s/m
  double surface_layer = 0.001;   // m
  double max_correcting_velocity = 1.0;  // m/s
  double world_erp = 0.2;         // ODE double-precision defaults
  double world_cfm = 1e-10;
};

struct RobotModel {
  // Paper's sizes.
  Size3 body{0.45, 0.15, 0.25};
  Size3 thigh{0.05, 0.15, 0.05};
  Size3 shin{0.05, 0.15, 0.05};
  Size3 paw{0.08, 0.05, 0.09};
  // Masses (kg): chosen, 15.6 kg in all.
  double body_mass = 12.0;
  double thigh_mass = 0.4;
  double shin_mass = 0.3;
  double paw_mass = 0.2;
  // Hip axes relative to the body centre: x = ±hip_x (front legs at -x),
  // y = hip_y (body underside), z = ±hip_z (left legs at +z).
  double hip_x = 0.20;
  double hip_y = -0.075;
  double hip_z = 0.10;
  // Paper's joint limits, front legs; the rear limits are their negatives
  // swapped, which puts the knees toward the body centre.
  std::array<Range, kJointsPerLeg> front_limits;
  std::array<Range, kJointsPerLeg> rear_limits;
  double gravity = 9.81;  // m/s², along -y
  ContactModel contact;

  RobotModel();

  double thigh_length() const { return thigh.y; }
  double shin_length() const { return shin.y; }
  // Ankle to the centre of the paw sole (the IK endpoint), paw level.
  double paw_height() const { return paw.y; }
  Range limit(int leg, int joint) const {
    return is_front(leg) ? front_limits[joint] : rear_limits[joint];
  }
  // Hip axis position relative to the body centre, body frame.
  std::array<double, 3> hip_position(int leg) const;
  double total_mass() const;
};

double deg(double rad);
double rad(double deg);

}  // namespace robot

#pragma once
// Private to the simulation_*.cpp files: the ODE objects behind a Simulation
// (Simulation::Ode) and what they share. Nothing outside lib/robot/simulation*
// includes this; the public interface is simulation.h.
#include <ode/ode.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cstdarg>
#include <mutex>
#include <vector>

#include "lib/robot/simulation.h"

namespace robot {

// Named, not anonymous: Simulation::Ode (a member of an exported class)
// holds these types, and the files are compiled together in unity builds.
namespace simulation_detail {

constexpr int kMaxContactPoints = 64;

// ODE's non-fatal messages (e.g. "LCP internal error, s <= 0" with paws on
// floor boxes) are counted instead of printed: a run goes on after them.
// ODE reports in the thread that steps, so the thread's own count tells a
// step whether its solve failed.
inline std::atomic<long> ode_messages{0};
inline thread_local long thread_ode_messages = 0;
inline void count_ode_message(int, const char*, va_list) {
  ++ode_messages;
  ++thread_ode_messages;
}

// dInitODE2/dCloseODE once per process, however many Simulations exist.
class OdeLibrary {
 public:
  OdeLibrary() {
    std::lock_guard<std::mutex> lock(mutex());
    if (count()++ == 0) {
      dInitODE2(0);
      dSetMessageHandler(count_ode_message);
    }
    dAllocateODEDataForThread(dAllocateMaskAll);
  }
  ~OdeLibrary() {
    std::lock_guard<std::mutex> lock(mutex());
    if (--count() == 0) dCloseODE();
  }
  OdeLibrary(const OdeLibrary&) = delete;
  OdeLibrary& operator=(const OdeLibrary&) = delete;

 private:
  static std::mutex& mutex() {
    static std::mutex m;
    return m;
  }
  static int& count() {
    static int n = 0;
    return n;
  }
};

// What a robot geom is, stored as its geom data (floor geoms have none).
struct GeomTag {
  int leg;   // -1 for the body
  int link;  // 0 thigh, 1 shin, 2 paw
};

// What a re-solve needs of a body: the state and the forces accumulated for
// the step (the push), which dWorldStep clears.
struct BodyState {
  dReal position[3], quaternion[4], linear[3], angular[3], force[3], torque[3];
};

inline BodyState save(dBodyID b) {
  BodyState s;
  const dReal* p = dBodyGetPosition(b);
  const dReal* q = dBodyGetQuaternion(b);
  const dReal* v = dBodyGetLinearVel(b);
  const dReal* w = dBodyGetAngularVel(b);
  const dReal* f = dBodyGetForce(b);
  const dReal* t = dBodyGetTorque(b);
  std::copy(p, p + 3, s.position);
  std::copy(q, q + 4, s.quaternion);
  std::copy(v, v + 3, s.linear);
  std::copy(w, w + 3, s.angular);
  std::copy(f, f + 3, s.force);
  std::copy(t, t + 3, s.torque);
  return s;
}

inline void restore(dBodyID b, const BodyState& s) {
  dBodySetPosition(b, s.position[0], s.position[1], s.position[2]);
  dBodySetQuaternion(b, s.quaternion);
  dBodySetLinearVel(b, s.linear[0], s.linear[1], s.linear[2]);
  dBodySetAngularVel(b, s.angular[0], s.angular[1], s.angular[2]);
  dBodySetForce(b, s.force[0], s.force[1], s.force[2]);
  dBodySetTorque(b, s.torque[0], s.torque[1], s.torque[2]);
}

}  // namespace simulation_detail

struct Simulation::Ode {
  using GeomTag = simulation_detail::GeomTag;
  using BodyState = simulation_detail::BodyState;
  using BodyStates = std::array<BodyState, 1 + 3 * kLegs>;

  simulation_detail::OdeLibrary library;  // first member: released last
  dWorldID world = nullptr;
  // A threading implementation of the world's own: the process-wide default
  // one is not safe when worlds step in several threads at once.
  dThreadingImplementationID threading = nullptr;
  dSpaceID robot_space = nullptr;
  dSpaceID floor_space = nullptr;
  dJointGroupID contacts = nullptr;
  dBodyID body = nullptr;
  std::array<std::array<dBodyID, 3>, kLegs> links{};
  std::array<dJointID, kJoints> hinges{};
  GeomTag body_tag{-1, -1};
  std::array<std::array<GeomTag, 3>, kLegs> link_tags{};
  std::array<dJointFeedback, kJoints> feedback{};
  // The floor's geoms as the robot's broad phase sees them (collide_floor).
  struct FloorGeom {
    dGeomID geom;
    int order;        // position in the floor space's list
    dReal aabb[6];    // static: the floor never moves
  };
  std::vector<FloorGeom> floor_by_x;  // bounded geoms, by aabb[0]
  std::vector<FloorGeom> unbounded;   // the plane
  dReal widest_x = 0;                 // m, the largest aabb[1] - aabb[0] of floor_by_x
  std::vector<const FloorGeom*> near;  // collide_floor's, kept to reuse its memory
  // PawContact::Sole: each paw's points of this solver step, normals into the paw.
  std::array<std::vector<dContactGeom>, kLegs> paw_points;
  // The contact joints on paws in this solver step and their feedback (the
  // feedback sized only once every joint exists: ODE keeps the pointers).
  struct PawJoint {
    dJointID joint;
    int leg;
  };
  std::vector<PawJoint> paw_contacts;
  std::vector<dJointFeedback> paw_feedback;

  BodyStates save_bodies() const {
    BodyStates s;
    s[0] = simulation_detail::save(body);
    for (int leg = 0; leg < kLegs; ++leg)
      for (int k = 0; k < 3; ++k) s[1 + 3 * leg + k] = simulation_detail::save(links[leg][k]);
    return s;
  }
  void restore_bodies(const BodyStates& s) const {
    simulation_detail::restore(body, s[0]);
    for (int leg = 0; leg < kLegs; ++leg)
      for (int k = 0; k < 3; ++k) simulation_detail::restore(links[leg][k], s[1 + 3 * leg + k]);
  }

  ~Ode() {
    if (contacts) dJointGroupDestroy(contacts);
    if (robot_space) dSpaceDestroy(robot_space);  // destroys its geoms
    if (floor_space) dSpaceDestroy(floor_space);
    if (world) {
      dWorldSetStepThreadingImplementation(world, nullptr, nullptr);
      dWorldDestroy(world);  // destroys bodies and joints
    }
    if (threading) dThreadingFreeImplementation(threading);
  }
};

}  // namespace robot

#include "lib/robot/simulation.h"

#include <ode/ode.h>

#include "lib/robot/sole_contact.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <mutex>
#include <random>
#include <stdexcept>

namespace robot {

namespace {

// ODE's non-fatal messages (e.g. "LCP internal error, s <= 0" with paws on
// floor boxes) are counted instead of printed: a run goes on after them.
// ODE reports in the thread that steps, so the thread's own count tells a
// step whether its solve failed.
std::atomic<long> ode_messages{0};
thread_local long thread_ode_messages = 0;
void count_ode_message(int, const char*, va_list) {
  ++ode_messages;
  ++thread_ode_messages;
}

}  // namespace

// Types of Simulation::Ode's fields: named, so that Ode (a member of an
// exported class) does not hold types of an anonymous namespace when this
// file is compiled inside a unity build's unit.
namespace simulation_detail {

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

}  // namespace simulation_detail

namespace {

using simulation_detail::GeomTag;
using simulation_detail::OdeLibrary;

constexpr int kMaxContactPoints = 64;

// What a re-solve needs of a body: the state and the forces accumulated for
// the step (the push), which dWorldStep clears.
struct BodyState {
  dReal position[3], quaternion[4], linear[3], angular[3], force[3], torque[3];
};

BodyState save(dBodyID b) {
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

void restore(dBodyID b, const BodyState& s) {
  dBodySetPosition(b, s.position[0], s.position[1], s.position[2]);
  dBodySetQuaternion(b, s.quaternion);
  dBodySetLinearVel(b, s.linear[0], s.linear[1], s.linear[2]);
  dBodySetAngularVel(b, s.angular[0], s.angular[1], s.angular[2]);
  dBodySetForce(b, s.force[0], s.force[1], s.force[2]);
  dBodySetTorque(b, s.torque[0], s.torque[1], s.torque[2]);
}

}  // namespace

struct Simulation::Ode {
  OdeLibrary library;  // first member: released last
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

  std::array<BodyState, 1 + 3 * kLegs> save_bodies() const {
    std::array<BodyState, 1 + 3 * kLegs> s;
    s[0] = save(body);
    for (int leg = 0; leg < kLegs; ++leg)
      for (int k = 0; k < 3; ++k) s[1 + 3 * leg + k] = save(links[leg][k]);
    return s;
  }
  void restore_bodies(const std::array<BodyState, 1 + 3 * kLegs>& s) const {
    restore(body, s[0]);
    for (int leg = 0; leg < kLegs; ++leg)
      for (int k = 0; k < 3; ++k) restore(links[leg][k], s[1 + 3 * leg + k]);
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

Simulation::Simulation(const RobotModel& model, const SimulationOptions& options, const Angles& start_pose)
    : model_(model), options_(options), ode_(std::make_unique<Ode>()) {
  const double h = options.physics_step;
  if (!(h > 0) || !std::isfinite(h)) throw std::invalid_argument("physics step must be positive");
  const ContactModel& c = model.contact;
  if (c.max_points < 1 || c.max_points > kMaxContactPoints)
    throw std::invalid_argument("contact points per pair must be in 1.." + std::to_string(kMaxContactPoints));
  if (!(c.friction >= 0)) throw std::invalid_argument("friction must not be negative");
  if (!(c.stiffness > 0) || !(c.damping >= 0)) throw std::invalid_argument("contact stiffness must be positive");
  if (options.quick_step_iterations < 1) throw std::invalid_argument("quickStep iterations must be at least 1");
  if (!(options.payload >= 0)) throw std::invalid_argument("payload must not be negative");
  for (std::size_t i = 0; i < options.pushes.size(); ++i) {
    const LateralPush& push = options.pushes[i];
    if (!std::isfinite(push.impulse) ||
        std::abs(push.impulse) / (model.body_mass + options.payload) > options.max_speed / 2)
      throw std::invalid_argument("push impulse too large (it alone would make the state diverge)");
    if (!std::isfinite(push.time) || (i > 0 && push.time < options.pushes[i - 1].time))
      throw std::invalid_argument("push times must be in order");
  }
  if (!(options.motor_scale >= 0)) throw std::invalid_argument("motor scale must not be negative");
  if (!(options.stop_fudge_factor >= 0 && options.stop_fudge_factor <= 1))
    throw std::invalid_argument("stop fudge factor must be in [0, 1]");
  if (!(options.rough.max_height >= 0)) throw std::invalid_argument("rough floor height must not be negative");
  for (double a : start_pose)
    if (!std::isfinite(a)) throw std::invalid_argument("start pose is not finite");
  messages_at_start_ = ode_messages;
  Ode& o = *ode_;
  // ODE's one global random generator would otherwise carry over from
  // earlier runs in the process.
  dRandSetSeed(0);
  o.world = dWorldCreate();
  o.threading = dThreadingAllocateSelfThreadedImplementation();
  dWorldSetStepThreadingImplementation(o.world, dThreadingImplementationGetFunctions(o.threading), o.threading);
  dWorldSetGravity(o.world, 0, -model.gravity, 0);
  dWorldSetERP(o.world, c.world_erp);
  dWorldSetCFM(o.world, c.world_cfm);
  dWorldSetContactSurfaceLayer(o.world, c.surface_layer);
  dWorldSetContactMaxCorrectingVel(o.world, c.max_correcting_velocity);
  dWorldSetAutoDisableFlag(o.world, 0);
  dWorldSetQuickStepNumIterations(o.world, options.quick_step_iterations);
  o.robot_space = dSimpleSpaceCreate(nullptr);
  o.floor_space = dHashSpaceCreate(nullptr);
  o.contacts = dJointGroupCreate(0);
  build_floor();
  index_floor();

  auto make_box = [&](const Size3& size, double mass, const std::array<double, 3>& at, GeomTag* tag) {
    dBodyID b = dBodyCreate(o.world);
    dMass m;
    dMassSetBoxTotal(&m, mass, size.x, size.y, size.z);
    dBodySetMass(b, &m);
    dBodySetPosition(b, at[0], at[1], at[2]);
    dGeomID g = dCreateBox(o.robot_space, size.x, size.y, size.z);
    dGeomSetBody(g, b);
    dGeomSetData(g, tag);
    return b;
  };
  // All-zero pose, body centre at the origin: legs straight down.
  o.body = make_box(model.body, model.body_mass + options.payload, {0, 0, 0}, &o.body_tag);
  const double l1 = model.thigh_length(), l2 = model.shin_length();
  const Size3* sizes[3] = {&model.thigh, &model.shin, &model.paw};
  const double masses[3] = {model.thigh_mass, model.shin_mass, model.paw_mass};
  for (int leg = 0; leg < kLegs; ++leg) {
    const auto hip = model.hip_position(leg);
    const double joint_y[3] = {hip[1], hip[1] - l1, hip[1] - l1 - l2};
    const double centre_y[3] = {hip[1] - l1 / 2, hip[1] - l1 - l2 / 2, hip[1] - l1 - l2 - model.paw.y / 2};
    dBodyID parent = o.body;
    for (int k = 0; k < 3; ++k) {
      o.link_tags[leg][k] = GeomTag{leg, k};
      dBodyID b = make_box(*sizes[k], masses[k], {hip[0], centre_y[k], hip[2]}, &o.link_tags[leg][k]);
      o.links[leg][k] = b;
      dJointID j = dJointCreateHinge(o.world, nullptr);
      dJointAttach(j, b, parent);  // child first: the angle is the child's rotation
      dJointSetHingeAnchor(j, hip[0], joint_y[k], hip[2]);
      dJointSetHingeAxis(j, 0, 0, 1);
      const Range r = model.limit(leg, k);
      dJointSetHingeParam(j, dParamLoStop, r.lo);
      dJointSetHingeParam(j, dParamHiStop, r.hi);
      dJointSetHingeParam(j, dParamFudgeFactor, options.stop_fudge_factor);
      dJointSetFeedback(j, &o.feedback[joint_index(leg, k)]);
      o.hinges[joint_index(leg, k)] = j;
      parent = b;
    }
  }
  place(start_pose);
}

Simulation::~Simulation() = default;

Solver solver_by_name(const std::string& name) {
  if (name == "step") return Solver::Step;
  if (name == "quick") return Solver::QuickStep;
  throw std::invalid_argument("unknown solver \"" + name + "\" (known: step, quick)");
}

MotorRows motor_rows_by_name(const std::string& name) {
  if (name == "boxed") return MotorRows::Boxed;
  if (name == "speculative") return MotorRows::Speculative;
  throw std::invalid_argument("unknown motor rows \"" + name + "\" (known: boxed, speculative)");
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

void Simulation::place(const Angles& pose) {
  Ode& o = *ode_;
  const RobotModel& m = model_;
  // Lowest paw point relative to the body centre, body level.
  double lowest = 0;
  for (int leg = 0; leg < kLegs; ++leg) {
    const double* q = &pose[joint_index(leg, 0)];
    const double a1 = q[0], a2 = a1 + q[1], a3 = a2 + q[2];
    const double ankle_y = m.hip_y - m.thigh_length() * std::cos(a1) - m.shin_length() * std::cos(a2);
    const double bottom = ankle_y - m.paw.y * std::cos(a3) - m.paw.x / 2 * std::abs(std::sin(a3));
    lowest = std::min(lowest, bottom);
  }
  const double body_y = options_.start_clearance - lowest;
  dBodySetPosition(o.body, 0, body_y, 0);
  dMatrix3 R;
  dRSetIdentity(R);
  dBodySetRotation(o.body, R);
  for (int leg = 0; leg < kLegs; ++leg) {
    const auto hip = m.hip_position(leg);
    double x = hip[0], y = body_y + hip[1];
    double a = 0;
    const double lengths[3] = {m.thigh_length(), m.shin_length(), m.paw.y};
    for (int k = 0; k < 3; ++k) {
      a += pose[joint_index(leg, k)];
      const double s = std::sin(a), c = std::cos(a);
      dBodySetPosition(o.links[leg][k], x + lengths[k] / 2 * s, y - lengths[k] / 2 * c, hip[2]);
      dRFromAxisAndAngle(R, 0, 0, 1, a);
      dBodySetRotation(o.links[leg][k], R);
      x += lengths[k] * s;
      y -= lengths[k] * c;
    }
  }
}

void Simulation::set_motor(int joint, double velocity, double max_force) {
  dJointSetHingeParam(ode_->hinges.at(joint), dParamVel, velocity);
  motor_max_[joint] = max_force;
}

long Simulation::solver_messages() const { return ode_messages - messages_at_start_; }

double Simulation::time() const { return options_.start_time + steps_ * options_.physics_step; }

void Simulation::collide_pair(dxGeom* o1, dxGeom* o2) {
  const GeomTag* tag = static_cast<const GeomTag*>(dGeomGetData(o1));
  if (!tag) tag = static_cast<const GeomTag*>(dGeomGetData(o2));
  const ContactModel& c = model_.contact;
  dContact contact[kMaxContactPoints];
  const int n = dCollide(o1, o2, c.max_points, &contact[0].geom, sizeof(dContact));
  if (n == 0) return;
  Ode& o = *ode_;
  const bool sole = c.paw_contact == PawContact::Sole && c.friction > 0 && tag && tag->link == 2;
  for (int i = 0; i < n && sole; ++i) {
    dContactGeom g = contact[i].geom;
    if (dGeomGetData(o1) != tag)  // ODE's normal points into o1
      for (int k = 0; k < 3; ++k) g.normal[k] = -g.normal[k];
    o.paw_points[tag->leg].push_back(g);
  }
  for (int i = 0; i < n && !sole; ++i) {
    contact[i].surface = point_surface();
    dJointID j = dJointCreateContact(o.world, o.contacts, &contact[i]);
    dJointAttach(j, dGeomGetBody(o1), dGeomGetBody(o2));
  }
  contact_points_ += n;
  if (!tag) return;
  if (tag->leg < 0)
    body_contact_ = true;
  else if (tag->link == 2)
    bumpers_[tag->leg] = true;
}

dSurfaceParameters Simulation::point_surface() const {
  dSurfaceParameters s{};
  s.mode = dContactApprox1 | dContactSoftERP | dContactSoftCFM;
  s.mu = model_.contact.friction;
  s.soft_erp = soft_erp_;
  s.soft_cfm = soft_cfm_;
  return s;
}

void Simulation::bound_motors() {
  for (int i = 0; i < kJoints; ++i)
    dJointSetHingeParam(ode_->hinges[i], dParamFMax, motor_max_[i] * options_.motor_scale);
}

void Simulation::add_sole_contacts() {
  Ode& o = *ode_;
  const ContactModel& c = model_.contact;
  auto add = [&](const dContact& contact, dBodyID paw) {
    dJointAttach(dJointCreateContact(o.world, o.contacts, &contact), paw, nullptr);
  };
  for (int leg = 0; leg < kLegs; ++leg) {
    std::vector<dContactGeom>& found = o.paw_points[leg];
    if (found.empty()) continue;
    dBodyID paw = o.links[leg][2];
    std::vector<ContactPoint> points;
    for (const dContactGeom& g : found)
      points.push_back({{g.pos[0], g.pos[1], g.pos[2]}, {g.normal[0], g.normal[1], g.normal[2]}, g.depth});
    const dReal* R = dBodyGetRotation(paw);  // 3x4 row-major: the paw's x axis is column 0
    const std::optional<SoleWrench> w = sole_wrench(points, {R[0], R[4], R[8]});
    std::size_t next_merged = 0;
    for (std::size_t i = 0; i < found.size(); ++i) {
      if (w && next_merged < w->merged.size() && w->merged[next_merged] == static_cast<int>(i)) {
        ++next_merged;
        continue;
      }
      dContact point{};
      point.geom = found[i];
      point.surface = point_surface();
      add(point, paw);
    }
    found.clear();
    if (!w) continue;
    dContact sole{};
    for (int k = 0; k < 3; ++k) {
      sole.geom.pos[k] = w->centre[k];
      sole.geom.normal[k] = w->normal[k];
      sole.fdir1[k] = w->axis1[k];
    }
    sole.geom.depth = w->depth;
    dSurfaceParameters& s = sole.surface;
    s.mode = dContactApprox1 | dContactSoftERP | dContactSoftCFM | dContactFDir1 | dContactAxisDep | dContactRolling;
    s.mu = s.mu2 = c.friction;
    s.rho = w->half_width1;
    s.rho2 = w->half_width2;
    s.rhoN = c.friction * w->mean_radius;  // Coulomb friction at the points' mean distance
    // n points' springs in parallel: the same ERP, CFM / n.
    s.soft_erp = soft_erp_;
    s.soft_cfm = soft_cfm_ / static_cast<double>(w->merged.size());
    add(sole, paw);
  }
}

bool Simulation::solve_motors_speculatively(double h) {
  Ode& o = *ode_;
  const auto before = o.save_bodies();
  // A joint at or past a stop keeps its bound: ODE then applies the motor
  // as an explicit torque, which must stay finite.
  std::array<bool, kJoints> free{};
  std::array<dVector3, kJoints> axis{}, lever{};  // at the step's start, as ODE's Jacobian
  for (int i = 0; i < kJoints; ++i) {
    dJointID j = o.hinges[i];
    const double a = dJointGetHingeAngle(j);
    const Range r = model_.limit(i / kJointsPerLeg, i % kJointsPerLeg);
    free[i] = a > r.lo && a < r.hi;
    dJointSetHingeParam(j, dParamFMax, free[i] ? dInfinity : motor_max_[i] * options_.motor_scale);
    dJointGetHingeAxis(j, axis[i]);
    dVector3 anchor;
    dJointGetHingeAnchor(j, anchor);
    const dReal* p = dBodyGetPosition(dJointGetBody(j, 0));
    for (int k = 0; k < 3; ++k) lever[i][k] = anchor[k] - p[k];
  }
  dWorldStep(o.world, h);
  for (int i = 0; i < kJoints; ++i) {
    if (!free[i]) continue;
    // The torque about the axis on the child: the motor's alone, once the
    // hinge's forces at the anchor are taken out.
    const dJointFeedback& f = o.feedback[i];
    const dReal* r = lever[i];
    const double arm[3] = {r[1] * f.f1[2] - r[2] * f.f1[1], r[2] * f.f1[0] - r[0] * f.f1[2],
                           r[0] * f.f1[1] - r[1] * f.f1[0]};
    double torque = 0;
    for (int k = 0; k < 3; ++k) torque += (f.t1[k] - arm[k]) * axis[i][k];
    if (std::abs(torque) > motor_max_[i] * options_.motor_scale) {
      o.restore_bodies(before);
      return false;
    }
  }
  return true;
}

bool Simulation::advance(double h, double push) {
  Ode& o = *ode_;
  const ContactModel& c = model_.contact;
  // Spring-damper per contact point, as ERP/CFM for this step.
  soft_erp_ = h * c.stiffness / (h * c.stiffness + c.damping);
  soft_cfm_ = 1.0 / (h * c.stiffness + c.damping);
  bumpers_ = {};
  body_contact_ = false;
  contact_points_ = 0;
  collide_floor();
  add_sole_contacts();
  if (push != 0) dBodyAddForce(o.body, 0, 0, push / h);
  const long messages = thread_ode_messages;
  if (options_.solver == Solver::QuickStep) {
    bound_motors();
    dWorldQuickStep(o.world, h);
  } else if (options_.motor_rows == MotorRows::Boxed || !solve_motors_speculatively(h)) {
    bound_motors();
    dWorldStep(o.world, h);
  }
  dJointGroupEmpty(o.contacts);
  return thread_ode_messages == messages;
}

void Simulation::step() {
  Ode& o = *ode_;
  const double h = options_.physics_step;
  const double t = time();
  double push = 0;
  for (; next_push_ < options_.pushes.size() && t + h / 2 >= options_.pushes[next_push_].time; ++next_push_)
    if (options_.pushes[next_push_].time >= 0) push += options_.pushes[next_push_].impulse;
  if (options_.split_failed_steps) {
    const auto before = o.save_bodies();
    if (!advance(h, push)) {
      o.restore_bodies(before);
      advance(h / 2, push);
      advance(h / 2, 0);
    }
  } else {
    advance(h, push);
  }
  ++steps_;
  // ODE aborts the process on a non-finite quaternion inside dWorldStep, so
  // a blow-up must be stopped while the state is still finite: a speed far
  // beyond anything a walk produces counts as diverged.
  double fastest = 0, spin = 0;
  bool finite = true;
  auto check = [&](dBodyID b) {
    const dReal* p = dBodyGetPosition(b);
    const dReal* v = dBodyGetLinearVel(b);
    const dReal* w = dBodyGetAngularVel(b);
    for (int i = 0; i < 3; ++i) finite = finite && std::isfinite(p[i]) && std::isfinite(v[i]) && std::isfinite(w[i]);
    fastest = std::max(fastest, std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]));
    spin = std::max(spin, std::sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]));
  };
  check(o.body);
  for (const auto& leg : o.links)
    for (dBodyID b : leg) check(b);
  if (finite && fastest <= options_.max_speed && spin <= options_.max_angular_speed) return;
  // The message is made only here: formatting it every step cost more than
  // the check.
  char text[192];
  if (!finite)
    std::snprintf(text, sizeof text, "simulation state is not finite at t = %.3f s (physics step %ld)", t + h, steps_);
  else
    std::snprintf(text, sizeof text,
                  "simulation diverged (speed %.3g m/s, spin %.3g rad/s) at t = %.3f s (physics step %ld)", fastest,
                  spin, t + h, steps_);
  throw SimulationError(text);
}

Angles Simulation::joint_angles() const {
  Angles a{};
  for (int i = 0; i < kJoints; ++i) a[i] = dJointGetHingeAngle(ode_->hinges[i]);
  return a;
}

namespace {
Pose pose_of(dBodyID b) {
  Pose p;
  const dReal* pos = dBodyGetPosition(b);
  const dReal* R = dBodyGetRotation(b);  // 3x4, row-major
  for (int i = 0; i < 3; ++i) {
    p.position[i] = pos[i];
    for (int j = 0; j < 3; ++j) p.rotation[3 * i + j] = R[4 * i + j];
  }
  return p;
}
}  // namespace

Pose Simulation::body_pose() const { return pose_of(ode_->body); }

std::array<double, 3> Simulation::body_angular_velocity() const {
  const dReal* w = dBodyGetAngularVel(ode_->body);
  return {w[0], w[1], w[2]};
}

std::vector<LinkPose> Simulation::link_poses() const {
  static const char* const link_names[3] = {"thigh", "shin", "paw"};
  std::vector<LinkPose> poses;
  poses.push_back({"body", pose_of(ode_->body)});
  for (int leg = 0; leg < kLegs; ++leg)
    for (int k = 0; k < 3; ++k)
      poses.push_back({std::string(leg_name(leg)) + " " + link_names[k], pose_of(ode_->links[leg][k])});
  return poses;
}

Attitude attitude(const Pose& pose) {
  const auto& R = pose.rotation;
  // Forward axis = body -x, left axis = body +z, as world vectors.
  const double fx = -R[0], fy = -R[3], fz = -R[6];
  const double ly = R[5];
  return {std::asin(std::clamp(ly, -1.0, 1.0)), std::asin(std::clamp(fy, -1.0, 1.0)), std::atan2(fz, -fx)};
}

Imu body_imu(const Simulation& sim) {
  const Pose pose = sim.body_pose();
  const Attitude a = attitude(pose);
  const std::array<double, 3> w = sim.body_angular_velocity();
  const auto& R = pose.rotation;
  // Roll is a right-hand turn about the forward axis (body -x), pitch (nose
  // up) a left-hand one about the left axis (body +z).
  const double roll_rate = -(w[0] * R[0] + w[1] * R[3] + w[2] * R[6]);
  const double pitch_rate = -(w[0] * R[2] + w[1] * R[5] + w[2] * R[8]);
  return {a.roll, a.pitch, roll_rate, pitch_rate};
}

}  // namespace robot

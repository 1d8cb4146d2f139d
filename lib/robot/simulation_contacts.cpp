// Contacts: the narrow phase of a robot geom against a floor geom, and the
// contact joints made of its points (ODE's points, or a flat paw's sole),
// and the paws' normal forces read back from those joints.
#include "lib/robot/simulation.h"

#include <optional>
#include <vector>

#include "lib/robot/simulation_ode.h"
#include "lib/robot/sole_contact.h"

namespace robot {

using simulation_detail::GeomTag;
using simulation_detail::kMaxContactPoints;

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
  const bool paw = tag && tag->link == 2;
  for (int i = 0; i < n && !sole; ++i) {
    contact[i].surface = point_surface();
    dJointID j = dJointCreateContact(o.world, o.contacts, &contact[i]);
    dJointAttach(j, dGeomGetBody(o1), dGeomGetBody(o2));
    if (paw) o.paw_contacts.push_back({j, tag->leg});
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

void Simulation::add_sole_contacts() {
  Ode& o = *ode_;
  const ContactModel& c = model_.contact;
  auto add = [&](const dContact& contact, int leg) {
    dJointID j = dJointCreateContact(o.world, o.contacts, &contact);
    dJointAttach(j, o.links[leg][2], nullptr);
    o.paw_contacts.push_back({j, leg});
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
      add(point, leg);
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
    add(sole, leg);
  }
}

void Simulation::watch_paw_contacts() {
  Ode& o = *ode_;
  o.paw_feedback.resize(o.paw_contacts.size());
  for (std::size_t i = 0; i < o.paw_contacts.size(); ++i)
    dJointSetFeedback(o.paw_contacts[i].joint, &o.paw_feedback[i]);
}

void Simulation::read_paw_forces() {
  Ode& o = *ode_;
  paw_forces_ = {};
  // The floor is static, so ODE keeps the paw as the joint's first body
  // whichever order it was attached in: f1 is the force on the paw.
  for (std::size_t i = 0; i < o.paw_contacts.size(); ++i) paw_forces_[o.paw_contacts[i].leg] += o.paw_feedback[i].f1[1];
  o.paw_contacts.clear();
}

}  // namespace robot

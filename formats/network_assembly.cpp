#include "formats/network_assembly.h"

#include <algorithm>
#include <cstdint>

namespace snns {

const SiteType* NetAssembly::find_site(const std::string& name) const {
  for (const SiteType& s : sites)
    if (s.name == name) return &s;
  return nullptr;
}

const UnitType* NetAssembly::find_type(const std::string& name) const {
  for (const UnitType& t : types)
    if (t.name == name) return &t;
  return nullptr;
}

PendingUnit* NetAssembly::unit(int number) {
  if (number < 1 || static_cast<size_t>(number) > units.size()) return nullptr;
  return &units[static_cast<size_t>(number) - 1];
}

void NetAssembly::add_unit(const UnitType* type) {
  PendingUnit u;
  u.unit.act = u.unit.initial_act = defaults.act;
  u.unit.bias = defaults.bias;
  u.unit.role = defaults.role;
  u.unit.subnet = static_cast<std::int16_t>(defaults.subnet);
  u.unit.layer = static_cast<std::uint16_t>(defaults.layer);
  u.unit.act_func = type ? type->act_func : defaults.act_func;
  u.unit.out_func = type ? type->out_func : defaults.out_func;
  u.unit.act_func_at = type ? type->act_func_at : defaults.act_func_at;
  u.unit.out_func_at = type ? type->out_func_at : defaults.out_func_at;
  if (type) {
    u.unit.type_name = type->name;
    // Type sites are held reversed and prepended again to the unit: the
    // unit ends up with the type row's file order.
    u.sites_file_order = type->sites;
  }
  units.push_back(std::move(u));
}

void NetAssembly::open_site_links() {
  for (PendingUnit& u : units)
    if (u.site_links.empty())
      for (const std::string& site : u.sites_file_order) u.site_links.push_back({site, {}, {}});
}

NetworkFile NetAssembly::assemble() {
  NetworkFile net;
  net.name = name;
  if (!learning_function.empty()) net.learning_function = learning_function;
  if (!update_function.empty()) net.update_function = update_function;
  net.learning_function_at = learning_function_at;
  net.update_function_at = update_function_at;
  net.pruning_function = pruning_function.empty() ? "MagPruning" : pruning_function;
  net.subordinate_learning_function = subordinate_function.empty() ? "Std_Backpropagation" : subordinate_function;
  net.defaults = defaults;
  net.site_types.assign(sites.rbegin(), sites.rend());
  for (auto t = types.rbegin(); t != types.rend(); ++t) {
    UnitType type = *t;
    std::reverse(type.sites.begin(), type.sites.end());
    net.unit_types.push_back(std::move(type));
  }
  open_site_links();
  for (PendingUnit& pu : units) {
    Unit unit = std::move(pu.unit);
    if (unit.type_name.empty()) unit.sites = pu.sites_file_order;
    unit.links.assign(pu.direct.rbegin(), pu.direct.rend());
    for (PendingSite& s : pu.site_links) unit.site_links.push_back({s.site, {s.links.rbegin(), s.links.rend()}});
    net.units.push_back(std::move(unit));
  }
  net.translations = translations;
  return net;
}

}  // namespace snns

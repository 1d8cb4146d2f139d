// Model helpers shared by the .net reader and writer.
#include "formats/network_file.h"

#include <algorithm>

namespace snns {

const char* role_code(UnitRole role) {
  switch (role) {
    case UnitRole::Input: return "i";
    case UnitRole::Output: return "o";
    case UnitRole::Hidden: return "h";
    case UnitRole::Dual: return "d";
    case UnitRole::Special: return "s";
    case UnitRole::SpecialInput: return "si";
    case UnitRole::SpecialOutput: return "so";
    case UnitRole::SpecialHidden: return "sh";
    case UnitRole::SpecialDual: return "sd";
  }
  return "-";
}

std::optional<UnitRole> role_from_code(std::string_view code) {
  static const UnitRole all[] = {UnitRole::Input,        UnitRole::Output,        UnitRole::Hidden,
                                 UnitRole::Dual,         UnitRole::Special,       UnitRole::SpecialInput,
                                 UnitRole::SpecialOutput, UnitRole::SpecialHidden, UnitRole::SpecialDual};
  for (UnitRole role : all)
    if (code == role_code(role)) return role;
  return std::nullopt;
}

std::vector<std::string> unit_site_order(const NetworkFile& net, const Unit& unit) {
  if (unit.type_name.empty()) return unit.sites;
  for (const UnitType& type : net.unit_types)
    if (type.name == unit.type_name) return {type.sites.rbegin(), type.sites.rend()};
  return {};
}

void reverse_list_order(NetworkFile& net) {
  std::reverse(net.site_types.begin(), net.site_types.end());
  std::reverse(net.unit_types.begin(), net.unit_types.end());
  for (UnitType& type : net.unit_types) std::reverse(type.sites.begin(), type.sites.end());
  for (Unit& unit : net.units) {
    std::reverse(unit.sites.begin(), unit.sites.end());
    std::reverse(unit.links.begin(), unit.links.end());
    for (SiteLinks& site : unit.site_links) std::reverse(site.links.begin(), site.links.end());
  }
}

}  // namespace snns

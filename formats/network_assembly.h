#pragma once
// The net while the .net loader reads it, and the NetworkFile made from it.
// Tables and links are kept in file order here; SNNS's kernel prepends, so
// assemble() reverses them into SNNS's memory order (FORMATS.md §2.15).
#include <string>
#include <unordered_set>
#include <vector>

#include "formats/network_file.h"

namespace snns {

struct PendingSite {
  std::string site;
  std::vector<Link> links;          // file order
  std::unordered_set<int> sources;  // to refuse a second link from a source
};

struct PendingUnit {
  Unit unit;
  std::vector<std::string> sites_file_order;  // the unit's site order
  std::vector<Link> direct;                   // file order
  std::unordered_set<int> direct_sources;
  std::vector<PendingSite> site_links;  // one per site, unit's site order
};

struct NetAssembly {
  std::string name, learning_function, update_function, pruning_function, subordinate_function;
  SourceSpot learning_function_at, update_function_at;
  std::vector<SiteType> sites;  // file order
  std::vector<UnitType> types;  // file order, each with its sites in file order
  UnitDefaults defaults;
  std::vector<PendingUnit> units;
  std::vector<Translation3D> translations;

  const SiteType* find_site(const std::string& name) const;
  const UnitType* find_type(const std::string& name) const;
  // Unit `number` (1-based), or nullptr.
  PendingUnit* unit(int number);
  // Appends a unit with the defaults; a typed unit takes its type's
  // functions and sites.
  void add_unit(const UnitType* type);
  // Gives every unit its (empty) per-site link lists, once the sites of all
  // units are known.
  void open_site_links();
  NetworkFile assemble();
};

}  // namespace snns

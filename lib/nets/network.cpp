#include "lib/nets/network.h"

#include <stdexcept>
#include <utility>

namespace nets {
namespace {

struct Checker {
  const Network& net;
  const snns::NetworkFile& file;
  const std::string& name;

  std::string unit_text(int u) const {
    std::string text = "unit " + std::to_string(u + 1);
    const std::string& n = file.units[u].name;
    if (!n.empty()) text += " \"" + n + "\"";
    return text;
  }
  [[noreturn]] void fail(const std::string& what) const { throw std::runtime_error(name + ": " + what); }

  // Depth-first search backwards from the outputs (ELMAN.md §1.3, stage 1):
  // a context unit ends the search, and a unit met again while still on the
  // search path closes a loop that passes no context unit.
  std::vector<char> reached_from_outputs() const {
    const int n = net.unit_count;
    std::vector<char> state(n, 0), reached(n, 0);  // state: 0 new, 1 on path, 2 done
    std::vector<std::pair<int, int>> stack;        // unit, next link
    auto mark_context = [&](int c) {
      std::vector<int> todo{c};
      while (!todo.empty()) {
        int u = todo.back();
        todo.pop_back();
        if (reached[u]) continue;
        reached[u] = 1;
        for (int l = net.link_begin[u]; l < net.link_begin[u + 1]; ++l)
          if (net.kind[net.link_src[l]] == Kind::Context) todo.push_back(net.link_src[l]);
      }
    };
    auto enter = [&](int u) {
      if (net.kind[u] == Kind::Context) {
        mark_context(u);
      } else if (state[u] == 1) {
        fail("network contains cycles: " + unit_text(u) + " lies on a loop that passes no context unit");
      } else if (state[u] == 0) {
        state[u] = 1;
        stack.emplace_back(u, net.link_begin[u]);
      }
    };
    for (int o : net.outputs) {
      enter(o);
      while (!stack.empty()) {
        auto& [u, next] = stack.back();
        if (next < net.link_begin[u + 1]) {
          enter(net.link_src[next++]);
        } else {
          state[u] = 2;
          reached[u] = 1;
          stack.pop_back();
        }
      }
    }
    return reached;
  }

  void check() const {
    if (net.unit_count == 0) fail("network has no units");
    std::vector<char> reached = reached_from_outputs();
    if (net.outputs.empty()) fail("network has no output units");
    for (int u = 0; u < net.unit_count; ++u) {
      bool ok = reached[u] != 0;
      if (net.kind[u] == Kind::Input) ok = true;
      if (net.kind[u] == Kind::Context && net.link_begin[u] == net.link_begin[u + 1]) ok = false;
      if (!ok)
        fail("network contains dead units: " + unit_text(u) +
             (net.kind[u] == Kind::Context ? " (a context unit that is not fed or not read)"
                                            : " does not lead to an output unit"));
    }
    for (int u : net.inputs)
      if (net.link_begin[u] != net.link_begin[u + 1]) fail("input " + unit_text(u) + " has incoming links");
    if (net.inputs.empty()) fail("network has no input units");
    for (int u = 0; u < net.unit_count; ++u) {
      if (net.kind[u] == Kind::Context) continue;
      for (int l = net.link_begin[u]; l < net.link_begin[u + 1]; ++l)
        if (net.kind[net.link_src[l]] == Kind::Output)
          fail("output " + unit_text(net.link_src[l]) + " has an outgoing link to the non-context " +
               unit_text(u));
    }
  }
};

// Hidden units in depth-first post-order from the outputs (ELMAN.md §1.4).
std::vector<int> hidden_order(const Network& net) {
  std::vector<int> order;
  std::vector<char> seen(net.unit_count, 0);
  std::vector<std::pair<int, int>> stack;
  for (int o : net.outputs) {
    stack.emplace_back(o, net.link_begin[o]);
    while (!stack.empty()) {
      auto& [u, next] = stack.back();
      if (next < net.link_begin[u + 1]) {
        int s = net.link_src[next++];
        if (net.kind[s] == Kind::Hidden && !seen[s]) {
          seen[s] = 1;
          stack.emplace_back(s, net.link_begin[s]);
        }
      } else {
        if (net.kind[u] == Kind::Hidden) order.push_back(u);
        stack.pop_back();
      }
    }
  }
  return order;
}

}  // namespace

ActFunc parse_act_func(const std::string& name) {
  if (name == "Act_Logistic") return ActFunc::Logistic;
  if (name == "Act_TanH") return ActFunc::TanH;
  if (name == "Act_Identity") return ActFunc::Identity;
  if (name == "Act_IdentityPlusBias") return ActFunc::IdentityPlusBias;
  throw std::runtime_error("activation function not supported: " + name);
}

OutFunc parse_out_func(const std::string& name) {
  if (name == "Out_Identity") return OutFunc::Identity;
  if (name == "Out_Clip_01") return OutFunc::Clip01;
  if (name == "Out_Clip_11") return OutFunc::Clip11;
  if (name == "Out_Threshold05") return OutFunc::Threshold05;
  throw std::runtime_error("output function not supported: " + name);
}

const char* act_func_name(ActFunc f) {
  switch (f) {
    case ActFunc::Logistic: return "Act_Logistic";
    case ActFunc::TanH: return "Act_TanH";
    case ActFunc::Identity: return "Act_Identity";
    case ActFunc::IdentityPlusBias: return "Act_IdentityPlusBias";
  }
  return "";
}

Network Network::from_file(const snns::NetworkFile& file, const std::string& name) {
  Network net;
  const int n = static_cast<int>(file.units.size());
  net.unit_count = n;
  net.link_begin.push_back(0);
  for (int u = 0; u < n; ++u) {
    const snns::Unit& unit = file.units[u];
    std::string where = name + ": unit " + std::to_string(u + 1) + ": ";
    Kind kind;
    bool special = false;
    switch (unit.role) {
      case snns::UnitRole::Input: kind = Kind::Input; break;
      case snns::UnitRole::SpecialInput: kind = Kind::Input; special = true; break;
      case snns::UnitRole::Hidden: kind = Kind::Hidden; break;
      case snns::UnitRole::Output: kind = Kind::Output; break;
      case snns::UnitRole::SpecialOutput: kind = Kind::Output; special = true; break;
      case snns::UnitRole::SpecialHidden: kind = Kind::Context; break;
      default:
        throw std::runtime_error(where + "unit type '" + snns::role_code(unit.role) +
                                 "' not supported by the JE_ functions");
    }
    if (!unit.site_links.empty() || !unit.sites.empty())
      throw std::runtime_error(where + "units with sites are not supported by the JE_ functions");
    try {
      net.act_func.push_back(parse_act_func(unit.act_func));
      net.out_func.push_back(parse_out_func(unit.out_func));
    } catch (const std::runtime_error& e) {
      throw std::runtime_error(where + e.what());
    }
    net.kind.push_back(kind);
    net.special.push_back(special ? 1 : 0);
    net.bias.push_back(unit.bias);
    net.initial_act.push_back(unit.initial_act);
    net.file_act.push_back(unit.act);
    for (const snns::Link& link : unit.links) {
      if (link.source < 1 || link.source > n)
        throw std::runtime_error(where + "link from unit " + std::to_string(link.source) + " which does not exist");
      net.link_src.push_back(link.source - 1);
      net.weight.push_back(link.weight);
    }
    net.link_begin.push_back(static_cast<int>(net.link_src.size()));
    switch (kind) {
      case Kind::Input: net.inputs.push_back(u); break;
      case Kind::Output: net.outputs.push_back(u); break;
      case Kind::Context: net.contexts.push_back(u); break;
      case Kind::Hidden: break;
    }
  }
  Checker{net, file, name}.check();
  net.hidden = hidden_order(net);
  return net;
}

NetState Network::loaded_state() const {
  NetState state;
  state.act = file_act;
  state.out.resize(unit_count);
  for (int u = 0; u < unit_count; ++u) state.out[u] = output(out_func[u], file_act[u]);
  return state;
}

void Network::store(const NetState& state, snns::NetworkFile& file) const {
  // A net stored into another file's layout would write past its units or
  // under the wrong links: every unit must come from the file, and its links
  // must be the file unit's links in their order, some perhaps pruned.
  const int file_units = static_cast<int>(file.units.size());
  auto origin = [&](int u) { return file_unit.empty() ? u : file_unit[u]; };
  // Pruning also marks and unmarks units special (si, so).
  auto role = [&](int u) {
    switch (kind[u]) {
      case Kind::Input: return special[u] ? snns::UnitRole::SpecialInput : snns::UnitRole::Input;
      case Kind::Output: return special[u] ? snns::UnitRole::SpecialOutput : snns::UnitRole::Output;
      case Kind::Context: return snns::UnitRole::SpecialHidden;
      case Kind::Hidden: break;
    }
    return snns::UnitRole::Hidden;
  };
  bool same = file_unit.empty() ? file_units == unit_count : static_cast<int>(file_unit.size()) == unit_count;
  for (int u = 0; same && u < unit_count; ++u) same = origin(u) < file_units && (u == 0 || origin(u) > origin(u - 1));
  std::vector<snns::Unit> units;
  units.reserve(static_cast<size_t>(unit_count));
  for (int u = 0; same && u < unit_count; ++u) {
    snns::Unit unit = file.units[origin(u)];
    std::vector<snns::Link> links;
    int l = link_begin[u];
    for (const snns::Link& link : unit.links) {
      if (l == link_begin[u + 1] || link.source != origin(link_src[l]) + 1) continue;  // pruned
      links.push_back(link);
      links.back().source = link_src[l] + 1;
      links.back().weight = weight[l];
      ++l;
    }
    same = l == link_begin[u + 1];
    unit.links = std::move(links);
    unit.act = state.act[u];
    unit.initial_act = initial_act[u];
    unit.bias = bias[u];
    unit.role = role(u);
    units.push_back(std::move(unit));
  }
  if (!same) throw std::logic_error("Network::store: the file is not the one this net was made from");
  file.units = std::move(units);
}

void Network::remove_link(int l) {
  link_src.erase(link_src.begin() + l);
  weight.erase(weight.begin() + l);
  for (int u = unit_count; u >= 0 && link_begin[u] > l; --u) --link_begin[u];
}

void Network::remove_unit(int u) {
  if (file_unit.empty())
    for (int k = 0; k < unit_count; ++k) file_unit.push_back(k);
  std::vector<int> begin{0}, src;
  std::vector<float> w;
  for (int v = 0; v < unit_count; ++v) {
    if (v == u) continue;
    for (int l = link_begin[v]; l < link_begin[v + 1]; ++l) {
      if (link_src[l] == u) continue;
      src.push_back(link_src[l] > u ? link_src[l] - 1 : link_src[l]);
      w.push_back(weight[l]);
    }
    begin.push_back(static_cast<int>(src.size()));
  }
  link_begin = std::move(begin);
  link_src = std::move(src);
  weight = std::move(w);
  auto drop = [u](auto& per_unit) { per_unit.erase(per_unit.begin() + u); };
  drop(kind), drop(special), drop(act_func), drop(out_func), drop(bias), drop(initial_act), drop(file_act),
      drop(file_unit);
  --unit_count;
  for (std::vector<int>* list : {&inputs, &hidden, &outputs, &contexts}) {
    std::vector<int> kept;
    for (int v : *list)
      if (v != u) kept.push_back(v > u ? v - 1 : v);
    *list = std::move(kept);
  }
}

void Network::sort_hidden() { hidden = hidden_order(*this); }

void reset_contexts(const Network& net, NetState& state) {
  for (int c : net.contexts) {
    state.act[c] = net.initial_act[c];
    state.out[c] = output(net.out_func[c], state.act[c]);
  }
}

}  // namespace nets

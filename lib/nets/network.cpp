#include "lib/nets/network.h"

#include <stdexcept>
#include <utility>

namespace nets {
namespace {

constexpr std::pair<ActFunc, const char*> act_names[] = {
    {ActFunc::Logistic, "Act_Logistic"},
    {ActFunc::LogisticTbl, "Act_LogisticTbl"},
    {ActFunc::LogSym, "Act_LogSym"},
    {ActFunc::Elliott, "Act_Elliott"},
    {ActFunc::TanH, "Act_TanH"},
    {ActFunc::TanHXdiv2, "Act_TanH_Xdiv2"},
    {ActFunc::Identity, "Act_Identity"},
    {ActFunc::IdentityPlusBias, "Act_IdentityPlusBias"},
    {ActFunc::BSB, "Act_BSB"},
    {ActFunc::Sinus, "Act_Sinus"},
    {ActFunc::Exponential, "Act_Exponential"},
    {ActFunc::Softmax, "Act_Softmax"},
    {ActFunc::Signum, "Act_Signum"},
    {ActFunc::Signum0, "Act_Signum0"},
    {ActFunc::StepFunc, "Act_StepFunc"},
    {ActFunc::Perceptron, "Act_Perceptron"},
    {ActFunc::CCThresh, "Act_CC_Thresh"},
    {ActFunc::LessThan0, "Act_less_than_0"},
    {ActFunc::AtMost0, "Act_at_most_0"},
    {ActFunc::AtLeast1, "Act_at_least_1"},
    {ActFunc::AtLeast2, "Act_at_least_2"},
    {ActFunc::Exactly1, "Act_exactly_1"},
    {ActFunc::Product, "Act_Product"},
};

constexpr std::pair<OutFunc, const char*> out_names[] = {
    {OutFunc::Identity, "Out_Identity"},
    {OutFunc::Clip01, "Out_Clip_01"},
    {OutFunc::Clip11, "Out_Clip_11"},
    {OutFunc::Threshold05, "Out_Threshold05"},
};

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

  // The JE check and sort (ELMAN.md §1.3) short of building the lists.
  void je_check() const {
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
  // Topological_Order's sort (kr_topoSortFF), its checks in its order:
  // input units with incoming links, no inputs, then a depth-first search
  // backwards from every output unit in unit order, following the links in
  // memory order, that fails at the first cycle or output unit met again
  // (an output unit feeding another unit), no outputs, and last any unit the
  // searches did not reach (special units excepted; input units too must
  // lead to an output). Returns the hidden units in post-order.
  std::vector<int> feed_forward_sort() const {
    if (net.unit_count == 0) fail("network has no units");
    for (int u : net.inputs)
      if (net.link_begin[u] != net.link_begin[u + 1]) fail("input " + unit_text(u) + " has incoming links");
    if (net.inputs.empty()) fail("network has no input units");
    const int n = net.unit_count;
    std::vector<char> state(n, 0);  // 0 new, 1 on the search path, 2 done
    std::vector<int> hidden;
    std::vector<std::pair<int, int>> stack;  // unit, next link
    auto enter = [&](int u) {
      if (state[u] != 0) {
        if (net.kind[u] == Kind::Output) fail("output " + unit_text(u) + " has an outgoing link to " + reader_of(u));
        if (state[u] == 1) fail("network contains cycles: " + unit_text(u) + " lies on a loop");
        return;
      }
      state[u] = 1;
      stack.emplace_back(u, net.link_begin[u]);
    };
    for (int o : net.outputs) {
      enter(o);
      while (!stack.empty()) {
        auto& [u, next] = stack.back();
        if (next < net.link_begin[u + 1]) {
          enter(net.link_src[next++]);
        } else {
          state[u] = 2;
          if (net.kind[u] == Kind::Hidden) hidden.push_back(u);
          stack.pop_back();
        }
      }
    }
    if (net.outputs.empty()) fail("network has no output units");
    for (int u = 0; u < n; ++u)
      if (state[u] == 0 && !net.special[u])
        fail("network contains dead units: " + unit_text(u) + " does not lead to an output unit");
    return hidden;
  }

  // The first unit (in unit order) with a link from u.
  std::string reader_of(int u) const {
    for (int r = 0; r < net.unit_count; ++r)
      for (int l = net.link_begin[r]; l < net.link_begin[r + 1]; ++l)
        if (net.link_src[l] == u) return unit_text(r);
    return "another unit";
  }
};

// Hidden units in depth-first post-order from the outputs, contexts not
// entered (ELMAN.md §1.4).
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
  for (const auto& [f, n] : act_names)
    if (name == n) return f;
  throw std::runtime_error("activation function not supported: " + name);
}

OutFunc parse_out_func(const std::string& name) {
  for (const auto& [f, n] : out_names)
    if (name == n) return f;
  throw std::runtime_error("output function not supported: " + name);
}

const char* act_func_name(ActFunc f) {
  for (const auto& [g, n] : act_names)
    if (f == g) return n;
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
                                 "' not supported");
    }
    if (!unit.site_links.empty() || !unit.sites.empty())
      throw std::runtime_error(where + "units with sites are not supported");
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
  const Checker checker{net, file, name};
  if (net.contexts.empty()) {
    net.hidden = checker.feed_forward_sort();
  } else {
    checker.je_check();
    net.hidden = hidden_order(net);
  }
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

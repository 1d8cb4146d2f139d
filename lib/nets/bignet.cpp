#include "lib/nets/bignet.h"

#include <algorithm>
#include <stdexcept>

namespace nets {
namespace {

struct Layer {
  int first = 0;  // 0-based index of its first unit
  int size = 0;
  int columns = 1;
};

class Builder {
 public:
  snns::NetworkFile file;

  Layer add_layer(int size, int columns, snns::UnitRole role, const std::string& act, const std::string& prefix) {
    Layer layer{static_cast<int>(file.units.size()), size, columns};
    for (int j = 0; j < size; ++j) {
      snns::Unit unit;
      unit.name = prefix + std::to_string(j + 1);
      unit.role = role;
      unit.act_func = act;
      unit.out_func = "Out_Identity";
      file.units.push_back(unit);
    }
    return layer;
  }
  // Creation order; finish() turns it into memory order.
  void link(int src, int target) { file.units[target].links.push_back({src + 1, 0.0f}); }
  // The kernel puts each new link at the front of its target's list.
  snns::NetworkFile finish() {
    for (snns::Unit& u : file.units) std::reverse(u.links.begin(), u.links.end());
    return file;
  }
  void full(const Layer& s, const Layer& t) {
    for (int b = 0; b < t.size; ++b)
      for (int a = 0; a < s.size; ++a) link(s.first + a, t.first + b);
  }
  void one(const Layer& s, const Layer& t) {
    for (int j = 0; j < t.size; ++j) link(s.first + j, t.first + j);
  }
  void self(const Layer& t) {
    for (int j = 0; j < t.size; ++j) link(t.first + j, t.first + j);
  }
  void place(const Layer& layer, int x, int y, int columns) {
    for (int j = 0; j < layer.size; ++j) {
      snns::Unit& unit = file.units[layer.first + j];
      unit.x = static_cast<std::int16_t>(x + j % columns);
      unit.y = static_cast<std::int16_t>(y + j / columns);
      unit.z = 0;
    }
  }
};

void check_rows(const std::vector<int>& units, const std::vector<int>& columns, const char* column_word) {
  for (size_t k = 0; k < units.size(); ++k) {
    const std::string line = std::to_string(k + 1);
    if (units[k] <= 0) throw std::runtime_error("Number of units has to be greater than 0 in line " + line + "!");
    if (columns[k] <= 0)
      throw std::runtime_error(std::string("Number of ") + column_word + " has to be greater than 0 in line " + line + "!");
  }
}

}  // namespace

snns::NetworkFile make_bignet(const BignetOptions& o) {
  std::vector<int> columns = o.columns.empty() ? std::vector<int>(o.units.size(), 1) : o.columns;
  if (columns.size() != o.units.size()) throw std::runtime_error("one column count per layer is needed");
  const int layers = static_cast<int>(o.units.size());
  const int hidden_layers = layers - 2;
  if (o.jordan) {
    if (layers != 3) throw std::runtime_error("a Jordan net has exactly one hidden layer");
    if (o.output_context) throw std::runtime_error("a Jordan net has no output-context option");
  } else if (hidden_layers < 1 || hidden_layers > 8) {
    throw std::runtime_error("an Elman net has 1 to 8 hidden layers");
  }
  check_rows(o.units, columns, o.jordan ? "cols" : "columns");

  Builder b;
  if (!o.name.empty()) b.file.name = o.name;
  b.file.learning_function = "JE_BP";
  b.file.update_function = "JE_Order";
  using snns::UnitRole;
  if (o.jordan) {
    Layer in = b.add_layer(o.units[0], columns[0], UnitRole::Input, "Act_Identity", "inp");
    Layer hid = b.add_layer(o.units[1], columns[1], UnitRole::Hidden, o.hidden_act, "hid");
    Layer out = b.add_layer(o.units[2], columns[2], UnitRole::Output, o.output_act, "out");
    Layer con = b.add_layer(o.units[2], columns[2], UnitRole::SpecialHidden, "Act_Identity", "con");
    b.full(in, hid);
    b.full(hid, out);
    b.full(con, hid);
    b.one(out, con);
    b.self(con);
    const int ci = columns[0], ch = columns[1], co = columns[2];
    auto rows = [](int n, int c) { return (n + c - 1) / c; };
    b.place(in, 1, 1, ci);
    b.place(con, 3 + ci, 1 + std::max(rows(o.units[0], ci), rows(o.units[1], ch)), co);
    b.place(hid, 5 + ci + co, 1, ch);
    b.place(out, 9 + ci + ch + co, 1, co);
    return b.finish();
  }

  const int contexts = hidden_layers + (o.output_context ? 1 : 0);
  std::vector<Layer> forward;
  forward.push_back(b.add_layer(o.units[0], columns[0], UnitRole::Input, "Act_Identity", "inp"));
  for (int k = 1; k <= hidden_layers; ++k)
    forward.push_back(b.add_layer(o.units[k], columns[k], UnitRole::Hidden, o.hidden_act,
                                  hidden_layers == 1 ? "hid" : "hid" + std::to_string(k)));
  forward.push_back(b.add_layer(o.units[layers - 1], columns[layers - 1], UnitRole::Output, o.output_act, "out"));
  std::vector<Layer> context(contexts + 1);
  for (int k = 1; k <= contexts; ++k)
    context[k] = b.add_layer(o.units[k], columns[k], UnitRole::SpecialHidden, "Act_Identity",
                             contexts == 1 ? "con" : "con" + std::to_string(k));
  for (int k = 1; k < layers; ++k) b.full(forward[k - 1], forward[k]);
  for (int k = 1; k <= contexts; ++k) {
    b.full(context[k], forward[k]);
    b.one(forward[k], context[k]);
    b.self(context[k]);
  }
  std::vector<int> x(layers);
  x[0] = 1;
  for (int k = 1; k < layers; ++k) x[k] = x[k - 1] + columns[k - 1] + columns[k] + 4;
  int tallest = 0;
  for (int k = 0; k < layers; ++k) tallest = std::max(tallest, o.units[k] / columns[k]);
  for (int k = 0; k < layers; ++k) b.place(forward[k], x[k], 1, columns[k]);
  for (int k = 1; k <= contexts; ++k) b.place(context[k], x[k] - columns[k] - 2, 2 + tallest, columns[k]);
  return b.finish();
}

}  // namespace nets

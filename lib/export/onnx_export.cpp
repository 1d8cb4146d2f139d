#include "lib/export/onnx_export.h"

#include <algorithm>
#include <map>
#include <stdexcept>
#include <tuple>

#include <onnx/checker.h>
#include <onnx/onnx_pb.h>

#include "formats/number_text.h"
#include "lib/export/step_plan.h"
#include "project_version.h"

namespace netexport {
namespace {

using nets::ActFunc;
using nets::OutFunc;

constexpr int kOpset = 13;

class GraphBuilder {
 public:
  explicit GraphBuilder(onnx::GraphProto& graph) : graph_(graph) {}

  std::string node(const std::string& op, const std::vector<std::string>& inputs, const std::string& output = "") {
    onnx::NodeProto* n = graph_.add_node();
    n->set_op_type(op);
    n->set_name(op + "_" + std::to_string(graph_.node_size()));
    for (const std::string& i : inputs) n->add_input(i);
    const std::string out = output.empty() ? fresh(op) : output;
    n->add_output(out);
    last_ = n;
    return out;
  }
  // An int attribute of the node made last.
  void attribute(const std::string& name, std::int64_t value) {
    onnx::AttributeProto* a = last_->add_attribute();
    a->set_name(name);
    a->set_type(onnx::AttributeProto::INT);
    a->set_i(value);
  }

  std::string floats(const std::vector<float>& values, const std::vector<std::int64_t>& dims,
                     const std::string& name = "") {
    onnx::TensorProto* t = graph_.add_initializer();
    t->set_name(name.empty() ? fresh("const") : name);
    t->set_data_type(onnx::TensorProto::FLOAT);
    for (std::int64_t d : dims) t->add_dims(d);
    for (float v : values) t->add_float_data(v);
    return t->name();
  }
  std::string ints(const std::vector<std::int64_t>& values) {
    onnx::TensorProto* t = graph_.add_initializer();
    t->set_name(fresh("index"));
    t->set_data_type(onnx::TensorProto::INT64);
    t->add_dims(static_cast<std::int64_t>(values.size()));
    for (std::int64_t v : values) t->add_int64_data(v);
    return t->name();
  }
  std::string scalar(float v) { return floats({v}, {}); }

  // Gathers columns of a [1, n] tensor.
  std::string columns(const std::string& x, const std::vector<std::int64_t>& which) {
    std::string out = node("Gather", {x, ints(which)});
    attribute("axis", 1);
    return out;
  }

  std::string out_func(OutFunc f, const std::string& x) {
    switch (f) {
      case OutFunc::Identity: return x;
      case OutFunc::Clip01: return node("Clip", {x, scalar(0.0f), scalar(1.0f)});
      case OutFunc::Clip11: return node("Clip", {x, scalar(-1.0f), scalar(1.0f)});
      case OutFunc::Threshold05: return node("Where", {node("Less", {x, scalar(0.5f)}), scalar(0.0f), scalar(1.0f)});
    }
    return x;
  }

  // arith.h's activations: the same roundings, the double steps in double.
  std::string act_func(ActFunc f, const std::string& net, const std::vector<float>& bias) {
    if (f == ActFunc::Identity) return net;
    const std::string b = floats(bias, {1, static_cast<std::int64_t>(bias.size())});
    switch (f) {
      case ActFunc::TanH: return to_float(node("Tanh", {to_double(node("Add", {net, b}))}));
      case ActFunc::Logistic: {
        const std::string a = node("Sub", {node("Neg", {net}), b});
        const std::string ad = to_double(a);
        const std::string e =
            node("Where", {node("Greater", {ad, scalar_double(88.72)}), scalar(3.40282347e38f),
                           node("Where", {node("Less", {ad, scalar_double(-88.0)}), scalar(0.0f),
                                          to_float(node("Exp", {ad}))})});
        return to_float(node("Div", {scalar_double(1.0), node("Add", {scalar_double(1.0), to_double(e)})}));
      }
      default: break;  // Act_IdentityPlusBias (the others are refused: refuse_onnx_unsupported)
    }
    return node("Add", {net, b});
  }

  std::string to_double(const std::string& x) { return cast(x, onnx::TensorProto::DOUBLE); }
  std::string to_float(const std::string& x) { return cast(x, onnx::TensorProto::FLOAT); }
  std::string scalar_double(double v) {
    onnx::TensorProto* t = graph_.add_initializer();
    t->set_name(fresh("const"));
    t->set_data_type(onnx::TensorProto::DOUBLE);
    t->add_double_data(v);
    return t->name();
  }

 private:
  std::string fresh(const std::string& what) { return what + "_" + std::to_string(++count_); }
  std::string cast(const std::string& x, onnx::TensorProto::DataType to) {
    const std::string out = node("Cast", {x});
    attribute("to", to);
    return out;
  }

  onnx::GraphProto& graph_;
  onnx::NodeProto* last_ = nullptr;
  int count_ = 0;
};

void tensor_value(onnx::ValueInfoProto* v, const std::string& name, std::int64_t width, const std::string& doc) {
  v->set_name(name);
  v->set_doc_string(doc);
  onnx::TypeProto_Tensor* t = v->mutable_type()->mutable_tensor_type();
  t->set_elem_type(onnx::TensorProto::FLOAT);
  t->mutable_shape()->add_dim()->set_dim_value(1);
  t->mutable_shape()->add_dim()->set_dim_value(width);
}

// The step as layers: units whose sources are all known by level L - 1 are
// computed together at level L, one group per (level, act, out), from the row
// of every value known so far (inputs, state, a zero, earlier groups).
class StepGraph {
 public:
  StepGraph(const StepPlan& plan, GraphBuilder& b) : plan_(plan), b_(b) {}

  void build() {
    std::vector<std::string> parts;
    parts.push_back(input_values());
    parts.push_back("state_in");
    known_ = static_cast<int>(plan_.input_units.size() + plan_.contexts.size());
    zero_slot_ = known_++;
    parts.push_back(b_.floats({0.0f}, {1, 1}));
    row_ = concat(parts);

    std::vector<int> level(plan_.computed.size(), 0);
    int levels = 0;
    for (size_t i = 0; i < plan_.computed.size(); ++i) {
      for (const PlannedLink& l : plan_.computed[i].links)
        if (l.source.kind == Source::Kind::Computed) level[i] = std::max(level[i], level[l.source.index]);
      levels = std::max(levels, ++level[i]);
    }
    computed_slot_.assign(plan_.computed.size(), -1);
    for (int L = 1; L <= levels; ++L) {
      std::map<std::pair<ActFunc, OutFunc>, std::vector<int>> groups;
      for (size_t i = 0; i < plan_.computed.size(); ++i)
        if (level[i] == L) groups[{plan_.computed[i].act, plan_.computed[i].out}].push_back(static_cast<int>(i));
      std::vector<std::string> grown{row_};
      int width = known_;
      for (const auto& [funcs, members] : groups) {
        grown.push_back(layer(members, plan_.computed, funcs.first, funcs.second));
        for (int i : members) computed_slot_[i] = width++;
      }
      row_ = concat(grown);
      known_ = width;
    }
    std::vector<std::int64_t> outputs;
    for (int i : plan_.output_of) outputs.push_back(computed_slot_[i]);
    b_.node("Identity", {b_.columns(row_, outputs)}, "output");

    // The contexts, from the final row, all at once.
    std::map<std::pair<ActFunc, OutFunc>, std::vector<int>> groups;
    for (size_t k = 0; k < plan_.contexts.size(); ++k)
      groups[{plan_.contexts[k].act, plan_.contexts[k].out}].push_back(static_cast<int>(k));
    std::vector<std::string> parts_out;
    std::vector<std::int64_t> position(plan_.contexts.size());
    int width = 0;
    for (const auto& [funcs, members] : groups) {
      parts_out.push_back(layer(members, plan_.contexts, funcs.first, funcs.second));
      for (int k : members) position[k] = width++;
    }
    b_.node("Identity", {b_.columns(concat(parts_out), position)}, "state_out");
  }

 private:
  int slot(const Source& s) const {
    switch (s.kind) {
      case Source::Kind::Input: return s.index;
      case Source::Kind::Context: return static_cast<int>(plan_.input_units.size()) + s.index;
      case Source::Kind::Computed: break;
    }
    return computed_slot_[s.index];
  }

  // The inputs after their units' out functions.
  std::string input_values() {
    std::map<OutFunc, int> funcs;
    for (OutFunc f : plan_.input_out) funcs.emplace(f, 0);
    if (funcs.size() == 1) return b_.out_func(funcs.begin()->first, "input");
    std::vector<std::string> variants;
    const std::int64_t n = static_cast<std::int64_t>(plan_.input_out.size());
    for (auto& [f, offset] : funcs) {
      offset = static_cast<int>(variants.size() * n);
      variants.push_back(b_.out_func(f, "input"));
    }
    std::vector<std::int64_t> pick;
    for (std::int64_t k = 0; k < n; ++k) pick.push_back(funcs[plan_.input_out[k]] + k);
    return b_.columns(concat(variants), pick);
  }

  // The members' net inputs as the forward pass sums them, link by link in
  // float (ONNX Runtime's elementwise Mul and Add round as C does); a member
  // with fewer links adds 0 * 0 (the row's zero slot) for the rest.
  std::string layer(const std::vector<int>& members, const std::vector<PlannedUnit>& units, ActFunc act, OutFunc out) {
    const std::int64_t n = static_cast<std::int64_t>(members.size());
    size_t longest = 0;
    std::vector<float> bias;
    for (int m : members) {
      longest = std::max(longest, units[m].links.size());
      bias.push_back(units[m].bias);
    }
    std::string net = b_.floats(std::vector<float>(members.size(), 0.0f), {1, n});
    for (size_t j = 0; j < longest; ++j) {
      std::vector<std::int64_t> from;
      std::vector<float> weight;
      for (int m : members) {
        const bool has = j < units[m].links.size();
        from.push_back(has ? slot(units[m].links[j].source) : zero_slot_);
        weight.push_back(has ? units[m].links[j].weight : 0.0f);
      }
      net = b_.node("Add", {net, b_.node("Mul", {b_.floats(weight, {1, n}), b_.columns(row_, from)})});
    }
    return b_.out_func(out, b_.act_func(act, net, bias));
  }

  std::string concat(const std::vector<std::string>& parts) {
    if (parts.size() == 1) return parts.front();
    const std::string out = b_.node("Concat", parts);
    b_.attribute("axis", 1);
    return out;
  }

  const StepPlan& plan_;
  GraphBuilder& b_;
  std::string row_;
  int known_ = 0;
  int zero_slot_ = 0;
  std::vector<int> computed_slot_;
};

std::string state_text(const std::vector<float>& state) {
  std::string text;
  for (float v : state) text += (text.empty() ? "" : " ") + snns::printf_text("%.9g", v);
  return text;
}

// The activation functions this exporter writes; the net loads with more.
void refuse_onnx_unsupported(const nets::LoadedNet& net) {
  for (int u = 0; u < net.net.unit_count; ++u) {
    const ActFunc f = net.net.act_func[u];
    if (f != ActFunc::Logistic && f != ActFunc::TanH && f != ActFunc::Identity && f != ActFunc::IdentityPlusBias)
      throw std::runtime_error(net.name + ": unit " + std::to_string(u + 1) + ": " + nets::act_func_name(f) +
                               " cannot be exported (the ONNX export writes Act_Logistic, Act_TanH, Act_Identity and "
                               "Act_IdentityPlusBias)");
  }
}

}  // namespace

std::vector<ExportedFile> OnnxExporter::files(const nets::LoadedNet& net, const std::string& name) const {
  refuse_onnx_unsupported(net);
  const StepPlan plan = plan_step(net.net, unit_names(net.file), net.name);
  onnx::ModelProto model;
  model.set_ir_version(onnx::IR_VERSION);
  model.set_producer_name("elman-export");
  model.set_producer_version(PROJECT_VERSION_STRING);
  model.set_doc_string("One step of the Elman/Jordan net " + net.name +
                       " (SNNS JE_Order): feed state_out back as state_in; the first step's "
                       "state_in is the metadata entry initial_state (the .net file's contexts).");
  onnx::OperatorSetIdProto* opset = model.add_opset_import();
  opset->set_domain("");
  opset->set_version(kOpset);
  auto meta = [&](const std::string& key, const std::string& value) {
    onnx::StringStringEntryProto* e = model.add_metadata_props();
    e->set_key(key);
    e->set_value(value);
  };
  meta("initial_state", state_text(plan.context_reset));
  meta("source", net.name);

  onnx::GraphProto& graph = *model.mutable_graph();
  graph.set_name(name);
  const std::int64_t inputs = static_cast<std::int64_t>(plan.input_units.size());
  const std::int64_t contexts = static_cast<std::int64_t>(plan.contexts.size());
  const std::int64_t outputs = static_cast<std::int64_t>(plan.output_of.size());
  tensor_value(graph.add_input(), "input", inputs, "the input units' activations");
  tensor_value(graph.add_input(), "state_in",
               contexts, "the context units' outputs; at the first step the metadata entry initial_state");
  tensor_value(graph.add_output(), "output", outputs, "the output units' outputs");
  tensor_value(graph.add_output(), "state_out", contexts, "the context units' outputs after the step");
  GraphBuilder builder(graph);
  StepGraph(plan, builder).build();

  try {
    onnx::checker::check_model(model);
  } catch (const std::exception& e) {
    throw std::runtime_error(net.name + ": ONNX's checker refused the model: " + e.what());
  }
  std::string bytes;
  if (!model.SerializeToString(&bytes)) throw std::runtime_error(net.name + ": the ONNX model could not be serialised");
  return {{name + ".onnx", bytes}};
}

}  // namespace netexport

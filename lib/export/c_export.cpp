#include "lib/export/c_export.h"

#include <set>
#include <stdexcept>
#include <sstream>

#include "export_entry_text.h"
#include "formats/number_text.h"
#include "lib/export/step_plan.h"
#include "project_version.h"

namespace netexport {
namespace {

using nets::ActFunc;
using nets::OutFunc;

// A float as a C float literal that reads back as exactly this float.
std::string literal(float v) {
  std::string t = snns::printf_text("%.9g", v);
  if (t.find_first_of(".e") == std::string::npos) t += ".0";
  return t + "f";
}

// A comment may not contain "*/" (unit names are free text in a .net file).
std::string comment_safe(std::string text) {
  for (size_t p = text.find("*/"); p != std::string::npos; p = text.find("*/")) text.replace(p, 2, "* /");
  return text;
}

const char* act_helper(ActFunc f) {
  switch (f) {
    case ActFunc::Logistic: return "logistic";
    case ActFunc::TanH: return "tanh_act";
    default: break;  // no helper (Act_Identity, Act_IdentityPlusBias) or refused (refuse_c_unsupported)
  }
  return nullptr;
}

const char* out_helper(OutFunc f) {
  switch (f) {
    case OutFunc::Clip01: return "clip01";
    case OutFunc::Clip11: return "clip11";
    case OutFunc::Threshold05: return "threshold05";
    case OutFunc::Identity: break;
  }
  return nullptr;
}

// The helpers, each the C form of the function of lib/nets/arith.h it is
// named after; only those the net uses are written (unused static functions
// are warnings).
std::string helper_code(const std::string& name, const std::string& helper) {
  const std::string f = "static float " + name + "_" + helper;
  if (helper == "logistic")
    return "/* Act_Logistic: the exponential's limits are double constants and its\n"
           "   value is rounded to float before 1 + e is formed in double. */\n" +
           f + "(float net, float bias)\n{\n  float a = (-net) - bias;\n  float e;\n"
           "  if ((double)a > 88.72) e = 3.40282347e38f;\n  else if ((double)a < -88.0) e = 0.0f;\n"
           "  else e = (float)exp((double)a);\n  return (float)(1.0 / (1.0 + (double)e));\n}\n";
  if (helper == "tanh_act")
    return "/* Act_TanH: net + bias in float, tanh in double. */\n" + f +
           "(float net, float bias)\n{\n  return (float)tanh((double)(net + bias));\n}\n";
  if (helper == "clip01")
    return f + "(float a)\n{\n  float m = 0.0f < a ? a : 0.0f;\n  return m < 1.0f ? m : 1.0f;\n}\n";
  if (helper == "clip11")
    return f + "(float a)\n{\n  float m = -1.0f < a ? a : -1.0f;\n  return m < 1.0f ? m : 1.0f;\n}\n";
  return f + "(float a)\n{\n  return a < 0.5f ? 0.0f : 1.0f;\n}\n";
}

class Writer {
 public:
  Writer(const StepPlan& plan, const std::string& name) : plan_(plan), name_(name) {}

  std::string out_expr(OutFunc f, const std::string& a) {
    const char* h = out_helper(f);
    if (!h) return a;
    helpers_.insert(h);
    return name_ + "_" + h + "(" + a + ")";
  }

  std::string act_expr(const PlannedUnit& p) {
    switch (p.act) {
      case ActFunc::Identity: return "net";
      case ActFunc::IdentityPlusBias: return "net + " + literal(p.bias);
      default: break;  // Act_Logistic, Act_TanH: a helper
    }
    const char* h = act_helper(p.act);
    helpers_.insert(h);
    return name_ + "_" + h + "(net, " + literal(p.bias) + ")";
  }

  static std::string value(const Source& s) { return "u[" + std::to_string(s.unit) + "]"; }

  // net = the sum of the unit's links in the forward pass's order.
  void net_input(std::ostream& o, const PlannedUnit& p) {
    o << "\n  /* unit " << p.unit + 1 << " (" << comment_safe(plan_.unit_names[p.unit]) << "), "
      << nets::act_func_name(p.act) << " */\n  net = 0.0f;\n";
    for (const PlannedLink& l : p.links) o << "  net = net + " << literal(l.weight) << " * " << value(l.source) << ";\n";
  }

  std::string step_body() {
    std::ostringstream o;
    o << "  float u[" << plan_.unit_count << "]; /* unit outputs: u[i] is unit i + 1 of the .net file */\n"
      << "  float next[" << plan_.contexts.size() << "];\n  float net;\n\n";
    for (size_t k = 0; k < plan_.input_units.size(); ++k)
      o << "  u[" << plan_.input_units[k] << "] = " << out_expr(plan_.input_out[k], "in[" + std::to_string(k) + "]")
        << ";\n";
    for (size_t k = 0; k < plan_.contexts.size(); ++k)
      o << "  u[" << plan_.contexts[k].unit << "] = s->context[" << k << "];\n";
    for (const PlannedUnit& p : plan_.computed) {
      net_input(o, p);
      o << "  u[" << p.unit << "] = " << out_expr(p.out, act_expr(p)) << ";\n";
    }
    o << "\n  /* The contexts change together, after every other unit. */";
    for (size_t k = 0; k < plan_.contexts.size(); ++k) {
      net_input(o, plan_.contexts[k]);
      o << "  next[" << k << "] = " << act_expr(plan_.contexts[k]) << ";\n";
    }
    o << "\n";
    for (size_t k = 0; k < plan_.contexts.size(); ++k)
      o << "  s->context[" << k << "] = " << out_expr(plan_.contexts[k].out, "next[" + std::to_string(k) + "]")
        << ";\n";
    for (size_t k = 0; k < plan_.output_of.size(); ++k)
      o << "  out[" << k << "] = u[" << plan_.computed[plan_.output_of[k]].unit << "];\n";
    return o.str();
  }

  std::string helpers() const {
    std::string text;
    for (const char* h : {"logistic", "tanh_act", "clip01", "clip11", "threshold05"})
      if (helpers_.count(h)) text += helper_code(name_, h) + "\n";
    return text;
  }

 private:
  const StepPlan& plan_;
  std::string name_;
  std::set<std::string> helpers_;
};

std::string header(const StepPlan& plan, const std::string& name, const std::string& source) {
  const std::string guard = name + "_H_INCLUDED";
  std::ostringstream o;
  o << "/* " << name << ": an Elman/Jordan net exported by elman-export " << PROJECT_VERSION_STRING << " from "
    << comment_safe(source) << ".\n"
    << " *\n"
    << " * One " << name << "_state per robot (or per sequence): " << name << "_reset puts the\n"
    << " * contexts to the .net file's activations, " << name << "_step applies the net\n"
    << " * once (SNNS's JE_Order: hidden and output units, then every context).\n"
    << " * Nothing global changes and nothing is allocated: any number of states, in\n"
    << " * any number of threads.\n"
    << " *\n"
    << " * Bit for bit the outputs of elman-test --outputs and of ode-runner's net,\n"
    << " * when compiled as C99 or C++ (e.g. cc -std=c99 -O2 -ffp-contract=off, link\n"
    << " * with -lm) for IEEE-754 float and double with FLT_EVAL_METHOD 0 (x86-64 SSE,\n"
    << " * AArch64), with the same libm's exp and tanh. Each line of " << name << ".c is one\n"
    << " * float operation in the order SNNS does them. What breaks the promise:\n"
    << " * - contracting a * b + c into one fused multiply-add (-ffp-contract=fast,\n"
    << " *   the default of gcc's GNU modes and of some compilers on FMA hardware);\n"
    << " * - -ffast-math or -Ofast (reordered sums, flushed subnormals);\n"
    << " * - x87 arithmetic (-m32 without -mfpmath=sse: FLT_EVAL_METHOD 2);\n"
    << " * - another libm (exp and tanh may differ in their last bit).\n"
    << " * Without them the outputs differ by a few units in the last place, and the\n"
    << " * difference can grow along a sequence through the contexts.\n"
    << " */\n"
    << "#ifndef " << guard << "\n#define " << guard << "\n\n"
    << kExportEntryText << "\n"
    << "#ifdef __cplusplus\nextern \"C\" {\n#endif\n\n"
    << "enum { " << name << "_INPUTS = " << plan.input_units.size() << ", " << name
    << "_OUTPUTS = " << plan.output_of.size() << ", " << name << "_CONTEXTS = " << plan.contexts.size() << " };\n\n"
    << "/* Everything that carries over from one step to the next: the context\n"
    << "   units' outputs, in the .net file's unit order. */\n"
    << "typedef struct {\n  float context[" << name << "_CONTEXTS];\n} " << name << "_state;\n\n"
    << "void " << name << "_reset(" << name << "_state *s);\n"
    << "void " << name << "_step(" << name << "_state *s, const float in[" << name << "_INPUTS], float out[" << name
    << "_OUTPUTS]);\n\n"
    << "/* For hosts that load the net at run time (abi_version 1). */\n"
    << "extern const elman_export_entry " << name << "_entry;\n\n"
    << "#ifdef __cplusplus\n}\n#endif\n\n#endif\n";
  return o.str();
}

std::string source_file(const StepPlan& plan, const std::string& name) {
  Writer w(plan, name);
  const std::string body = w.step_body();
  std::ostringstream o;
  o << "/* " << name << ".c: see " << name << ".h for how to compile it. */\n"
    << "#include \"" << name << ".h\"\n\n#include <math.h>\n\n"
    << w.helpers()
    << "void " << name << "_reset(" << name << "_state *s)\n{\n";
  for (size_t k = 0; k < plan.contexts.size(); ++k)
    o << "  s->context[" << k << "] = " << literal(plan.context_reset[k]) << "; /* unit " << plan.contexts[k].unit + 1
      << " */\n";
  o << "}\n\n"
    << "void " << name << "_step(" << name << "_state *s, const float in[" << name << "_INPUTS], float out[" << name
    << "_OUTPUTS])\n{\n"
    << body << "}\n\n"
    << "static void " << name << "_reset_entry(void *s)\n{\n  " << name << "_reset((" << name << "_state *)s);\n}\n\n"
    << "static void " << name << "_step_entry(void *s, const float *in, float *out)\n{\n  " << name << "_step(("
    << name << "_state *)s, in, out);\n}\n\n"
    << "const elman_export_entry " << name << "_entry = {1, " << name << "_INPUTS, " << name << "_OUTPUTS, sizeof("
    << name << "_state), " << name << "_reset_entry, " << name << "_step_entry};\n";
  return o.str();
}

// The activation functions this exporter writes; the net loads with more.
void refuse_c_unsupported(const nets::LoadedNet& net) {
  for (int u = 0; u < net.net.unit_count; ++u) {
    const ActFunc f = net.net.act_func[u];
    if (f != ActFunc::Logistic && f != ActFunc::TanH && f != ActFunc::Identity && f != ActFunc::IdentityPlusBias)
      throw std::runtime_error(net.name + ": unit " + std::to_string(u + 1) + ": " + nets::act_func_name(f) +
                               " cannot be exported (the C export writes Act_Logistic, Act_TanH, Act_Identity and "
                               "Act_IdentityPlusBias)");
  }
}

}  // namespace

std::vector<ExportedFile> CExporter::files(const nets::LoadedNet& net, const std::string& name) const {
  refuse_c_unsupported(net);
  const StepPlan plan = plan_step(net.net, unit_names(net.file), net.name);
  return {{name + ".h", header(plan, name, net.name)}, {name + ".c", source_file(plan, name)}};
}

}  // namespace netexport

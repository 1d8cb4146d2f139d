#include "lib/nets/pattern_data.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <stdexcept>

namespace nets {

namespace {

// One side (input or output) of the scheme: window size and step per
// variable dimension.
struct Windows {
  std::vector<int> size;
  std::vector<int> step;
};

// Window positions per dimension for a pattern of sizes `dims` (SNNS's
// kr_np_gen_sub_pos: (dim − size + step) / step), or an empty vector when a
// window does not fit.
std::vector<int> positions(const std::vector<int>& dims, const Windows& w) {
  std::vector<int> n(dims.size());
  for (size_t d = 0; d < dims.size(); ++d) {
    if (w.size[d] > dims[d]) return {};
    n[d] = (dims[d] - w.size[d] + w.step[d]) / w.step[d];
  }
  return n;
}

// Saturates at INT_MAX, so an absurd scheme fails the size checks instead of overflowing.
int product(const std::vector<int>& v) {
  std::int64_t p = 1;
  for (int x : v) p = std::min<std::int64_t>(p * x, std::numeric_limits<int>::max());
  return static_cast<int>(p);
}

// Appends the values of window number `k` (0-based, last dimension fastest;
// SNNS wraps k around the number of positions) of one pattern part: `fixed`
// values per position, `dims` its sizes.
void append_window(std::vector<float>& out, const std::vector<float>& values, int fixed, const std::vector<int>& dims,
                   const Windows& w, const std::vector<int>& n, int k) {
  const int dim = static_cast<int>(dims.size());
  std::vector<int> start(dim);
  k %= product(n);
  for (int d = dim - 1; d >= 0; --d) {
    start[d] = (k % n[d]) * w.step[d];
    k /= n[d];
  }
  // Every position of the window, row-major, the fixed values innermost.
  std::vector<int> c(dim, 0);
  const int cells = product(w.size);
  for (int cell = 0; cell < cells; ++cell) {
    size_t offset = 0;
    for (int d = 0; d < dim; ++d) offset = offset * dims[d] + start[d] + c[d];
    offset *= fixed;
    out.insert(out.end(), values.begin() + offset, values.begin() + offset + fixed);
    for (int d = dim - 1; d >= 0; --d) {
      if (++c[d] < w.size[d]) break;
      c[d] = 0;
    }
  }
}

std::string dims_text(const std::vector<int>& v) {
  std::string s = "[";
  for (int x : v) s += " " + std::to_string(x);
  return s + " ]";
}

// The scheme for `set`, checked against its number of dimensions.
void scheme(const snns::PatternSet& set, const SubPatternOptions& options, const std::string& name, Windows& in,
            Windows& out) {
  const size_t k_in = set.max_input_dims.size();
  const size_t k_out = set.max_output_dims.size();
  // SNNS sets as many output dimensions as the input has
  // (kr_np_DefineSubPatternOrdering copies input_dim entries for both).
  if (k_out > k_in)
    throw std::runtime_error(name + ": the output has more variable dimensions than the input; SNNS cannot cut it");
  std::vector<SubPatternDimension> dims = options.dimensions;
  if (dims.empty() && k_in > 0) {
    if (k_out != k_in)
      throw std::runtime_error(name + ": variable-size input without variable-size output needs a sub-pattern scheme");
    const snns::Pattern& first = set.patterns.front();
    for (size_t d = 0; d < k_in; ++d) {
      SubPatternDimension sd;
      sd.input_size = first.input_dims[d] - first.output_dims[d] + 1;
      if (sd.input_size < 1)
        throw std::runtime_error(name + ": pattern 1's output " + dims_text(first.output_dims) +
                                 " is larger than its input " + dims_text(first.input_dims) +
                                 "; no default sub-pattern scheme");
      dims.push_back(sd);
    }
  }
  if (dims.size() != k_in)
    throw std::runtime_error(name + ": the sub-pattern scheme has " + std::to_string(dims.size()) +
                             " dimensions, the patterns have " + std::to_string(k_in) + " variable dimensions");
  for (size_t d = 0; d < dims.size(); ++d) {
    const SubPatternDimension& sd = dims[d];
    if (sd.input_size < 1 || sd.input_step < 1 || (d < k_out && (sd.output_size < 1 || sd.output_step < 1)))
      throw std::runtime_error(name + ": sub-pattern sizes and steps must be at least 1 (dimension " +
                               std::to_string(d + 1) + ")");
    in.size.push_back(sd.input_size);
    in.step.push_back(sd.input_step);
    if (d < k_out) {
      out.size.push_back(sd.output_size);
      out.step.push_back(sd.output_step);
    }
  }
}

}  // namespace

std::vector<int> chunk_walk(const std::vector<PatternClass>& classes, int global_chunks) {
  int chunk_size = 0;
  for (const PatternClass& c : classes) chunk_size += c.chunk_amount;
  std::vector<int> walk;
  if (chunk_size == 0) return walk;
  const size_t n = classes.size();
  std::vector<int> base(n), count(n), within(n);
  for (size_t i = 0; i < n; ++i) base[i] = classes[i].chunk_amount > 0 ? chunk_size / classes[i].chunk_amount : 0;
  for (int chunk = 0; chunk < global_chunks; ++chunk) {
    for (size_t i = 0; i < n; ++i) {
      count[i] = base[i];
      within[i] = 0;
    }
    // Every chunk starts again at the first class.
    int left = chunk_size;
    for (size_t i = 0; left > 0; i = (i + 1) % n) {
      if (within[i] < classes[i].chunk_amount && --count[i] == 0) {
        walk.push_back(static_cast<int>(i));
        count[i] = base[i];
        ++within[i];
        --left;
      }
    }
  }
  return walk;
}

SubPatternOptions SubPatternOptions::from_snns(const std::vector<int>& args) {
  if (args.size() != 4 && args.size() != 8)
    throw std::runtime_error("setSubPattern takes 4 values per variable dimension (1 or 2 dimensions), not " +
                             std::to_string(args.size()));
  SubPatternOptions options;
  for (size_t i = 0; i < args.size(); i += 4) options.dimensions.push_back({args[i], args[i + 1], args[i + 2], args[i + 3]});
  return options;
}

namespace {
// What cutting may make beyond the file's own values: 2^26 floats (256 MiB),
// far beyond any SNNS pattern set's sub-patterns, well within memory.
constexpr std::int64_t kMaxCutValues = std::int64_t{1} << 26;
}  // namespace

PatternData PatternData::from_set(const snns::PatternSet& set, const std::string& name,
                                  const SubPatternOptions& options) {
  if (!set.remap_function.empty() && set.remap_function != "None")
    throw std::runtime_error(name + ": remap function " + set.remap_function + " is not supported");
  const int physical = static_cast<int>(set.patterns.size());
  PatternData data;
  if (physical == 0) {
    data.pattern_begin.push_back(0);
    return data;
  }
  Windows in, out;
  scheme(set, options, name, in, out);
  std::int64_t file_values = 0;
  for (const snns::Pattern& pattern : set.patterns) file_values += pattern.input.size() + pattern.output.size();
  const std::int64_t kMaxValues = std::max(kMaxCutValues, file_values);
  const std::int64_t in_values = static_cast<std::int64_t>(set.input_units) * product(in.size);
  const std::int64_t out_values = static_cast<std::int64_t>(set.output_units) * product(out.size);
  if (in_values + out_values > kMaxValues)
    throw std::runtime_error(name + ": sub-pattern windows " + dims_text(in.size) + " -> " + dims_text(out.size) +
                             " are too large");
  data.inputs = static_cast<int>(in_values);
  data.outputs = static_cast<int>(out_values);

  // Classes in SNNS's order; with redistribution, how many chunks an epoch
  // has: enough for the class that needs most (kr_np_ValidateInfo).
  const std::vector<std::string> names = set.class_names();
  data.redistribution = !set.class_redistribution.empty();
  for (size_t c = 0; c < names.size(); ++c) {
    PatternClass pc;
    pc.name = names[c];
    for (int p = 0; p < physical; ++p)
      if (set.patterns[p].class_name == names[c]) pc.members.push_back(p);
    pc.chunk_amount = data.redistribution ? set.class_redistribution[c] : static_cast<int>(pc.members.size());
    if (pc.chunk_amount > 0) {
      const int chunks = (static_cast<int>(pc.members.size()) - 1) / pc.chunk_amount + 1;
      if (chunks > data.global_chunks) data.global_chunks = chunks;
    }
    data.classes.push_back(std::move(pc));
  }
  std::vector<int> sequence;
  if (data.redistribution) {
    // Each chunk takes every class's amount: the epoch's length is known
    // before it is walked, and bounded like the cut below.
    std::int64_t length = 0;
    for (const PatternClass& pc : data.classes) length += pc.chunk_amount;
    length *= data.global_chunks;
    if (length * std::max(1, data.inputs + data.outputs) > kMaxValues)
      throw std::runtime_error(name + ": class redistribution makes an epoch of " + std::to_string(length) +
                               " patterns, more than " + std::to_string(kMaxValues) + " values");
    // Unshuffled, a class's chunk list is its patterns in file order, over and over.
    std::vector<size_t> taken(data.classes.size(), 0);
    for (int c : chunk_walk(data.classes, data.global_chunks)) {
      const std::vector<int>& m = data.classes[c].members;
      sequence.push_back(m[taken[c]++ % m.size()]);
    }
  } else {
    for (int p = 0; p < physical; ++p) sequence.push_back(p);
  }

  // Each file pattern cut once; the virtual sequence refers to the cuts.
  std::vector<std::vector<float>> cut_in(physical), cut_out(physical);
  std::vector<int> subs(physical);
  std::int64_t cut_values = 0;
  for (int p = 0; p < physical; ++p) {
    const snns::Pattern& pattern = set.patterns[p];
    const std::string which = name + ": pattern " + std::to_string(p + 1);
    for (float v : pattern.input)
      if (!std::isfinite(v)) throw std::runtime_error(which + ": input value is not a finite number");
    for (float v : pattern.output)
      if (!std::isfinite(v)) throw std::runtime_error(which + ": output value is not a finite number");
    if (pattern.input_dims.size() != in.size.size() || pattern.output_dims.size() != set.max_output_dims.size() ||
        static_cast<int>(pattern.input.size()) != set.input_units * product(pattern.input_dims) ||
        static_cast<int>(pattern.output.size()) != set.output_units * product(pattern.output_dims))
      throw std::runtime_error(which + " does not have the set's sizes");
    const std::vector<int> n_in = positions(pattern.input_dims, in);
    const std::vector<int> n_out = positions(pattern.output_dims, out);
    if (n_in.empty() && !in.size.empty())
      throw std::runtime_error(which + ": input window " + dims_text(in.size) + " larger than the pattern " +
                               dims_text(pattern.input_dims));
    if (n_out.empty() && !out.size.empty())
      throw std::runtime_error(which + ": output window " + dims_text(out.size) + " larger than the pattern " +
                               dims_text(pattern.output_dims));
    subs[p] = product(n_in);
    // The windows overlap, so the cut can be far larger than the file: a
    // scheme that would not fit in memory is refused before it is cut.
    cut_values += static_cast<std::int64_t>(subs[p]) * (static_cast<std::int64_t>(data.inputs) + data.outputs);
    if (cut_values > kMaxValues)
      throw std::runtime_error(which + ": the sub-pattern scheme cuts more than " + std::to_string(kMaxValues) +
                               " values from the set (windows " + dims_text(in.size) + " -> " + dims_text(out.size) +
                               ")");
    for (int s = 0; s < subs[p]; ++s) {
      append_window(cut_in[p], pattern.input, set.input_units, pattern.input_dims, in, n_in, s);
      append_window(cut_out[p], pattern.output, set.output_units, pattern.output_dims, out, n_out, s);
    }
  }

  std::int64_t sequence_values = 0;
  for (int p : sequence) sequence_values += static_cast<std::int64_t>(subs[p]) * (data.inputs + data.outputs);
  if (sequence_values > kMaxValues)
    throw std::runtime_error(name + ": class redistribution repeats the patterns to more than " +
                             std::to_string(kMaxValues) + " values");
  data.patterns = static_cast<int>(sequence.size());
  data.first_virtual.assign(physical, -1);
  data.pattern_begin.push_back(0);
  for (int v = 0; v < data.patterns; ++v) {
    const int p = sequence[v];
    if (data.first_virtual[p] < 0) data.first_virtual[p] = v;
    data.input.insert(data.input.end(), cut_in[p].begin(), cut_in[p].end());
    data.target.insert(data.target.end(), cut_out[p].begin(), cut_out[p].end());
    for (int s = 0; s < subs[p]; ++s) {
      data.pattern_no.push_back(p + 1);
      data.sub_no.push_back(s + 1);
    }
    data.pattern_begin.push_back(data.pattern_begin.back() + subs[p]);
  }
  data.count = data.pattern_begin.back();
  return data;
}

void check_fits(const Network& net, const PatternData& patterns, const std::string& name) {
  if (patterns.inputs != static_cast<int>(net.inputs.size()) ||
      patterns.outputs != static_cast<int>(net.outputs.size()))
    throw std::runtime_error(name + ": patterns have " + std::to_string(patterns.inputs) + " inputs and " +
                             std::to_string(patterns.outputs) + " outputs, the net has " +
                             std::to_string(net.inputs.size()) + " input and " + std::to_string(net.outputs.size()) +
                             " output units");
  if (patterns.count == 0) throw std::runtime_error(name + ": no patterns");
}

}  // namespace nets

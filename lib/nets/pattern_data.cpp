#include "lib/nets/pattern_data.h"

#include <cmath>
#include <stdexcept>

namespace nets {

PatternData PatternData::from_set(const snns::PatternSet& set, const std::string& name) {
  if (!set.max_input_dims.empty() || !set.max_output_dims.empty())
    throw std::runtime_error(name + ": variable-size patterns are not supported by the JE_ functions");
  PatternData data;
  data.inputs = set.input_units;
  data.outputs = set.output_units;
  data.count = static_cast<int>(set.patterns.size());
  data.input.reserve(static_cast<size_t>(data.count) * data.inputs);
  data.target.reserve(static_cast<size_t>(data.count) * data.outputs);
  for (int p = 0; p < data.count; ++p) {
    const snns::Pattern& pattern = set.patterns[p];
    if (static_cast<int>(pattern.input.size()) != data.inputs ||
        static_cast<int>(pattern.output.size()) != data.outputs)
      throw std::runtime_error(name + ": pattern " + std::to_string(p + 1) + " does not have " +
                               std::to_string(data.inputs) + " inputs and " + std::to_string(data.outputs) +
                               " outputs");
    for (float v : pattern.input)
      if (!std::isfinite(v))
        throw std::runtime_error(name + ": pattern " + std::to_string(p + 1) + ": input value is not a finite number");
    for (float v : pattern.output)
      if (!std::isfinite(v))
        throw std::runtime_error(name + ": pattern " + std::to_string(p + 1) + ": output value is not a finite number");
    data.input.insert(data.input.end(), pattern.input.begin(), pattern.input.end());
    data.target.insert(data.target.end(), pattern.output.begin(), pattern.output.end());
  }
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

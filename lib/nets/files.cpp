#include "lib/nets/files.h"

#include "formats/error.h"
#include "formats/pattern_file.h"
#include "formats/timestamp.h"

namespace nets {

LoadedNet load_net(const std::string& text, const std::string& name) {
  LoadedNet loaded;
  loaded.name = name;
  loaded.file = snns::read_network_file(text, name);
  loaded.net = Network::from_file(loaded.file, name);
  return loaded;
}

PatternData load_patterns(const std::string& text, const std::string& name, const SubPatternOptions& sub_patterns) {
  return PatternData::from_set(snns::read_pattern_file(text, name), name, sub_patterns);
}

namespace {

// A function named in the net file, refused where the file names it.
[[noreturn]] void refuse_in_file(const LoadedNet& loaded, const snns::SourceSpot& at, const std::string& name,
                                 const std::runtime_error& why) {
  if (at.line == 0) throw std::runtime_error(loaded.name + ": " + why.what());
  throw snns::FileError(loaded.name, at.line, why.what(), name, at.column, at.text);
}

}  // namespace

std::unique_ptr<LearningFunction> learning_function_for(const LoadedNet& loaded, const std::string& requested,
                                                        const std::vector<float>& params,
                                                        const LearningSetup& setup) {
  if (!requested.empty()) return make_learning_function(requested, params, setup);
  try {
    return make_learning_function(loaded.file.learning_function, params, setup);
  } catch (const std::runtime_error& e) {
    refuse_in_file(loaded, loaded.file.learning_function_at, loaded.file.learning_function, e);
  }
}

UpdateFunction update_function_for(const LoadedNet& loaded, const std::string& requested) {
  if (!requested.empty()) {
    const UpdateFunction f = UpdateFunction::from_snns(requested);
    NetUpdate(loaded.net, f);  // throws where the net cannot run it
    return f;
  }
  try {
    const UpdateFunction f = update_function_for(loaded.net, loaded.file.update_function, "");
    NetUpdate(loaded.net, f);
    return f;
  } catch (const std::runtime_error& e) {
    refuse_in_file(loaded, loaded.file.update_function_at, loaded.file.update_function, e);
  }
}

std::string net_text(const LoadedNet& loaded, const Network& net, const NetState& state) {
  snns::NetworkFile file = loaded.file;
  net.store(state, file);
  return snns::write_network_file(file, snns::generated_at_now());
}

}  // namespace nets

#include "lib/nets/files.h"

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

std::string net_text(const LoadedNet& loaded, const Network& net, const NetState& state) {
  snns::NetworkFile file = loaded.file;
  net.store(state, file);
  return snns::write_network_file(file, snns::generated_at_now());
}

}  // namespace nets

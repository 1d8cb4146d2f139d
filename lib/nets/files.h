#pragma once
// Reading nets and patterns for the tools: the file model, plus the checked
// Elman view of it.
#include <string>

#include "formats/network_file.h"
#include "lib/nets/learning_function.h"
#include "lib/nets/network.h"
#include "lib/nets/order.h"
#include "lib/nets/training.h"

namespace nets {

// `net` is the file's net as read, before any training: a trainer works on a
// copy of it, so after training `net` no longer describes the trained net.
// The trained net is saved with net_text, which takes everything else (names,
// positions, functions) from `file`.
struct LoadedNet {
  std::string name;  // for messages
  snns::NetworkFile file;
  Network net;
};

// `text` is the file's content, `name` its name for messages.
LoadedNet load_net(const std::string& text, const std::string& name);
// `sub_patterns`: how variable-size patterns are cut (setSubPattern).
PatternData load_patterns(const std::string& text, const std::string& name, const SubPatternOptions& sub_patterns = {});

// The learning function a tool uses: `requested` (an SNNS name) if not
// empty, else the net file's, as after loadNet. One the file names that we
// do not support is refused at its header line (snns::FileError).
std::unique_ptr<LearningFunction> learning_function_for(const LoadedNet& loaded, const std::string& requested,
                                                        const std::vector<float>& params,
                                                        const LearningSetup& setup = {});
// Likewise the update function (update_function_for in order.h), refused
// where the net cannot run it.
UpdateFunction update_function_for(const LoadedNet& loaded, const std::string& requested);

// The net file for `net` in `state`, as SNNS's saveNet writes it.
std::string net_text(const LoadedNet& loaded, const Network& net, const NetState& state);

}  // namespace nets

#pragma once
// snns-batch --help's description of the language (and so its man page).
#include <string>
#include <vector>

namespace batch {

// The language, then `calls` (one signature a line) and `refused` (the
// calls batchman has that stop a program here, with why), then where this
// interpreter departs from batchman on purpose.
std::string help_text(const std::vector<std::string>& calls, const std::vector<std::string>& refused);

}  // namespace batch

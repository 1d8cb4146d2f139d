#pragma once
#include <string>

namespace snns {

// The 24-character ctime() text SNNS puts after "generated at " (local time,
// no newline). When SOURCE_DATE_EPOCH is set it is used instead of the clock,
// so that a run can be repeated byte for byte (the reproducible-builds
// convention).
std::string generated_at_now();

}  // namespace snns

#pragma once
// One table from the parts of a sweep (jobs run anywhere, in any order): a
// manifest whose first column is "part" names each job's TSV file, and its
// other columns are the labels the part's rows get. The merged table has the
// parts' header once, then the labels' names; every part's rows in the
// manifest's order, each with its labels. The column wall_seconds (how long
// a walk took on its machine) is left out, so that the same jobs give the
// same table, byte for byte, on any machine.
#include <functional>
#include <optional>
#include <string>

#include "lib/stats/table.h"

namespace stats {

// `read_part` gives a part's text by its manifest name, nullopt when it is
// missing. Throws TableError for a manifest without "part" first or without
// rows, a missing part, one with another header than the first or no rows.
std::string merge_sweep(const Table& manifest,
                        const std::function<std::optional<std::string>(const std::string& part)>& read_part);

}  // namespace stats

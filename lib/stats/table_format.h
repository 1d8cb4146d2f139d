#pragma once
// A table's rows through a printf-like format, so that scripts print table
// cells without parsing them (tsv-select --format).
#include <string>

#include "lib/stats/table.h"

namespace stats {

// Each row once through `format`, a line each: %s takes the next cell as
// text, %d %i %f %e %g (with flags, width and precision) as a number; %%
// is "%", \t a tab, \n a line break, \\ a backslash. Throws
// std::invalid_argument for a format whose conversions do not take every
// column exactly once, TableError for a cell that is not a number where one
// is asked for.
std::string format_rows(const Table& table, const std::string& format);

}  // namespace stats

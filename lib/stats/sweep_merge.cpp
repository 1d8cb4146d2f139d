#include "lib/stats/sweep_merge.h"

#include <vector>

namespace stats {

std::string merge_sweep(const Table& manifest,
                        const std::function<std::optional<std::string>(const std::string& part)>& read_part) {
  const std::vector<std::string>& head = manifest.header();
  if (head.front() != "part") throw TableError(manifest.file(), 1, "the first column must be \"part\"", head.front());
  if (manifest.rows() == 0) throw TableError(manifest.file(), 1, "no parts");
  std::string out, header, first;
  std::vector<bool> keep;
  auto joined = [&keep](const std::vector<std::string>& cells) {
    std::string text;
    for (std::size_t i = 0; i < cells.size(); ++i)
      if (keep[i]) text += (text.empty() ? "" : "\t") + cells[i];
    return text;
  };
  for (std::size_t r = 0; r < manifest.rows(); ++r) {
    const std::string& part = manifest.cell(r, 0);
    std::string labels;
    for (std::size_t c = 1; c < head.size(); ++c) labels += "\t" + manifest.cell(r, c);
    const std::optional<std::string> text = read_part(part);
    if (!text)
      throw TableError(manifest.file(), manifest.line(r),
                       part + " is missing (its job failed or has not run; its log is beside it)");
    const Table table(*text, part);
    const std::string part_header = text->substr(0, text->find('\n'));
    if (header.empty()) {
      header = part_header;
      first = part;
      for (const std::string& name : table.header()) keep.push_back(name != "wall_seconds");
      out += joined(table.header());
      for (std::size_t c = 1; c < head.size(); ++c) out += "\t" + head[c];
      out += "\n";
    } else if (part_header != header) {
      throw TableError(part, 1, "another header than " + first + "'s", part_header.substr(0, 40));
    }
    if (table.rows() == 0) throw TableError(part, 1, "no rows");
    for (std::size_t row = 0; row < table.rows(); ++row) out += joined(table.row(row)) + labels + "\n";
  }
  return out;
}

}  // namespace stats

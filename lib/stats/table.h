#pragma once
// A TSV table with a header row, its cells found by column name: the one
// reader of the walk tables (trial rows, survival counts) for every tool, so
// that no script looks a column up by name.
#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

namespace stats {

// Bad table text: what() is one line, "file:line: what is wrong (near "text")".
class TableError : public std::runtime_error {
 public:
  TableError(std::string file, int line, std::string message, std::string near = {});
  const std::string& file() const { return file_; }
  int line() const { return line_; }
  const std::string& message() const { return message_; }
  const std::string& near() const { return near_; }

 private:
  std::string file_;
  int line_;
  std::string message_;
  std::string near_;
};

class Table {
 public:
  // Throws TableError for an empty text or a row with another number of
  // fields than the header. A last line break is optional.
  Table(const std::string& text, const std::string& file);
  // A table made here (each row as long as the header), its rows on `lines`
  // of `file` (none: line 0).
  Table(std::string file, std::vector<std::string> header, std::vector<std::vector<std::string>> rows,
        std::vector<int> lines = {});

  const std::string& file() const { return file_; }
  const std::vector<std::string>& header() const { return header_; }
  std::size_t rows() const { return rows_.size(); }
  const std::vector<std::string>& row(std::size_t r) const { return rows_[r]; }
  int line(std::size_t r) const { return lines_[r]; }  // its line in the file
  // The index of column `name`; throws TableError (line 1) when the header
  // has none or two of it.
  std::size_t column(const std::string& name) const;
  bool has_column(const std::string& name) const;
  const std::string& cell(std::size_t r, std::size_t column) const { return rows_[r][column]; }

 private:
  std::string file_;
  std::string header_text_;
  std::vector<std::string> header_;
  std::vector<std::vector<std::string>> rows_;
  std::vector<int> lines_;
};

// The rows whose `column` is `value`.
Table where(const Table& table, const std::string& column, const std::string& value);
// The row with the smallest number in `column` (the first of equals; empty
// cells left out): a table of one row, or none. Throws TableError for a cell
// that is not a number.
Table smallest(const Table& table, const std::string& column);
// The columns `names`, in that order.
Table columns(const Table& table, const std::vector<std::string>& names);
// One row: n and df (n - 1), then per column C of `names` C_mean, C_sd,
// C_ci_lo, C_ci_hi (stats::summarise at `confidence`), each to 17 digits.
// Throws TableError for a cell that is not a number, std::invalid_argument
// for no rows.
Table summary(const Table& table, const std::vector<std::string>& names, double confidence = 0.95);

// Throws TableError for the first cell that is not a finite number.
void check_numbers(const Table& table);
// Throws TableError for the first row whose `column` is not larger than the
// row's before it (a time column, for example).
void check_increasing(const Table& table, const std::string& column);

// "a\tb\tc" -> {"a", "b", "c"} (also for any other separator).
std::vector<std::string> split(const std::string& text, char separator);

}  // namespace stats

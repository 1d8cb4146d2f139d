#pragma once
// The batch language's grammar (batchman's gram1.y) as a recursive-descent
// parser. Statements are separated by newlines or ';' (a block's first and
// last statement need none: `for i := 1 to 3 do print(i) endfor`); binary
// operators from loosest to tightest: `or and`, `== <> !=`, `< <= > >=`,
// `+ -`, `* / div mod`, `^ **`, all left-associative (so `2 ^ 3 ^ 2` is
// 64); the prefix operators `sqrt ln log`, `not !` and the signs bind
// tighter than any of them (`sqrt 16 + 9` is 13, `-2 ^ 2` is 4).
//
// After an error the parser skips to the end of the statement and goes on,
// so one run reports every error it can tell apart.
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "formats/error.h"
#include "lib/batch/ast.h"
#include "lib/batch/calls.h"

namespace batch {

// Every error of a program that does not parse, in text order (at most
// kMaxErrors); what() is the first one's one-line form.
class SyntaxErrors : public std::runtime_error {
 public:
  static constexpr size_t kMaxErrors = 20;
  explicit SyntaxErrors(std::vector<snns::FileError> errors);
  const std::vector<snns::FileError>& errors() const { return errors_; }

 private:
  std::vector<snns::FileError> errors_;
};

// The language's own calls; any other call name must be one `calls` knows.
bool is_builtin_call(const std::string& name);

// Parses `text` (named `file` in messages). A call of a name neither the
// language nor `calls` knows is an error here, as in batchman ("Function
// name invalid"). Throws SyntaxErrors.
Program parse(std::string_view text, const std::string& file, const Calls& calls);

}  // namespace batch

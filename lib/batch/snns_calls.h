#pragma once
// batchman's SNNS calls (tools/sources/ic_snns.c) over SnnsSession: each
// call's arguments checked as batchman checks them, with its messages, its
// progress lines ("#  ...") and warnings, and the system variables it sets.
// Calls batchman has and we do not support (pruning, cascade correlation,
// setRemapFunc, setClassDistrib, ...) are known, so a program parses, and
// stop the program where they stand with one message naming them.
#include <string>
#include <vector>

#include "lib/batch/calls.h"
#include "lib/batch/snns_session.h"

namespace batch {

class SnnsCalls : public Calls {
 public:
  bool knows(const std::string& name) const override;
  void call(const std::string& name, const std::vector<Value>& args, SystemVariables& vars, Output& out) override;

  SnnsSession& session() { return session_; }

  // Every call with its parameters, one per line, for --help and the man
  // page; and the calls refused, with why.
  static std::vector<std::string> signatures();
  static std::vector<std::string> refused();

 private:
  SnnsSession session_;
};

}  // namespace batch

#pragma once
// The nets SNNS 4.3's "BigNet (Elman)" and "BigNet (Jordan)" panels create
// (shared/snns/ELMAN.md, "Creating Elman and Jordan nets", B.1-B.6), as the
// file model that the formats writer prints byte for byte like SNNS.
#include <string>
#include <vector>

#include "formats/network_file.h"

namespace nets {

struct BignetOptions {
  // Units per row: input, hidden layer 1 .. H, output (Jordan: exactly one hidden layer).
  std::vector<int> units;
  // Columns per row (same length as units); empty = 1 everywhere, the panel's default.
  std::vector<int> columns;
  bool output_context = false;  // Elman only: a context layer for the output too
  bool jordan = false;
  std::string hidden_act = "Act_Logistic";
  std::string output_act = "Act_Logistic";
  std::string name;  // empty: "UNTITLED", as a kernel save without a name
};

// Throws std::runtime_error with the panel's message for a bad shape.
snns::NetworkFile make_bignet(const BignetOptions& options);

}  // namespace nets

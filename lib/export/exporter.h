#pragma once
// A trained net exported for use outside our tools: one Exporter per target
// format (C source, ONNX model), each producing the files to write.
#include <memory>
#include <string>
#include <vector>

#include "lib/nets/files.h"

namespace netexport {

struct ExportedFile {
  std::string file_name;  // e.g. "gait.h", written into the output folder
  std::string content;    // text, or bytes for a binary format
};

class Exporter {
 public:
  virtual ~Exporter() = default;
  // Throws std::runtime_error "SOURCE: what is wrong" for a net that cannot
  // be exported. `name` must already be a valid C identifier (check_name).
  virtual std::vector<ExportedFile> files(const nets::LoadedNet& net, const std::string& name) const = 0;
};

// "c" or "onnx"; throws std::invalid_argument for anything else.
std::unique_ptr<Exporter> exporter_for(const std::string& format);

// NAME becomes C identifiers and file names: it must be [A-Za-z_][A-Za-z0-9_]*
// (at most 64 characters). Throws std::invalid_argument otherwise.
void check_name(const std::string& name);

// The unit names of the file, "unit N" where one has none.
std::vector<std::string> unit_names(const snns::NetworkFile& file);

}  // namespace netexport

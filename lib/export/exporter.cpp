#include "lib/export/exporter.h"

#include <stdexcept>

#include "lib/export/c_export.h"
#include "lib/export/onnx_export.h"

namespace netexport {

std::unique_ptr<Exporter> exporter_for(const std::string& format) {
  if (format == "c") return std::make_unique<CExporter>();
  if (format == "onnx") return std::make_unique<OnnxExporter>();
  throw std::invalid_argument("no export format \"" + format + "\" (c or onnx)");
}

void check_name(const std::string& name) {
  bool ok = !name.empty() && name.size() <= 64 && !(name[0] >= '0' && name[0] <= '9');
  for (char ch : name)
    ok = ok && ((ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z') || (ch >= '0' && ch <= '9') || ch == '_');
  if (!ok)
    throw std::invalid_argument("the export name \"" + name + "\" is not a C identifier of at most 64 characters");
}

std::vector<std::string> unit_names(const snns::NetworkFile& file) {
  std::vector<std::string> names;
  for (size_t u = 0; u < file.units.size(); ++u)
    names.push_back(file.units[u].name.empty() ? "unit " + std::to_string(u + 1) : file.units[u].name);
  return names;
}

}  // namespace netexport

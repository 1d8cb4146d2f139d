#pragma once
// The net as dependency-free C99 (NAME.h, NAME.c): a state struct holding the
// contexts, NAME_reset and NAME_step, and the plugin entry table
// (export_entry.h). NAME_step does the float operations of our JE_Order step
// in the same order, so compiled as the header says its outputs are bit for
// bit those of elman-test and ode-runner.
#include "lib/export/exporter.h"

namespace netexport {

class CExporter : public Exporter {
 public:
  std::vector<ExportedFile> files(const nets::LoadedNet& net, const std::string& name) const override;
};

}  // namespace netexport

#pragma once
// The net as an ONNX model (NAME.onnx): one control step as a graph, opset 13.
// Inputs `input` [1, I] and `state_in` [1, C], outputs `output` [1, O] and
// `state_out` [1, C], all float32; the caller feeds state_out back as the next
// step's state_in. The first step's state_in, the .net file's context
// outputs, is the metadata entry `initial_state` (values separated by spaces,
// %.9g). (An initializer named state_in as its default would be neater, but
// ONNX Runtime 1.31 then ignores the state fed in.) Written with ONNX's own protobuf classes
// and passed through ONNX's checker before it is returned.
#include "lib/export/exporter.h"

namespace netexport {

class OnnxExporter : public Exporter {
 public:
  std::vector<ExportedFile> files(const nets::LoadedNet& net, const std::string& name) const override;
};

}  // namespace netexport

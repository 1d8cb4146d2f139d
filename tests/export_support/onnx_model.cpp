// Reading an exported model's metadata back with ONNX's protobuf classes,
// for the runtime checks (which feed it as the first state).
#include <onnx/onnx_pb.h>

#include "export_support/export_support.h"

namespace export_tests {

std::string onnx_initial_state(const std::string& model_path) {
  onnx::ModelProto model;
  EXPECT_TRUE(model.ParseFromString(test_support::read_file(model_path))) << model_path;
  for (const auto& e : model.metadata_props())
    if (e.key() == "initial_state") return e.value() + "\n";
  ADD_FAILURE() << model_path << ": no metadata entry initial_state";
  return "";
}

}  // namespace export_tests

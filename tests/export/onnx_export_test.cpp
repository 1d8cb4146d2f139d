// elman-export --format onnx: the model has the documented interface and,
// run in ONNX Runtime with the state carried, gives our outputs within 1e-6
// on nets of every shape and function.
#include <gtest/gtest.h>

#include <onnx/onnx_pb.h>

#include <filesystem>

#include "export_support/export_support.h"

namespace {

using namespace export_tests;

std::string make_net(const std::string& args, const std::string& path, int seed) {
  const auto r = run(tool_path("elman-net") + " " + args + " --init-func JE_Weights --init-params 1 -1 0.3 1 0.5 --seed " +
                     std::to_string(seed) + " -o " + path);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return path;
}

std::vector<std::int64_t> dims(const onnx::ValueInfoProto& v) {
  std::vector<std::int64_t> d;
  for (const auto& dim : v.type().tensor_type().shape().dim()) d.push_back(dim.dim_value());
  return d;
}

TEST(OnnxExport, TheModelsInterface) {
  const std::string dir = test_support::temp_dir();
  const std::string net = make_net("--inputs 3 --hidden 5 --outputs 2 --output-context", dir + "/n.net", 1);
  export_net(net, "onnx", "walker", dir);
  onnx::ModelProto model;
  ASSERT_TRUE(model.ParseFromString(test_support::read_file(dir + "/walker.onnx")));
  ASSERT_EQ(model.opset_import_size(), 1);
  EXPECT_GE(model.opset_import(0).version(), 13);
  const onnx::GraphProto& g = model.graph();
  EXPECT_EQ(g.name(), "walker");
  ASSERT_EQ(g.input_size(), 2);
  ASSERT_EQ(g.output_size(), 2);
  EXPECT_EQ(g.input(0).name(), "input");
  EXPECT_EQ(g.input(1).name(), "state_in");
  EXPECT_EQ(g.output(0).name(), "output");
  EXPECT_EQ(g.output(1).name(), "state_out");
  // 5 hidden and 2 output contexts.
  EXPECT_EQ(dims(g.input(0)), (std::vector<std::int64_t>{1, 3}));
  EXPECT_EQ(dims(g.input(1)), (std::vector<std::int64_t>{1, 7}));
  EXPECT_EQ(dims(g.output(0)), (std::vector<std::int64_t>{1, 2}));
  EXPECT_EQ(dims(g.output(1)), (std::vector<std::int64_t>{1, 7}));
  for (const auto& v : {g.input(0), g.input(1), g.output(0), g.output(1)})
    EXPECT_EQ(v.type().tensor_type().elem_type(), onnx::TensorProto::FLOAT);
  // JE_Weights put every context at 0.5.
  EXPECT_EQ(onnx_initial_state(dir + "/walker.onnx"), "0.5 0.5 0.5 0.5 0.5 0.5 0.5\n");
  std::filesystem::remove_all(dir);
}

TEST(OnnxExport, OnnxRuntimeGivesOurOutputsOnEveryShape) {
  REQUIRE_ONNXRUNTIME();
  const std::string dir = test_support::temp_dir();
  const struct {
    const char* args;
    int inputs, outputs;
  } shapes[] = {
      {"--inputs 3 --hidden 5 --outputs 2 --hidden-act Act_TanH --output-act Act_Logistic", 3, 2},
      {"--inputs 2 --hidden 4,3 --outputs 2 --output-context --output-act Act_IdentityPlusBias", 2, 2},
      {"--inputs 2 --hidden 8 --outputs 2 --jordan --hidden-act Act_TanH --output-act Act_Identity", 2, 2},
  };
  int seed = 20;
  for (const auto& shape : shapes) {
    SCOPED_TRACE(shape.args);
    const std::string net = make_net(shape.args, dir + "/n.net", ++seed);
    test_support::write_file(dir + "/p.pat", random_pattern_file(300, shape.inputs, shape.outputs, seed));
    for (const std::string& variant : {net, with_output_functions(net)}) {
      const auto r = onnx_check(variant, dir + "/p.pat", dir, 1e-6);
      EXPECT_EQ(r.exit_code, 0) << variant << ": " << r.out << r.err;
      EXPECT_NE(r.out.find("300 steps"), std::string::npos) << r.out;
    }
  }
  std::filesystem::remove_all(dir);
}

}  // namespace

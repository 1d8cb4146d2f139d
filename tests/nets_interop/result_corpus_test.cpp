// SNNS's example nets as Network::from_file takes them, and a result file
// SNNS 4.3 wrote for a feed-forward net (shared/golden/res).
#include <gtest/gtest.h>

#include <string>
#include <utility>
#include <vector>

#include "lib/nets/files.h"
#include "support/test_support.h"

namespace {

using test_support::read_file;
using test_support::run;
using test_support::shared_path;
using test_support::tool_path;
using test_support::without_timestamps;

// nettalk: 203-80-26 Act_LogisticTbl units, Topological_Order.
TEST(ResultCorpus, NettalkAsSnnsWroteIt) {
  REQUIRE_SHARED();
  const std::string corpus = shared_path("snns-corpus");
  const std::string out = test_support::temp_dir() + "/nettalk.res";
  auto r = run(tool_path("elman-test") + " --net " + corpus + "/nettalk.net --patterns " + corpus +
               "/nettalk.pat --res " + out + " --include-input --include-target");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(without_timestamps(read_file(out)),
            without_timestamps(read_file(shared_path("golden/res/nettalk__nettalk.res"))));
}

std::string corpus_refusal(const std::string& net) {
  try {
    nets::load_net(read_file(shared_path("snns-corpus/" + net)), net);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

TEST(ResultCorpus, FeedForwardNetsLoad) {
  REQUIRE_SHARED();
  for (const char* net : {"encoder.net", "encoder_untrained.net", "font.net", "font_untrained.net", "letters.net",
                          "letters_untrained.net", "letters3D.net", "nettalk.net", "patmat.net", "patmat_untrained.net",
                          "rpropMAP.net", "watch.net", "xor.net", "xor_untrained.net"})
    EXPECT_EQ(corpus_refusal(net), "") << net;
}

TEST(ResultCorpus, OtherNetsRefusedWithTheReason) {
  REQUIRE_SHARED();
  const std::vector<std::pair<const char*, const char*>> refused = {
      {"xor_rec.net", "network contains cycles"},  // a BPTT net: its hidden unit feeds itself
      {"dlvq_ziff.net", "network contains dead units: unit 1"},  // DLVQ before training: no hidden units yet
      {"spirals_dda.net", "activation function not supported: Act_RBF_Gaussian"},
      {"som_cube.net", "activation function not supported: Act_Euclid"},
      {"bdg_TDNN.net", "activation function not supported: Act_TD_Logistic"},
      {"art2_tetra.net", "activation function not supported: Act_ART2_Identity"},
      {"art1_letters.net", "unit type 's' not supported"},
  };
  for (const auto& [net, reason] : refused) {
    const std::string message = corpus_refusal(net);
    EXPECT_NE(message.find(reason), std::string::npos) << net << ": " << message;
  }
}

}  // namespace

// Network::store writes a net back only into the file it was made from.
#include "lib/nets/network.h"

#include <gtest/gtest.h>

#include <stdexcept>

#include "lib/nets/bignet.h"
#include "lib/nets/init.h"

namespace {

using namespace nets;

snns::NetworkFile bignet(int hidden) {
  BignetOptions o;
  o.units = {3, hidden, 2};
  o.hidden_act = "Act_TanH";
  return make_bignet(o);
}

TEST(NetworkStore, WritesTheTrainedValuesIntoItsOwnFile) {
  snns::NetworkFile file = bignet(4);
  Network net = Network::from_file(file, "net");
  NetState state = net.loaded_state();
  Drand48 random(5);
  je_weights(net, state, {-0.5f, 0.5f, 0.3f, 1.0f, 0.2f}, random);
  net.store(state, file);
  const Network back = Network::from_file(file, "net");
  EXPECT_EQ(back.weight, net.weight);
  EXPECT_EQ(back.bias, net.bias);
  EXPECT_EQ(back.initial_act, net.initial_act);
}

TEST(NetworkStore, RefusesAFileOfAnotherShape) {
  const Network net = Network::from_file(bignet(4), "net");
  const NetState state = net.loaded_state();
  snns::NetworkFile bigger = bignet(5);
  EXPECT_THROW(net.store(state, bigger), std::logic_error);
  snns::NetworkFile fewer_links = bignet(4);
  fewer_links.units.back().links.pop_back();
  EXPECT_THROW(net.store(state, fewer_links), std::logic_error);
  snns::NetworkFile other_source = bignet(4);
  other_source.units.back().links.front().source += 1;
  EXPECT_THROW(net.store(state, other_source), std::logic_error);
}

}  // namespace

// Network::from_file on nets without context units: the lists and the
// checks of SNNS's Topological_Order sort (kr_topoSortFF in kernel.c).
#include <gtest/gtest.h>

#include <string>
#include <utility>
#include <vector>

#include "lib/nets/network.h"

namespace {

using nets::Network;
using snns::UnitRole;

// Units 1.. with the given roles; links[u] are unit u+1's sources in memory order.
snns::NetworkFile ff_net(const std::vector<UnitRole>& roles, const std::vector<std::vector<int>>& links) {
  snns::NetworkFile f;
  for (size_t u = 0; u < roles.size(); ++u) {
    snns::Unit unit;
    unit.role = roles[u];
    unit.act_func = roles[u] == UnitRole::Input ? "Act_Identity" : "Act_Logistic";
    unit.out_func = "Out_Identity";
    if (u < links.size())
      for (int s : links[u]) unit.links.push_back({s, 0.5f});
    f.units.push_back(unit);
  }
  return f;
}

std::string ff_refusal(const snns::NetworkFile& f) {
  try {
    Network::from_file(f, "ff.net");
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

constexpr UnitRole I = UnitRole::Input, H = UnitRole::Hidden, O = UnitRole::Output;

TEST(FeedForwardSort, HiddenInDepthFirstPostOrderOfTheLinksMemoryOrder) {
  // Two hidden layers (3, 4 | 5), a shortcut from input 1 to output 6.
  const snns::NetworkFile f = ff_net({I, I, H, H, H, O, O}, {{}, {}, {1, 2}, {2, 1}, {4, 3}, {5, 1}, {3}});
  const Network net = Network::from_file(f, "ff.net");
  EXPECT_EQ(net.inputs, (std::vector<int>{0, 1}));
  // From output 6: unit 5, whose first link is from 4, then 3.
  EXPECT_EQ(net.hidden, (std::vector<int>{3, 2, 4}));
  EXPECT_EQ(net.outputs, (std::vector<int>{5, 6}));
  EXPECT_TRUE(net.contexts.empty());
  // The links' memory order decides, not the unit numbers.
  const snns::NetworkFile g = ff_net({I, I, H, H, H, O, O}, {{}, {}, {1, 2}, {2, 1}, {3, 4}, {5, 1}, {3}});
  EXPECT_EQ(Network::from_file(g, "ff.net").hidden, (std::vector<int>{2, 3, 4}));
  // Outputs are searched in unit order: with output 6 reading 3 and output
  // 7 reading 5, unit 3 comes first.
  snns::NetworkFile swapped = f;
  std::swap(swapped.units[5].links, swapped.units[6].links);
  EXPECT_EQ(Network::from_file(swapped, "ff.net").hidden, (std::vector<int>{2, 3, 4}));
}

TEST(FeedForwardSort, OutputsMayReadInputsDirectlyAndUnitsInAnyNumbering) {
  // Output 1 reads input 3 and hidden 2 (numbering is no order).
  const snns::NetworkFile f = ff_net({O, H, I}, {{3, 2}, {3}, {}});
  const Network net = Network::from_file(f, "ff.net");
  EXPECT_EQ(net.inputs, (std::vector<int>{2}));
  EXPECT_EQ(net.hidden, (std::vector<int>{1}));
  EXPECT_EQ(net.outputs, (std::vector<int>{0}));
}

TEST(FeedForwardSort, RefusesWhatSnnsRefusesInItsOrder) {
  EXPECT_NE(ff_refusal(snns::NetworkFile{}).find("network has no units"), std::string::npos);
  // An input unit with incoming links is reported first, even in a net without outputs.
  const std::string fed = ff_refusal(ff_net({I, H, I}, {{}, {1}, {2}}));
  EXPECT_NE(fed.find("input unit 3 has incoming links"), std::string::npos) << fed;
  EXPECT_NE(ff_refusal(ff_net({H, O}, {{}, {1}})).find("no input units"), std::string::npos);
  // Searched before the outputs are counted.
  const std::string cycle = ff_refusal(ff_net({I, H, H, O}, {{}, {1, 3}, {2}, {3}}));
  EXPECT_NE(cycle.find("network contains cycles"), std::string::npos) << cycle;
  EXPECT_NE(ff_refusal(ff_net({I, H}, {{}, {1}})).find("no output units"), std::string::npos);
  // An output unit that feeds another unit, even when that closes a loop.
  const std::string loop = ff_refusal(ff_net({I, H, O}, {{}, {1, 3}, {2}}));
  EXPECT_NE(loop.find("output unit 3 has an outgoing link to unit 2"), std::string::npos) << loop;
  const std::string self = ff_refusal(ff_net({I, O}, {{}, {1, 2}}));
  EXPECT_NE(self.find("output unit 2 has an outgoing link to unit 2"), std::string::npos) << self;
  // Output 3 read by the later output 4, and by the earlier output 2.
  const std::string later = ff_refusal(ff_net({I, O, O, O}, {{}, {1}, {1}, {3}}));
  EXPECT_NE(later.find("output unit 3 has an outgoing link to unit 4"), std::string::npos) << later;
  const std::string earlier = ff_refusal(ff_net({I, O, O}, {{}, {3}, {1}}));
  EXPECT_NE(earlier.find("output unit 3 has an outgoing link to unit 2"), std::string::npos) << earlier;
}

TEST(FeedForwardSort, DeadUnitsIncludeInputsThatLeadNowhere) {
  // Hidden unit 3 feeds nothing.
  const std::string hidden = ff_refusal(ff_net({I, H, H, O}, {{}, {1}, {1}, {2}}));
  EXPECT_NE(hidden.find("network contains dead units: unit 3 does not lead to an output unit"), std::string::npos)
      << hidden;
  // Input unit 2 is connected to nothing: SNNS's feed-forward sort counts it
  // dead (the JE sort does not).
  const std::string input = ff_refusal(ff_net({I, I, O}, {{}, {}, {1}}));
  EXPECT_NE(input.find("dead units: unit 2"), std::string::npos) << input;
  // Special units are never dead.
  const snns::NetworkFile special = ff_net({UnitRole::SpecialInput, I, O}, {{}, {}, {2}});
  EXPECT_EQ(ff_refusal(special), "");
  // A unit fed by a dead unit that leads nowhere is dead too; cycles
  // there are not searched.
  const std::string dead_loop = ff_refusal(ff_net({I, H, H, O}, {{}, {3}, {2}, {1}}));
  EXPECT_NE(dead_loop.find("dead units: unit 2"), std::string::npos) << dead_loop;
}

}  // namespace

// SNNS's init functions Randomize_Weights and Random_Weights_Perc and its
// update functions Topological_Order, Serial_Order, Random_Order and
// Random_Permutation, each against a slow, obvious reimplementation.
#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>
#include <set>

#include "lib/nets/init.h"
#include "lib/nets/network.h"
#include "lib/nets/order.h"
#include "lib/nets/random.h"

namespace init_update_test {

using namespace nets;

std::uint32_t float_bits(float f) {
  std::uint32_t b;
  std::memcpy(&b, &f, sizeof b);
  return b;
}

snns::Unit make_unit(snns::UnitRole role, const char* act, float bias, std::vector<snns::Link> links) {
  snns::Unit u;
  u.role = role;
  u.act_func = act;
  u.out_func = "Out_Identity";
  u.bias = bias;
  u.links = std::move(links);
  return u;
}

// 1 i, 2 si, 3 h <- 1 2, 4 h <- 1, 5 o <- 3 4, 6 so <- 3: special units in
// every role an init function meets.
Network with_special_units() {
  snns::NetworkFile f;
  f.units.push_back(make_unit(snns::UnitRole::Input, "Act_Identity", 0.125f, {}));
  f.units.push_back(make_unit(snns::UnitRole::SpecialInput, "Act_Identity", 0.25f, {}));
  f.units.push_back(make_unit(snns::UnitRole::Hidden, "Act_Logistic", 0.375f, {{1, 0.5f}, {2, 0.625f}}));
  f.units.push_back(make_unit(snns::UnitRole::Hidden, "Act_Logistic", 0.75f, {{1, 0.875f}}));
  f.units.push_back(make_unit(snns::UnitRole::Output, "Act_Logistic", 1.125f, {{3, 1.25f}, {4, 1.375f}}));
  f.units.push_back(make_unit(snns::UnitRole::SpecialOutput, "Act_Logistic", 1.5f, {{3, 1.625f}}));
  return Network::from_file(f, "special");
}

// One float step at a time, as SNNS's C rounds them.
float rounded_draw(Drand48& random, float scale, float offset) {
  volatile float d = static_cast<float>(random.drand48());
  volatile float product = d * scale;
  volatile float sum = product + offset;
  return sum;
}

bool is_special_unit(const Network& net, int u) { return net.special[u] || net.kind[u] == Kind::Context; }

// Randomize_Weights, slowly: unit by unit, bias then links, specials skipped.
void randomize_reference(Network& net, float min, float max, Drand48& random) {
  for (int u = 0; u < net.unit_count; ++u) {
    if (is_special_unit(net, u)) continue;
    net.bias[u] = rounded_draw(random, max - min, min);
    for (int l = net.link_begin[u]; l < net.link_begin[u + 1]; ++l) net.weight[l] = rounded_draw(random, max - min, min);
  }
}

void expect_same_parameters(const Network& a, const Network& b) {
  for (int u = 0; u < a.unit_count; ++u) EXPECT_EQ(float_bits(a.bias[u]), float_bits(b.bias[u])) << "bias " << u;
  for (int l = 0; l < a.link_count(); ++l) EXPECT_EQ(float_bits(a.weight[l]), float_bits(b.weight[l])) << "link " << l;
}

TEST(RandomizeWeights, MatchesSlowReferenceAndSkipsSpecialUnits) {
  for (auto [min, max] : {std::pair{1.0f, -1.0f}, std::pair{-0.3f, 0.7f}, std::pair{0.1f, 0.2f}}) {
    Network net = with_special_units(), ref = with_special_units();
    const Network before = with_special_units();
    Drand48 random(42), reference(42);
    randomize_weights(net, {min, max}, random);
    randomize_reference(ref, min, max, reference);
    expect_same_parameters(net, ref);
    EXPECT_EQ(random.drand48(), reference.drand48()) << "same number of draws";
    // si (unit 2) and so (unit 6) keep their bias and links; the input unit draws a bias.
    EXPECT_EQ(net.bias[1], before.bias[1]);
    EXPECT_EQ(net.bias[5], before.bias[5]);
    EXPECT_EQ(net.weight[net.link_begin[5]], before.weight[before.link_begin[5]]);
    EXPECT_NE(net.bias[0], before.bias[0]);
    const float low = std::min(min, max), high = std::max(min, max);
    for (int u : {0, 2, 3, 4}) {
      EXPECT_GE(net.bias[u], low);
      EXPECT_LE(net.bias[u], high);
    }
  }
}

TEST(RandomizeWeights, DrawsOncePerBiasAndLinkOfOrdinaryUnits) {
  // Units 1, 3, 4, 5 draw a bias; their links 2 + 1 + 2: 9 draws, nothing for si/so.
  Network net = with_special_units();
  Drand48 random(7), skipped(7);
  randomize_weights(net, {-1.0f, 1.0f}, random);
  for (int k = 0; k < 9; ++k) skipped.drand48();
  EXPECT_EQ(random.lrand48(), skipped.lrand48());
}

TEST(RandomizeWeights, EmptyRangeSetsMinWithoutDrawing) {
  Network net = with_special_units();
  Drand48 random(3), untouched(3);
  randomize_weights(net, {0.3f, 0.3f}, random);
  for (int u : {0, 2, 3, 4}) EXPECT_EQ(net.bias[u], 0.3f);
  EXPECT_EQ(net.bias[1], 0.25f);
  EXPECT_EQ(net.bias[5], 1.5f);
  for (int l = 0; l < net.link_begin[5]; ++l) EXPECT_EQ(net.weight[l], 0.3f);
  EXPECT_EQ(net.weight[net.link_begin[5]], 1.625f);
  EXPECT_EQ(random.drand48(), untouched.drand48());
}

TEST(RandomWeightsPerc, MatchesSlowReference) {
  for (auto [min, max] : {std::pair{1.0f, 0.5f}, std::pair{-1.0f, 1.0f}, std::pair{0.3f, 0.9f}}) {
    Network net = with_special_units(), ref = with_special_units();
    Drand48 random(17), reference(17);
    random_weights_perc(net, {min, max}, random);
    for (int u = 0; u < ref.unit_count; ++u) {
      if (is_special_unit(ref, u)) continue;
      ref.bias[u] = 0.0f;
      const int n = ref.link_begin[u + 1] - ref.link_begin[u];
      volatile float fn = static_cast<float>(n);
      for (int l = ref.link_begin[u]; l < ref.link_begin[u + 1]; ++l) {
        volatile float lo = min / fn, hi = max / fn;
        volatile float width = hi - lo;
        ref.weight[l] = rounded_draw(reference, width, lo);
      }
    }
    expect_same_parameters(net, ref);
    EXPECT_EQ(random.drand48(), reference.drand48()) << "one draw per link, none per bias";
    // Unit 3 has two links: its weights lie between min/2 and max/2.
    for (int l = net.link_begin[2]; l < net.link_begin[3]; ++l) {
      EXPECT_GE(net.weight[l], std::min(min, max) / 2);
      EXPECT_LE(net.weight[l], std::max(min, max) / 2);
    }
    EXPECT_EQ(net.bias[1], 0.25f);  // si untouched
    EXPECT_EQ(net.bias[0], 0.0f);   // the input unit's bias is zeroed
  }
}

TEST(RandomWeightsPerc, EmptyRangeSetsMinUnscaled) {
  Network net = with_special_units();
  Drand48 random(5), untouched(5);
  random_weights_perc(net, {0.5f, 0.5f}, random);
  for (int u : {0, 2, 3, 4}) EXPECT_EQ(net.bias[u], 0.5f);
  for (int l = 0; l < net.link_begin[5]; ++l) EXPECT_EQ(net.weight[l], 0.5f);
  EXPECT_EQ(random.drand48(), untouched.drand48());
}

TEST(InitSpec, FromSnnsNamesAndParameters) {
  const InitSpec defaults = InitSpec::from_snns("Randomize_Weights", {});
  EXPECT_STREQ(defaults.name(), "Randomize_Weights");
  EXPECT_EQ(std::get<RandomizeWeightsOptions>(defaults.options).min, 1.0f);
  EXPECT_EQ(std::get<RandomizeWeightsOptions>(defaults.options).max, -1.0f);
  const InitSpec one = InitSpec::from_snns("Random_Weights_Perc", {0.5f});
  EXPECT_EQ(std::get<RandomWeightsPercOptions>(one.options).min, 0.5f);
  EXPECT_EQ(std::get<RandomWeightsPercOptions>(one.options).max, -1.0f);
  EXPECT_STREQ(InitSpec::from_snns("JE_Weights", {1, -1, 0.3f, 1, 0.5f}).name(), "JE_Weights");
  EXPECT_THROW(InitSpec::from_snns("Randomize_Weights", {1, 2, 3}), std::runtime_error);
  EXPECT_THROW(InitSpec::from_snns("JE_Weights", {1, 2}), std::runtime_error);
  try {
    InitSpec::from_snns("Kohonen_Weights", {});
    FAIL() << "accepted an unknown init function";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(),
                 "unknown init function 'Kohonen_Weights' (known: JE_Weights, Randomize_Weights, Random_Weights_Perc)");
  }
}

TEST(InitSpec, InitialiseRunsTheNamedFunction) {
  Network net = with_special_units(), ref = with_special_units();
  NetState state = net.loaded_state();
  Drand48 random(9), reference(9);
  initialise(InitSpec::from_snns("Random_Weights_Perc", {1.0f, 0.5f}), net, state, random);
  random_weights_perc(ref, {1.0f, 0.5f}, reference);
  expect_same_parameters(net, ref);
  EXPECT_EQ(state.act, with_special_units().loaded_state().act);  // activations untouched
}

// A feed-forward net numbered against its topology: 1 o <- 2, 2 h <- 3,
// 3 h <- 4 5, 4 i, 5 i. Identity-plus-bias units with exact small numbers.
Network backwards_net() {
  snns::NetworkFile f;
  f.units.push_back(make_unit(snns::UnitRole::Output, "Act_IdentityPlusBias", 1.0f, {{2, 2.0f}}));
  f.units.push_back(make_unit(snns::UnitRole::Hidden, "Act_IdentityPlusBias", 0.5f, {{3, 3.0f}}));
  f.units.push_back(make_unit(snns::UnitRole::Hidden, "Act_IdentityPlusBias", 0.25f, {{4, 1.0f}, {5, 10.0f}}));
  f.units.push_back(make_unit(snns::UnitRole::Input, "Act_Identity", 0.0f, {}));
  f.units.push_back(make_unit(snns::UnitRole::Input, "Act_Identity", 0.0f, {}));
  return Network::from_file(f, "backwards");
}

// The net above by hand: out[u] for units 1..5 (index 0 unused).
struct HandNet {
  float out[6] = {0, 0, 0, 0, 0, 0};
  float pattern[2] = {0, 0};
  void visit(int unit) {
    switch (unit) {
      case 1: out[1] = 2.0f * out[2] + 1.0f; break;
      case 2: out[2] = 3.0f * out[3] + 0.5f; break;
      case 3: out[3] = 1.0f * out[4] + 10.0f * out[5] + 0.25f; break;
      case 4: out[4] = pattern[0]; break;
      case 5: out[5] = pattern[1]; break;
    }
  }
};

const float kBackwardsPatterns[][2] = {{1, 0}, {0, 1}, {2, 2}, {0, 0}, {3, 1}};

TEST(UpdateFunctions, TopologicalOrderIsTheForwardPass) {
  Network net = backwards_net();
  NetState state = net.loaded_state();
  NetUpdate update(net, UpdateFunction::from_snns("Topological_Order"));
  Drand48 random(1), untouched(1);
  for (const auto& p : kBackwardsPatterns) {
    float out = 0;
    update.step(net, state, p, &out, random);
    EXPECT_EQ(out, 2.0f * (3.0f * (p[0] + 10.0f * p[1] + 0.25f) + 0.5f) + 1.0f);
  }
  EXPECT_EQ(random.lrand48(), untouched.lrand48());
}

TEST(UpdateFunctions, SerialOrderReadsOutputsAsTheyAre) {
  Network net = backwards_net();
  NetState state = net.loaded_state();
  NetUpdate update(net, UpdateFunction::from_snns("Serial_Order"));
  Drand48 random(1);
  HandNet hand;
  bool differs_from_forward = false;
  for (const auto& p : kBackwardsPatterns) {
    hand.pattern[0] = p[0], hand.pattern[1] = p[1];
    for (int u = 1; u <= 5; ++u) hand.visit(u);
    float out = 0;
    update.step(net, state, p, &out, random);
    EXPECT_EQ(out, hand.out[1]);
    differs_from_forward |= out != 2.0f * (3.0f * (p[0] + 10.0f * p[1] + 0.25f) + 0.5f) + 1.0f;
  }
  EXPECT_TRUE(differs_from_forward);
  // The input units' act is the last pattern's; their out too (they are visited last).
  EXPECT_EQ(state.act[3], 3.0f);
  EXPECT_EQ(state.out[4], 1.0f);
}

TEST(UpdateFunctions, RandomOrderDrawsOneUnitPerUnit) {
  Network net = backwards_net();
  NetState state = net.loaded_state();
  NetUpdate update(net, UpdateFunction::from_snns("Random_Order"));
  Drand48 random(2024), reference(2024);
  HandNet hand;
  for (const auto& p : kBackwardsPatterns) {
    hand.pattern[0] = p[0], hand.pattern[1] = p[1];
    for (int k = 0; k < 5; ++k) hand.visit(1 + static_cast<int>(reference.lrand48() % 5));
    float out = 0;
    update.step(net, state, p, &out, random);
    EXPECT_EQ(out, hand.out[1]);
    // An input unit not drawn keeps last pattern's out while its act is new.
    for (int u = 4; u <= 5; ++u) EXPECT_EQ(state.out[u - 1], hand.out[u]);
  }
  EXPECT_EQ(random.lrand48(), reference.lrand48());
}

// kr_makeUnitPermutation, slowly: an array of pointers with a null end
// marker in front, shuffled by swaps, then read from position 1 to a null.
std::vector<int> permutation_reference(int n, long seed) {
  std::vector<int> units(static_cast<size_t>(n));
  std::vector<const int*> slots{nullptr};
  for (int u = 0; u < n; ++u) units[static_cast<size_t>(u)] = u;
  for (int u = 0; u < n; ++u) slots.push_back(&units[static_cast<size_t>(u)]);
  slots.push_back(nullptr);  // a freshly allocated array's next entry
  srand48(seed);
  const long size = n + 1;
  for (long i = 0; i < size; ++i) {
    const long a = ::lrand48() % size;
    const long b = ::lrand48() % size;
    std::swap(slots[static_cast<size_t>(a)], slots[static_cast<size_t>(b)]);
  }
  slots[0] = nullptr;
  std::vector<int> order;
  for (size_t k = 1; slots[k] != nullptr; ++k) order.push_back(*slots[k]);
  return order;
}

TEST(UpdateFunctions, RandomPermutationAsSnnsDrawsIt) {
  int full = 0, cut_short = 0;
  for (int n = 1; n <= 7; ++n)
    for (long seed = 1; seed <= 200; ++seed) {
      Drand48 random(seed);
      const std::vector<int> ours = snns_unit_permutation(n, random);
      ASSERT_EQ(ours, permutation_reference(n, seed)) << n << " units, seed " << seed;
      EXPECT_EQ(std::set<int>(ours.begin(), ours.end()).size(), ours.size());
      (static_cast<int>(ours.size()) == n ? full : cut_short)++;
    }
  // SNNS's marker quirk happens: some permutations leave units out.
  EXPECT_GT(full, 0);
  EXPECT_GT(cut_short, 0);
}

TEST(UpdateFunctions, RandomPermutationIsDrawnOnceUntilTheNetIsSorted) {
  Network net = backwards_net();
  NetState state = net.loaded_state();
  NetUpdate update(net, UpdateFunction::from_snns("Random_Permutation"));
  Drand48 random(31), reference(31);
  const std::vector<int> order = snns_unit_permutation(5, reference);
  HandNet hand;
  for (const auto& p : kBackwardsPatterns) {
    hand.pattern[0] = p[0], hand.pattern[1] = p[1];
    for (int u : order) hand.visit(u + 1);
    float out = 0;
    update.step(net, state, p, &out, random);
    EXPECT_EQ(out, hand.out[1]);
  }
  ASSERT_TRUE(update.permutation().has_value());
  EXPECT_EQ(*update.permutation(), order);
  EXPECT_EQ(random.lrand48(), reference.lrand48()) << "2(N+1) draws for all patterns together";
  update.net_sorted();
  float out = 0;
  update.step(net, state, kBackwardsPatterns[0], &out, random);
  EXPECT_EQ(*update.permutation(), snns_unit_permutation(5, reference));
}

TEST(UpdateFunctions, NamesAndRefusals) {
  for (const std::string& name : update_function_names())
    EXPECT_EQ(UpdateFunction::from_snns(name).name(), name);
  try {
    UpdateFunction::from_snns("Synchonous_Order");
    FAIL() << "accepted an update function we do not have";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(),
                 "unknown update function 'Synchonous_Order' (known: Topological_Order, Serial_Order, Random_Order, "
                 "Random_Permutation, JE_Order)");
  }
  // An Elman net: 1 i, 2 h <- 1 3, 3 sh <- 2, 4 o <- 2.
  snns::NetworkFile f;
  f.units.push_back(make_unit(snns::UnitRole::Input, "Act_Identity", 0, {}));
  f.units.push_back(make_unit(snns::UnitRole::Hidden, "Act_Logistic", 0, {{1, 0.5f}, {3, 0.5f}}));
  f.units.push_back(make_unit(snns::UnitRole::SpecialHidden, "Act_Identity", 0, {{2, 1.0f}}));
  f.units.push_back(make_unit(snns::UnitRole::Output, "Act_Logistic", 0, {{2, 0.5f}}));
  const Network elman = Network::from_file(f, "elman");
  EXPECT_THROW(NetUpdate(elman, {UpdateFunction::TopologicalOrder}), std::runtime_error);
  EXPECT_NO_THROW(NetUpdate(elman, {UpdateFunction::SerialOrder}));
}

TEST(ResultFile, SerialOrderContinuesFromTheStateItIsGiven) {
  Network net = backwards_net();
  PatternData patterns;
  patterns.inputs = 2;
  patterns.outputs = 1;
  patterns.count = 5;
  for (const auto& p : kBackwardsPatterns) {
    patterns.input.insert(patterns.input.end(), p, p + 2);
    patterns.target.push_back(p[0]);
  }
  NetState state = net.loaded_state();
  HandNet hand;
  // A state left by something before: saveResult does not reset it.
  state.out[1] = hand.out[2] = 4.0f;
  NetUpdate update(net, {UpdateFunction::SerialOrder});
  Drand48 random(1);
  ResultOptions options;
  options.start = 2;
  options.include_input = true;
  const snns::ResultFile file = result_file(net, update, state, patterns, options, random);
  ASSERT_EQ(file.blocks.size(), 4u);
  for (size_t k = 0; k < 4; ++k) {
    const float* p = kBackwardsPatterns[k + 1];
    hand.pattern[0] = p[0], hand.pattern[1] = p[1];
    for (int u = 1; u <= 5; ++u) hand.visit(u);
    EXPECT_EQ(file.blocks[k].pattern, static_cast<int>(k) + 2);
    EXPECT_EQ(file.blocks[k].input, std::vector<float>(p, p + 2));
    EXPECT_EQ(file.blocks[k].output, std::vector<float>{hand.out[1]});
  }
  EXPECT_EQ(file.input_units, 2);
  EXPECT_EQ(file.start_pattern, 2);
  EXPECT_EQ(file.end_pattern, 5);
  options.start = 6;
  EXPECT_THROW(result_file(net, update, state, patterns, options, random), std::runtime_error);
}

}  // namespace init_update_test

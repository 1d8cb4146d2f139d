#include "formats/snns_functions.h"

#include <algorithm>
#include <initializer_list>

namespace snns {
namespace {

// Names only, from SNNS 4.3's kernel function table (kernel/sources/func_tbl.c).
constexpr std::string_view kActivation[] = {
    "Act_Logistic", "Act_Elliott", "Act_BSB", "Act_TanH", "Act_TanH_Xdiv2", "Act_Perceptron",
    "Act_Signum", "Act_Signum0", "Act_Softmax", "Act_StepFunc", "Act_HystStep", "Act_BAM",
    "Logistic_notInhibit", "Act_MinOutPlusWeight", "Act_Identity", "Act_IdentityPlusBias",
    "Act_LogisticTbl", "Act_RBF_Gaussian", "Act_RBF_MultiQuadratic", "Act_RBF_ThinPlateSpline",
    "Act_less_than_0", "Act_at_most_0", "Act_at_least_2", "Act_at_least_1", "Act_exactly_1",
    "Act_Product", "Act_ART1_NC", "Act_ART2_Identity", "Act_ART2_NormP", "Act_ART2_NormV",
    "Act_ART2_NormW", "Act_ART2_NormIP", "Act_ART2_Rec", "Act_ART2_Rst", "Act_ARTMAP_NCa",
    "Act_ARTMAP_NCb", "Act_ARTMAP_DRho", "Act_LogSym", "Act_CC_Thresh", "Act_Sinus",
    "Act_Exponential", "Act_TD_Logistic", "Act_TD_Elliott", "Act_Euclid", "Act_Component",
    "Act_RM", "Act_TACOMA", "Act_Custom_Python"};

constexpr std::string_view kOutput[] = {"Out_Identity",        "Out_Threshold05",
                                        "Out_Clip_01",         "Out_Clip_11",
                                        "Out_ART2_Noise_PLin", "Out_ART2_Noise_ContDiff",
                                        "Out_Custom_Python"};

constexpr std::string_view kSite[] = {"Site_WeightedSum", "Site_Pi",         "Site_Produkt",
                                      "Site_Max",         "Site_Min",        "Site_at_least_2",
                                      "Site_at_least_1",  "Site_at_most_0",  "Site_Reciprocal"};

constexpr std::string_view kUpdate[] = {
    "Topological_Order", "ART1_Stable",      "ART1_Synchronous",     "ART2_Stable",
    "ART2_Synchronous",  "ARTMAP_Stable",    "ARTMAP_Synchronous",   "Auto_Synchronous",
    "BAM_Order",         "BPTT_Order",       "CC_Order",             "CounterPropagation",
    "Dynamic_LVQ",       "Hopfield_Fixed_Act", "Hopfield_Synchronous", "JE_Order",
    "JE_Special",        "Kohonen_Order",    "Random_Order",         "Random_Permutation",
    "Serial_Order",      "Synchonous_Order", "TimeDelay_Order",      "ENZO_prop"};

constexpr std::string_view kLearning[] = {
    "Std_Backpropagation", "ART1", "ART2", "ARTMAP", "BackPercolation", "BackpropBatch",
    "BackpropChunk", "BackpropClassJogChunk", "BackpropJogChunk", "BackpropMomentum",
    "BackpropWeightDecay", "BPTT", "BBPTT", "CC", "Counterpropagation", "Dynamic_LVQ", "Hebbian",
    "JE_BP", "JE_BP_Momentum", "JE_Quickprop", "JE_Rprop", "Kohonen", "Monte-Carlo",
    "PruningFeedForward", "QPTT", "Quickprop", "RadialBasisLearning", "RBF-DDA", "RM_delta",
    "Rprop", "RpropMAP", "SCG", "Sim_Ann_SS", "Sim_Ann_WTA", "Sim_Ann_WWTA", "TACOMA",
    "TimeDelayBackprop"};

constexpr std::string_view kFeedForwardLearning[] = {
    "Std_Backpropagation", "BackpropBatch", "BackpropMomentum", "BackpropWeightDecay",
    "Quickprop",           "Rprop",         "RpropMAP",         "SCG"};

constexpr std::string_view kPruning[] = {"MagPruning", "OptimalBrainDamage", "OptimalBrainSurgeon",
                                         "Skeletonization", "Noncontributing_Units"};

template <size_t N>
bool contains(const std::string_view (&names)[N], std::string_view name) {
  return std::find(std::begin(names), std::end(names), name) != std::end(names);
}

}  // namespace

bool is_snns_function(FunctionKind kind, std::string_view name) {
  switch (kind) {
    case FunctionKind::Activation: return contains(kActivation, name);
    case FunctionKind::Output: return contains(kOutput, name);
    case FunctionKind::Site: return contains(kSite, name);
    case FunctionKind::Learning: return contains(kLearning, name);
    case FunctionKind::Update: return contains(kUpdate, name);
    case FunctionKind::Pruning: return contains(kPruning, name);
    case FunctionKind::FeedForwardLearning: return contains(kFeedForwardLearning, name);
  }
  return false;
}

}  // namespace snns

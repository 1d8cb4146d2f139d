// The .net rules one by one (shared/snns/FORMATS.md §2), on small nets
// written here.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "formats/error.h"
#include "formats/network_file.h"

namespace {

using snns::FileError;
using snns::NetworkFile;

const char* kNetDate = "Thu Jan  1 00:00:00 1970";

std::string header(const std::string& learn = "Std_Backpropagation", const std::string& version = "V1.4-3D") {
  return "SNNS network definition file " + version +
         "\ngenerated at x\n\nnetwork name : t\nsource files :\nno. of units : 3\nno. of connections : 2\n"
         "no. of unit types : 0\nno. of site types : 0\n\n\nlearning function : " +
         learn + "\nupdate function   : Topological_Order\n";
}

const char* kUnitHead =
    "\n\nunit definition section :\n\n"
    "no. | typeName | unitName | act      | bias     | st | position | act func | out func | sites\n"
    "----|----------|----------|----------|----------|----|----------|----------|----------|-------\n";
const char* kUnitDash = "----|----------|----------|----------|----------|----|----------|----------|----------|-------\n";

std::string units3(const std::string& bias3 = "0.5") {
  return std::string(kUnitHead) + "  1 |          | a        |  1.00000 |  0.00000 | i  | 1,1,0    |||\n" +
         "  2 |          | b        |  0.00000 |  0.00000 | i  | 2,1,0    |||\n" +
         "  3 |          | c        |  0.00000 | " + bias3 + " | o  | 1,2,0    |||\n" + kUnitDash;
}

std::string connection_section(const std::string& rows) {
  return "\n\nconnection definition section :\n\ntarget | site | source:weight\n-------|------|--------\n" + rows +
         "-------|------|--------\n";
}

std::string simple(const std::string& links = "     3 |      | 1: 0.5, 2: 0.25\n") {
  return header() + units3() + connection_section(links);
}

NetworkFile read_net(const std::string& text) { return snns::read_network_file(text, "t.net"); }
std::string resave_net(const std::string& text) { return snns::write_network_file(read_net(text), kNetDate); }

// Line `n` (1-based) of `text`.
std::string line(const std::string& text, int n) {
  size_t b = 0;
  for (int i = 1; i < n; ++i) b = text.find('\n', b) + 1;
  return text.substr(b, text.find('\n', b) - b);
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

FileError net_file_error(const std::string& text) {
  try {
    read_net(text);
  } catch (const FileError& e) {
    return e;
  }
  ADD_FAILURE() << "accepted:\n" << text;
  return FileError("", 0, "");
}

TEST(NetworkFile, ReadsUnitsInOrderWithResolvedFunctions) {
  NetworkFile net = read_net(simple());
  ASSERT_EQ(net.units.size(), 3u);
  EXPECT_EQ(*net.name, "t");
  EXPECT_EQ(net.units[0].name, "a");
  EXPECT_EQ(net.units[0].role, snns::UnitRole::Input);
  EXPECT_EQ(net.units[2].role, snns::UnitRole::Output);
  EXPECT_FLOAT_EQ(net.units[0].act, 1.0f);
  EXPECT_FLOAT_EQ(net.units[0].initial_act, 1.0f);
  EXPECT_FLOAT_EQ(net.units[2].bias, 0.5f);
  EXPECT_EQ(net.units[2].act_func, "Act_Logistic");
  EXPECT_EQ(net.units[2].out_func, "Out_Identity");
}

TEST(NetworkFile, LoadingReversesLinkLists) {
  NetworkFile net = read_net(simple());
  ASSERT_EQ(net.units[2].links.size(), 2u);
  EXPECT_EQ(net.units[2].links[0].source, 2);  // memory order: last in file first
  EXPECT_EQ(net.units[2].links[1].source, 1);
  std::string once = resave_net(simple());
  EXPECT_TRUE(contains(once, "     3 |      | 2: 0.25000, 1: 0.50000\n")) << once;
  // Load->save->load->save gives the first file's order back.
  std::string twice = resave_net(once);
  EXPECT_TRUE(contains(twice, "     3 |      | 1: 0.50000, 2: 0.25000\n")) << twice;
}

TEST(NetworkFile, KeepOrderIsTheIdentityOnItsOwnOutput) {
  NetworkFile net = read_net(simple());
  snns::reverse_list_order(net);
  std::string out = snns::write_network_file(net, kNetDate);
  EXPECT_TRUE(contains(out, "1: 0.50000, 2: 0.25000")) << out;
  NetworkFile again = read_net(out);
  snns::reverse_list_order(again);
  EXPECT_EQ(snns::write_network_file(again, kNetDate), out);
}

TEST(NetworkFile, MergesRowsOfTheSameTarget) {
  NetworkFile net = read_net(simple("     3 |      | 1: 0.5\n     3 |      | 2: 0.25\n"));
  ASSERT_EQ(net.units[2].links.size(), 2u);
  EXPECT_EQ(net.units[2].links[0].source, 2);
}

TEST(NetworkFile, WritesTheFullLayout) {
  std::string out = resave_net(simple());
  EXPECT_EQ(line(out, 1), "SNNS network definition file V1.4-3D");
  EXPECT_EQ(line(out, 2), std::string("generated at ") + kNetDate);
  EXPECT_EQ(line(out, 3), "");
  EXPECT_EQ(line(out, 4), "network name : t");
  EXPECT_EQ(line(out, 6), "no. of units : 3");
  EXPECT_EQ(line(out, 7), "no. of connections : 2");
  EXPECT_EQ(line(out, 13), "update function   : Topological_Order");
  // Default row ends in a space; the file ends with the connection dash line.
  EXPECT_TRUE(contains(out, " 0.00000 |  0.00000 | h  |      0 |     1 | Act_Logistic | Out_Identity \n"));
  EXPECT_TRUE(contains(out, "  1 |          | a        |  1.00000 |  0.00000 | i  | 1,1,0    |||\n")) << out;
  // D = 1: M = (132 - 15) / 12 = 9 links per line, dash 9 * 12 wide.
  EXPECT_TRUE(contains(out, "-------|------|" + std::string(108, '-') + "\n"));
  EXPECT_EQ(out.substr(out.size() - 2), "-\n");
  EXPECT_FALSE(contains(out, "site definition section"));
  EXPECT_FALSE(contains(out, "subnet definition section"));
}

TEST(NetworkFile, FloatsRoundThroughFloat32) {
  std::string out = resave_net(simple("     3 |      | 1: 2.000005, 2: 0.25\n"));
  EXPECT_TRUE(contains(out, "1: 2.00001")) << out;  // the double would print 2.00000
}

TEST(NetworkFile, FixedFormatOverflowsInsteadOfTruncating) {
  std::string out = resave_net(header() + units3("1234.5") + connection_section("     3 |      | 1:-11\n"));
  EXPECT_TRUE(contains(out, "| 1234.50000 | o  |")) << out;
  EXPECT_TRUE(contains(out, " 1:-11.00000\n")) << out;
}

TEST(NetworkFile, ScanfNumberSyntax) {
  NetworkFile net = read_net(header() + units3("0x1p1") + connection_section("     3 |      | 1:inf, 2:+1.5\n"));
  EXPECT_FLOAT_EQ(net.units[2].bias, 2.0f);
  EXPECT_TRUE(std::isinf(net.units[2].links[1].weight));
  EXPECT_FLOAT_EQ(net.units[2].links[0].weight, 1.5f);
  std::string out = snns::write_network_file(net, kNetDate);
  EXPECT_TRUE(contains(out, "1:     inf")) << out;
  // A prefix that is no complete number is refused, as by glibc's scanf.
  EXPECT_EQ(net_file_error(header() + units3("1e") + connection_section("     3 |      | 1: 1\n")).message().rfind("Syntax error", 0), 0u);
}

TEST(NetworkFile, LinksWrapAfterMPerLine) {
  // 12 units, so D = 2: M = (132 - 15) / 13 = 9 per line, continuation
  // indent 15 spaces.
  std::string text = header() + kUnitHead;
  for (int i = 1; i <= 12; ++i) text += (i < 10 ? "  " : " ") + std::to_string(i) + " |  | | | | i | 1,1,0 |||\n";
  text += kUnitDash;
  std::string row = "    12 |      | ";
  for (int i = 11; i >= 1; --i) row += std::to_string(i) + ":1" + (i > 1 ? ", " : "\n");
  std::string out = resave_net(text + connection_section(row));
  EXPECT_TRUE(contains(out, "    12 |      |  1: 1.00000,  2: 1.00000,  3: 1.00000,  4: 1.00000,  5: 1.00000,  6: 1.00000,"
                            "  7: 1.00000,  8: 1.00000,  9: 1.00000,\n" + std::string(15, ' ') + " 10: 1.00000, 11: 1.00000\n"))
      << out;
}

TEST(NetworkFile, WidthsComeFromGlobalMaxima) {
  // Site and type tables widen the unit and connection columns even when no
  // unit uses them (P3); two-letter type codes widen their row (P14).
  std::string text = header() +
                     "\n\nsite definition section :\n\n site name | site function\n----|----\n"
                     " excite | Site_WeightedSum\n inhibit | Site_Pi\n----|----\n"
                     "\n\ntype definition section :\n\nname | act func | out func |sites\n---|---|---|---\n"
                     "LongeroutType | Act_Logistic | Out_Identity |\n---|---|---|---\n" +
                     kUnitHead + "  1 |  | in_1 | 1 | 0 | i | 3,5,0 |||\n  2 |  | h | 0 | 0 | sh | -3,5,0 | Act_TanH ||\n" +
                     kUnitDash;
  std::string out = resave_net(text);
  EXPECT_TRUE(contains(out, " site name | site function\n-----------|------------------\n inhibit   | Site_Pi\n"
                            " excite    | Site_WeightedSum\n")) << out;
  // Wa comes from the units' own act funcs (Act_TanH: 8), not from the type.
  EXPECT_TRUE(contains(out, "name          | act func | out func     |sites\n")) << out;
  EXPECT_TRUE(contains(out, "LongeroutType | Act_Logistic | Out_Identity |\n")) << out;
  EXPECT_TRUE(contains(out, "no. | typeName      | unitName | act      | bias     | st | position | act func | out func | sites\n"))
      << out;
  // P = 2 (negative x): "%2d,%2d,%2d" and a position column 8 -> 8.
  EXPECT_TRUE(contains(out, "  2 |               | h        |  0.00000 |  0.00000 | sh  | -3, 5, 0 | Act_TanH |          | \n"))
      << out;
}

TEST(NetworkFile, TypeSectionWidthsComeFromUnitsNotTypes) {
  std::string text = header() +
                     "\n\ntype definition section :\n\nname | act func | out func |sites\n---|---|---|---\n"
                     "tB | Act_LogisticTbl | Out_Threshold05 |\n---|---|---|---\n" +
                     kUnitHead + "  1 |  | a | 1 | 0 | i | 1,1,0 |||\n" + kUnitDash;
  std::string out = resave_net(text);
  EXPECT_TRUE(contains(out, "tB   | Act_LogisticTbl | Out_Threshold05 |\n")) << out;
}

TEST(NetworkFile, TypedUnitsAndSites) {
  std::string text = header() +
                     "\n\nsite definition section :\n\n site name | site function\n----|----\n"
                     " s_one | Site_WeightedSum\n s_two | Site_Pi\n----|----\n"
                     "\n\ntype definition section :\n\nname | act func | out func |sites\n---|---|---|---\n"
                     "tA | Act_Identity | Out_Identity | s_one, s_two\n---|---|---|---\n" +
                     kUnitHead + "  1 |  | a | 1 | 0 | i | 1,1,0 |||\n  2 | tA | t | 0 | 0 | h | 2,1,0 |||\n" +
                     "  3 |  | u | 0 | 0 | h | 3,1,0 ||| s_two,\n  s_one\n" + kUnitDash +
                     connection_section("     2 | s_one | 1: 0.5\n         s_two | 1: 0.25\n     3 | s_one | 1: 1\n");
  NetworkFile net = read_net(text);
  EXPECT_EQ(net.units[1].type_name, "tA");
  EXPECT_EQ(net.units[1].act_func, "Act_Identity");
  ASSERT_EQ(net.unit_types[0].sites.size(), 2u);
  EXPECT_EQ(net.unit_types[0].sites[0], "s_two");  // memory order
  EXPECT_EQ(snns::unit_site_order(net, net.units[1]), (std::vector<std::string>{"s_one", "s_two"}));
  EXPECT_EQ(net.units[2].sites, (std::vector<std::string>{"s_one", "s_two"}));
  std::string out = snns::write_network_file(net, kNetDate);
  // Typed units: "|||" and no sites; the act func column counts them (12).
  EXPECT_TRUE(contains(out, "  2 | tA       | t        |  0.00000 |  0.00000 | h  | 2,1,0    |||\n")) << out;
  EXPECT_TRUE(contains(out, "tA   | Act_Identity | Out_Identity | s_two,\n" + std::string(37, ' ') + "s_one\n")) << out;
  EXPECT_TRUE(contains(out, "||| s_one,\n")) << out;
  EXPECT_TRUE(contains(out, "     2 | s_one | 1: 0.50000\n         s_two | 1: 0.25000\n")) << out;
  EXPECT_EQ(resave_net(resave_net(out)).substr(40), out.substr(40));  // double round trip
}

TEST(NetworkFile, TacomaExtrasWrittenOnlyForTacomaUnits) {
  std::string text = header() + kUnitHead + "  1 |  | a | 1 | 0 | i | 1,1,0 |||\n  2 |  | b | 0 | 0 | h | 2,1,0 | Act_TACOMA ||\n" +
                     "  3 |  | c | 0 | 0 | o | 3,1,0 |||\n" + kUnitDash +
                     connection_section("     2 |      | 1: 0.5 ( 0.5, 0.25)\n     3 |      | 2: 1 (0.5,0.5)\n");
  NetworkFile net = read_net(text);
  EXPECT_FLOAT_EQ(net.units[1].links[0].tacoma_a, 0.5f);
  EXPECT_FLOAT_EQ(net.units[1].links[0].tacoma_b, 0.25f);
  std::string out = snns::write_network_file(net, kNetDate);
  EXPECT_TRUE(contains(out, "     2 |      | 1: 0.50000 ( 0.50000, 0.25000) \n")) << out;
  EXPECT_TRUE(contains(out, "     3 |      | 2: 1.00000\n")) << out;
}

TEST(NetworkFile, SubnetSectionAndPresenceHeuristic) {
  std::string subnets = "\n\nsubnet definition section :\n\nsubnet | unitNo.\n-------|----\n     1 | 1, 3\n-------|----\n";
  std::string out = resave_net(simple() + subnets);
  EXPECT_TRUE(contains(out, "\n\nsubnet definition section :\n\nsubnet | unitNo.\n-------|" + std::string(123, '-') +
                            "\n     1 | 1, 3\n-------|" + std::string(123, '-') + "\n")) << out;
  EXPECT_EQ(out.substr(out.size() - 2), "-\n");
  // P4: default subnet 2, unit 1 in 2, unit 2 in 1 -> running maximum is
  // always 2 -> no section, unit 2's subnet is lost.
  std::string text = simple() + "\n\nsubnet definition section :\n\nsubnet | unitNo.\n-------|----\n     2 | 1\n     1 | 2\n-------|----\n";
  size_t at = text.find("unit definition section");
  std::string defaults =
      "\n\nunit default section :\n\nact | bias | st | subnet | layer | act func | out func\n---|---|---|---|---|---|---\n"
      " 0 | 0 | h | 2 | 1 | Act_Logistic | Out_Identity\n---|---|---|---|---|---|---\n\n\n";
  text.insert(at, defaults);
  NetworkFile net = read_net(text);
  EXPECT_EQ(net.units[1].subnet, 1);
  EXPECT_FALSE(contains(snns::write_network_file(net, kNetDate), "subnet definition section"));
}

TEST(NetworkFile, LayerWrapsAndSixteenBitValues) {
  std::string layers = "\n\nlayer definition section :\n\nlayer | unitNo.\n------|----\n 70000 | 3\n------|----\n";
  std::string text = header() + std::string(kUnitHead) + "  1 |  | a | 1 | 0 | i | 40000,5,0 |||\n  2 |  | b | 0 | 0 | i | 1,1,0 |||\n" +
                     "  3 |  | c | 0 | 0 | o | 1,1,0 |||\n" + kUnitDash + layers;
  NetworkFile net = read_net(text);
  EXPECT_EQ(net.units[0].x, -25536);
  EXPECT_EQ(net.units[2].layer, 4464);
  std::string out = snns::write_network_file(net, kNetDate);
  EXPECT_TRUE(contains(out, "| -25536,     5,     0 |||")) << out;
  EXPECT_TRUE(contains(out, " 4464 | 3\n")) << out;
}

TEST(NetworkFile, TimeDelaySectionForTdnn) {
  std::string td = "\n\ntime delay section :\n\n no. | LLN | LUN | Toff | Soff | Ctype\n-----|-----|-----|------|------|-------\n"
                   "   1 |   1 |   2 |    3 |    4 |     5\n-----|-----|-----|------|------|-------\n";
  std::string text = header("TimeDelayBackprop") + units3() + td;
  NetworkFile net = read_net(text);
  EXPECT_EQ(net.units[0].time_delay.ctype, 5);
  std::string out = snns::write_network_file(net, kNetDate);
  EXPECT_TRUE(contains(out, "   1 |   1 |   2 |    3 |    4 |     5\n   2 |   0 |   0 |    0 |    0 |     0\n")) << out;
  // Without a TDNN learning function the section is not written.
  EXPECT_FALSE(contains(resave_net(header() + units3() + td), "time delay"));
}

TEST(NetworkFile, TranslationSectionEndsWithAnEmptyLine) {
  std::string tr = "\n\n3D translation section :\n\n delta x | delta y |    z    \n---------|---------|---------\n"
                   "      -5 |      -1 |       8 \n---------|---------|---------\n";
  std::string out = resave_net(simple() + tr);
  EXPECT_EQ(out.substr(out.size() - 60), std::string(tr).substr(tr.size() - 59) + "\n");
}

TEST(NetworkFile, HeaderLinesInAnyOrderAndTitleSpacing) {
  std::string text = simple();
  std::string moved = "SNNS network definition file V1.4-3D\nupdate function : Topological_Order\nno.of units:3\n"
                      "networkname : t\ngenerated at whatever\nsource files :\nno. of connections : 2\n"
                      "no. of unit types : 0\nno. of site types : 0\nlearning function : Std_Backpropagation\n";
  std::string reordered = moved + text.substr(header().size());
  EXPECT_EQ(resave_net(reordered), resave_net(text));
  // A doubled space matches no title: at section level the reader stops there.
  std::string stopped = simple() + "\n\nlayer  definition section :\n\nthis is ignored\n";
  EXPECT_EQ(resave_net(stopped), resave_net(simple()));
}

TEST(NetworkFile, VersionTokenDecidesHeaderLinesAndDimensions) {
  // 2-D files: "x , y" positions, written back with z = 0.
  std::string two_d = header("Std_Backpropagation", "V1.4") + kUnitHead + "  1 |  | a | 1 | 0 | i | 3 , 5 |||\n" + kUnitDash;
  EXPECT_TRUE(contains(resave_net(two_d), "| 3,5,0    |||"));
  // Versions other than V1.4 / V2.1 have 8 header lines (no update function).
  std::string old = header("Std_Backpropagation", "V1.3-3D");
  old.erase(old.find("update function"));
  EXPECT_NO_THROW(read_net(old + units3()));
  EXPECT_EQ(net_file_error(header("Std_Backpropagation", "V3.0-3D") + units3()).message().rfind("Incompatible file format", 0), 0u);
  EXPECT_EQ(net_file_error("SNNS network definition file\n").message().rfind("Incompatible file format", 0), 0u);
}

TEST(NetworkFile, PruningHeaderHasElevenLines) {
  std::string text = header("PruningFeedForward") + "pruning function : OptimalBrainDamage\nsubordinate learning function : Rprop\n" + units3();
  std::string out = resave_net(text);
  EXPECT_TRUE(contains(out, "pruning function   : OptimalBrainDamage\nsubordinate learning function   : Rprop\n")) << out;
  EXPECT_EQ(net_file_error(header("PruningFeedForward") + units3()).line(), 16);
}

TEST(NetworkFile, RowsOver250CharactersCannotBeSaved) {
  std::string name(240, 'a');
  std::string text = header() + kUnitHead + "  1 |  | " + name + " | 1 | 0 | i | 1,1,0 |||\n" + kUnitDash;
  NetworkFile net = read_net(text);
  try {
    snns::write_network_file(net, kNetDate);
    FAIL() << "saved";
  } catch (const snns::NetworkSaveError& e) {
    // SNNS would have left the file up to the default section.
    EXPECT_TRUE(contains(e.partial_text(), "unit default section"));
    EXPECT_FALSE(contains(e.partial_text(), "unit definition section"));
  }
}

struct BadCase {
  const char* what;
  std::string text;
  const char* message;
  int line;
};

TEST(NetworkFile, RefusesWithSnnsMessages) {
  std::string u = units3();
  const BadCase cases[] = {
      {"not a net", "hello\n", "Incompatible file format", 1},
      {"unknown learning function", header("Backprop_threaded") + u, "Invalid learning function: Backprop_threaded", 13},
      {"empty name", [] { std::string h = header(); h.replace(h.find(": t\n"), 4, ":\n"); return h; }() + u, "Syntax error", 4},
      {"unit numbers", header() + kUnitHead + "  2 |  | a | 1 | 0 | i | 1,1,0 |||\n" + kUnitDash, "Invalid unit number", 0},
      {"st code", header() + kUnitHead + "  1 |  | a | 1 | 0 | I | 1,1,0 |||\n" + kUnitDash, "Topologic type invalid", 0},
      {"identifier", header() + kUnitHead + "  1 |  | 1a | 1 | 0 | i | 1,1,0 |||\n" + kUnitDash, "Symbol pattern invalid", 0},
      {"glued name", header() + kUnitHead + "  1 |  | a| 1 | 0 | i | 1,1,0 |||\n" + kUnitDash, "Symbol pattern invalid", 0},
      {"act func", header() + kUnitHead + "  1 |  | a | 1 | 0 | i | 1,1,0 | Act_Nope ||\n" + kUnitDash,
       "Invalid unit activation function", 0},
      {"out func", header() + kUnitHead + "  1 |  | a | 1 | 0 | i | 1,1,0 || Out_Nope |\n" + kUnitDash, "Invalid unit output function", 0},
      {"type", header() + kUnitHead + "  1 | tX | a | 1 | 0 | i | 1,1,0 |||\n" + kUnitDash, "Ftype symbol isn't defined", 0},
      {"site", header() + kUnitHead + "  1 |  | a | 1 | 0 | i | 1,1,0 ||| s1\n" + kUnitDash, "Site name isn't defined", 0},
      {"2 coordinates in -3D", header() + kUnitHead + "  1 |  | a | 1 | 0 | i | 1,1 |||\n" + kUnitDash, "Syntax error", 0},
      {"second comma after space", header() + kUnitHead + "  1 |  | a | 1 | 0 | i | 1,1 ,0 |||\n" + kUnitDash, "Syntax error", 0},
      {"dash line shape", header() + kUnitHead + "  1 |  | a | 1 | 0 | i | 1,1,0 |||\n----|----\n", "Syntax error", 0},
      {"missing trailer", header() + kUnitHead + "  1 |  | a | 1 | 0 | i | 1,1,0 |||\n", "Unexpected EOF", 0},
      {"malformed link", simple("     3 |      | 1 : 0.5\n"), "Syntax error", 0},
      {"unknown source", simple("     3 |      | 7: 0.5\n"), "Invalid unit number", 0},
      // glibc's %d saturates at 64 bits and keeps the low 32: -1, not 1.
      {"source past 2^64", simple("     3 |      | 18446744073709551617: 0.5\n"), "Invalid unit number: source -1", 0},
      {"duplicate link", simple("     3 |      | 1: 0.5, 1: 0.25\n"), "Creation of a link isn't permitted", 0},
      {"site on plain unit", simple("     3 | s1 | 1: 0.5\n"), "Current unit doesn't have sites", 0},
      {"no units", header() + "\n\nsite  definition section :\n", "No Units defined", 16},
      {"header title between sections", simple() + "\n\nsource files :\n", "Incompatible file format", 0},
  };
  for (const BadCase& c : cases) {
    FileError e = net_file_error(c.text);
    EXPECT_EQ(e.message().rfind(c.message, 0), 0u) << c.what << ": " << e.what();
    EXPECT_EQ(std::string(e.what()).rfind("t.net:", 0), 0u) << c.what << ": " << e.what();
    if (c.line) {
      EXPECT_EQ(e.line(), c.line) << c.what << ": " << e.what();
    }
  }
}

TEST(NetworkFile, CommentsCrLfAndSplitRows) {
  std::string text = "# top\n" + header() + kUnitHead + "  1 |\n |\n a | 1.0 | 0.0 | i | 1,1,0 |\n||  # trailing\n" +
                     "  2 |  | b | 0 | 0 | i | 2,1,0 |||\n  3 |  | c | 0 | 0.5 | o | 1,2,0 |||\n" + kUnitDash +
                     connection_section("     3 |      | 1: 0.5 # trailing\n     3 |      | 2: 0.25\n");
  NetworkFile net = read_net(text);
  EXPECT_EQ(net.units[0].name, "a");
  // As in SNNS, a comment right before the closing dash line makes the
  // reader take the dash line for a row.
  EXPECT_EQ(net_file_error(simple("     3 |      | 1: 0.5 # trailing\n")).message().rfind("Syntax error", 0), 0u);
  std::string crlf;
  for (char c : simple()) crlf += c == '\n' ? std::string("\r\n") : std::string(1, c);
  EXPECT_EQ(resave_net(crlf), resave_net(simple()));
}

}  // namespace

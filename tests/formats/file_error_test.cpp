// Where the readers say a file is wrong: what() stays one line
// "file:line: message (near "text")"; diagnostic() adds the column, the line
// and a caret under the spot.
#include <gtest/gtest.h>

#include <string>

#include "formats/error.h"
#include "formats/network_file.h"
#include "formats/pattern_file.h"

namespace {

using snns::FileError;

template <class Read>
FileError error_of(Read read) {
  try {
    read();
  } catch (const FileError& e) {
    return e;
  }
  ADD_FAILURE() << "accepted";
  return FileError("", 0, "");
}

FileError net_error(const std::string& text) {
  return error_of([&] { snns::read_network_file(text, "t.net"); });
}
FileError pat_error(const std::string& text) {
  return error_of([&] { snns::read_pattern_file(text, "t.pat"); });
}

// The caret line of a diagnostic: its third line.
std::string caret_line(const FileError& e) {
  std::string d = snns::diagnostic(e);
  size_t second = d.find('\n') + 1;
  size_t third = d.find('\n', second) + 1;
  return d.substr(third, d.find('\n', third) - third);
}

TEST(FileError, WhatStaysOneLineWithoutTheColumn) {
  FileError e("a.net", 3, "Syntax error: expected '|'", "x y", 5, "1 | x y");
  EXPECT_STREQ(e.what(), "a.net:3: Syntax error: expected '|' (near \"x y\")");
  EXPECT_EQ(e.column(), 5);
  EXPECT_EQ(e.source_line(), "1 | x y");
}

TEST(FileError, DiagnosticShowsTheLineAndACaret) {
  FileError e("a.net", 3, "Syntax error: expected '|'", "x y", 5, "1 | x y");
  EXPECT_EQ(snns::diagnostic(e),
            "a.net:3:5: Syntax error: expected '|' (near \"x y\")\n"
            "1 | x y\n"
            "    ^\n");
}

TEST(FileError, DiagnosticWithoutColumnIsTheOneLine) {
  FileError e("a.net", 13, "Invalid learning function: X");
  EXPECT_EQ(snns::diagnostic(e), "a.net:13: Invalid learning function: X\n");
}

TEST(FileError, DiagnosticShowsTabsAndControlCharactersAsOneCellEach) {
  FileError e("a.pat", 1, "syntax error", "x", 5, "\t\x01\xc3\xa9x\r");
  EXPECT_EQ(snns::diagnostic(e),
            "a.pat:1:5: syntax error (near \"x\")\n"
            " ???x\n"  // the CR of a CR LF line is not shown
            "    ^\n");
}

TEST(FileError, DiagnosticCutsALongLineAroundTheSpot) {
  std::string line(100, 'a');
  line += "X";
  line += std::string(100, 'b');
  FileError e("a.net", 2, "bad", "X", 101, line);
  std::string d = snns::diagnostic(e);
  // 76 characters around the spot, 38 of them before it.
  EXPECT_EQ(d, "a.net:2:101: bad (near \"X\")\n..." + std::string(38, 'a') + "X" +
                   std::string(37, 'b') + "...\n" + std::string(3 + 38, ' ') + "^\n");
  FileError start("a.net", 2, "bad", "a", 1, line);
  EXPECT_EQ(caret_line(start), "^");
  FileError end("a.net", 2, "bad", "b", 201, line);
  EXPECT_EQ(caret_line(end), std::string(3 + 75, ' ') + "^");
}

// .net: a header, then a unit table with one row.
std::string net(const std::string& row, const std::string& after = "") {
  return "SNNS network definition file V1.4-3D\ngenerated at x\n\nnetwork name : t\nsource files :\n"
         "no. of units : 1\nno. of connections : 0\nno. of unit types : 0\nno. of site types : 0\n\n\n"
         "learning function : Std_Backpropagation\nupdate function   : Topological_Order\n\n\n"
         "unit definition section :\n\n"
         "no. | typeName | unitName | act | bias | st | position | act func | out func | sites\n"
         "----|----------|----------|-----|------|----|----------|----------|----------|-------\n" +
         row + "\n" + after;
}
const int kRowLine = 20;
const char* kDash = "----|----------|----------|-----|------|----|----------|----------|----------|-------\n";
const std::string kGoodRow = "  1 |  | a | 1 | 0 | i | 1,1,0 |||";

std::string net_with_links(const std::string& rows) {
  return net(kGoodRow, kDash + std::string("\nconnection definition section :\n\ntarget | site | source:weight\n") +
                           "-------|------|--------\n" + rows + "\n-------|------|--------\n");
}
const int kLinkLine = 27;

TEST(NetworkFileError, PointsAtAWordThatIsWrong) {
  FileError e = net_error(net("  1 |  | a | 1 | 0 | I | 1,1,0 |||", kDash));
  EXPECT_EQ(e.line(), kRowLine);
  EXPECT_EQ(e.column(), 22);
  EXPECT_EQ(e.source_line(), "  1 |  | a | 1 | 0 | I | 1,1,0 |||");
  EXPECT_EQ(caret_line(e), std::string(21, ' ') + "^");
  EXPECT_EQ(snns::diagnostic(e).substr(0, snns::diagnostic(e).find('\n')),
            "t.net:20:22: Topologic type invalid: \"I\" (one of i, o, h, d, s, si, so, sh, sd) (near \"I | 1,1,0 |||\")");
}

TEST(NetworkFileError, PointsAtAnUnknownSource) {
  FileError e = net_error(net_with_links("     1 |      | 1: 0.5, 7: 0.5"));
  EXPECT_EQ(e.line(), kLinkLine);
  EXPECT_EQ(e.column(), 25);
  EXPECT_EQ(caret_line(e), std::string(24, ' ') + "^");
}

TEST(NetworkFileError, PointsInsideAWordWhereTheReaderStopped) {
  FileError e = net_error(net_with_links("     1 |      | 1:x"));
  EXPECT_EQ(e.line(), kLinkLine);
  EXPECT_EQ(e.column(), 19);
  EXPECT_EQ(std::string(e.what()), "t.net:27: Syntax error: expected a link \"source:weight\" (near \"1:x\")");
}

TEST(NetworkFileError, PointsAtAMalformedDashLine) {
  FileError e = net_error(net(kGoodRow, "----|----\n"));
  EXPECT_EQ(e.line(), kRowLine + 1);
  EXPECT_EQ(e.column(), 1);
  EXPECT_EQ(e.source_line(), "----|----");
  EXPECT_EQ(caret_line(e), "^");
}

TEST(NetworkFileError, PointsAtTheLastWordWhenTheFileEndsInATable) {
  FileError e = net_error(net(kGoodRow));
  EXPECT_EQ(e.line(), kRowLine);
  EXPECT_EQ(e.column(), 32);  // "|||"
  EXPECT_EQ(e.message(), "Unexpected EOF: the file ends inside a table (closing dash line missing?)");
}

TEST(NetworkFileError, PointsAtAnIndentedHeaderTitle) {
  FileError e = net_error(net(kGoodRow, std::string(kDash) + "\n   source files :\n"));
  EXPECT_EQ(e.line(), kRowLine + 3);
  EXPECT_EQ(e.column(), 4);
  EXPECT_EQ(caret_line(e), "   ^");
}

TEST(NetworkFileError, NoColumnForTheHeaderFunctionCheck) {
  std::string text = net(kGoodRow, kDash);
  text.replace(text.find("Std_Backpropagation"), 19, "Backprop_threaded");
  FileError e = net_error(text);
  EXPECT_EQ(e.line(), 13);
  EXPECT_EQ(e.column(), 0);
  EXPECT_EQ(snns::diagnostic(e), std::string(e.what()) + "\n");
}

// .pat: a header for two inputs, then `rest`.
std::string pat(const std::string& rest) {
  return "SNNS pattern definition file V3.2\ngenerated at now\n\nNo. of patterns : 1\nNo. of input units : 2\n" +
         rest;
}

TEST(PatternFileError, PointsAtTheToken) {
  FileError e = pat_error(pat("0 1\n  3\n"));
  EXPECT_EQ(e.line(), 7);
  EXPECT_EQ(e.column(), 3);
  EXPECT_EQ(e.source_line(), "  3");
  EXPECT_EQ(snns::diagnostic(e), "t.pat:7:3: to many patterns (near \"3\")\n  3\n  ^\n");
}

TEST(PatternFileError, CountsCrAsALineBreakAsTheScannerDoes) {
  // A lone CR before a blank is a line break for SNNS's scanner.
  FileError e = pat_error(pat("0 1 \r 3 \r\n"));
  EXPECT_EQ(e.line(), 7);
  EXPECT_EQ(e.column(), 2);
  EXPECT_EQ(e.source_line(), " 3 ");
}

TEST(PatternFileError, PointsAtAHeaderValue) {
  FileError e = pat_error("SNNS pattern definition file V3.2\ngenerated at now\nNo. of patterns : x\n");
  EXPECT_EQ(e.line(), 3);
  EXPECT_EQ(e.column(), 19);
  EXPECT_EQ(caret_line(e), std::string(18, ' ') + "^");
}

TEST(PatternFileError, NoColumnAtTheEndOfTheFile) {
  FileError e = pat_error(pat("0\n"));
  EXPECT_EQ(e.column(), 0);
  EXPECT_EQ(snns::diagnostic(e), std::string(e.what()) + "\n");
}

}  // namespace

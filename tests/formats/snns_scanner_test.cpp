// The .net loader's scanner alone: each conversion, whitespace, pushback,
// the end of input, the 250-character limit and positions.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "formats/snns_scanner.h"

namespace {

using snns::DashLine;
using snns::Found;
using snns::SnnsScanner;
using snns::Symbol;

// The rest of the input, read character by character.
std::string rest(SnnsScanner& in) {
  std::string out;
  for (int c = in.get(); c != SnnsScanner::kEof; c = in.get()) out += static_cast<char>(c);
  return out;
}

TEST(SnnsScanner, GetAndOneCharacterPushback) {
  SnnsScanner in("ab");
  EXPECT_EQ(in.get(), 'a');
  in.unget('a');
  EXPECT_EQ(in.get(), 'a');
  EXPECT_EQ(in.get(), 'b');
  EXPECT_EQ(in.get(), SnnsScanner::kEof);
  in.unget(SnnsScanner::kEof);  // pushing back the end leaves the stream at the end
  EXPECT_EQ(in.get(), SnnsScanner::kEof);
  EXPECT_EQ(in.offset(), 2u);
}

TEST(SnnsScanner, BytesAboveAsciiAreNotTheEnd) {
  SnnsScanner in("\xff");
  EXPECT_EQ(in.get(), 0xff);
  EXPECT_EQ(in.get(), SnnsScanner::kEof);
}

TEST(SnnsScanner, IntegerSkipsAnyWhitespaceAndLeavesTheRest) {
  SnnsScanner in(" \t\r\n\v\f-42|x");
  EXPECT_EQ(in.integer(), -42);
  EXPECT_EQ(rest(in), "|x");
}

TEST(SnnsScanner, IntegerFailsWithoutDigitsAndKeepsTheMismatch) {
  SnnsScanner in("  x1");
  EXPECT_EQ(in.integer(), std::nullopt);
  EXPECT_EQ(rest(in), "x1");
  SnnsScanner sign("+|");
  EXPECT_EQ(sign.integer(), std::nullopt);
  EXPECT_EQ(rest(sign), "|");  // the sign stays read, as in glibc
  SnnsScanner end("   ");
  EXPECT_EQ(end.integer(), std::nullopt);
}

TEST(SnnsScanner, IntegerOutOfRangeAsGlibcStoresIt) {
  EXPECT_EQ(SnnsScanner("4294967297").integer(), 1);  // the low 32 bits
  EXPECT_EQ(SnnsScanner("99999999999999999999").integer(), -1);  // LLONG_MAX's low bits
  EXPECT_EQ(SnnsScanner("-99999999999999999999").integer(), 0);  // LLONG_MIN's low bits
  EXPECT_EQ(SnnsScanner("2147483648").integer(), -2147483647 - 1);
  // Past 2^64 the digits must not wrap around: still LLONG_MAX, LLONG_MIN.
  EXPECT_EQ(SnnsScanner("18446744073709551617").integer(), -1);
  EXPECT_EQ(SnnsScanner("222222222222222008416").integer(), -1);
  EXPECT_EQ(SnnsScanner("-18446744073709551617").integer(), 0);
  EXPECT_EQ(SnnsScanner("9223372036854775807").integer(), -1);
  EXPECT_EQ(SnnsScanner("-9223372036854775808").integer(), 0);
  EXPECT_EQ(SnnsScanner("-9223372036854775807").integer(), 1);
}

TEST(SnnsScanner, IntegerFieldWidthCountsTheSign) {
  SnnsScanner in("123456");
  EXPECT_EQ(in.integer(4), 1234);
  EXPECT_EQ(rest(in), "56");
  SnnsScanner neg("-12345");
  EXPECT_EQ(neg.integer(4), -123);
  EXPECT_EQ(SnnsScanner("-5").integer(1), std::nullopt);
}

TEST(SnnsScanner, RealReadsWhatCanStillBecomeANumber) {
  SnnsScanner in(" 0.5e-3,");
  EXPECT_EQ(in.real(), 0.5e-3f);
  EXPECT_EQ(rest(in), ",");
  EXPECT_EQ(SnnsScanner("-.25").real(), -0.25f);
  EXPECT_EQ(SnnsScanner("0x1p3").real(), 8.0f);
  EXPECT_EQ(SnnsScanner("INFINITY").real(), HUGE_VALF);
  EXPECT_TRUE(std::isnan(*SnnsScanner("nan").real()));
}

TEST(SnnsScanner, RealRefusesAnIncompletePrefixButConsumesIt) {
  SnnsScanner in("1e|");
  EXPECT_EQ(in.real(), std::nullopt);
  EXPECT_EQ(rest(in), "|");
  SnnsScanner minus("- 1");
  EXPECT_EQ(minus.real(), std::nullopt);
  EXPECT_EQ(rest(minus), " 1");
  SnnsScanner infi("infix");
  EXPECT_EQ(infi.real(), std::nullopt);
  EXPECT_EQ(rest(infi), "x");
  EXPECT_EQ(SnnsScanner("").real(), std::nullopt);
}

TEST(SnnsScanner, WordIsARunOfNonWhitespaceUpTo250) {
  SnnsScanner in("  a|b,c d");
  EXPECT_EQ(in.word(), "a|b,c");
  EXPECT_EQ(rest(in), " d");
  const std::string long_word(300, 'w');
  SnnsScanner cut(long_word);
  EXPECT_EQ(cut.word(), std::string(250, 'w'));
  EXPECT_EQ(rest(cut), std::string(50, 'w'));
  EXPECT_EQ(SnnsScanner(" \n ").word(), std::nullopt);
}

TEST(SnnsScanner, LiteralsSpaceMatchesAnyWhitespaceOrNone) {
  SnnsScanner in("target|\n\tsite   |x");
  EXPECT_EQ(in.literals(" target | site |"), Found::Yes);
  EXPECT_EQ(rest(in), "x");
  SnnsScanner mismatch("ab");
  EXPECT_EQ(mismatch.literals("ax"), Found::No);
  EXPECT_EQ(rest(mismatch), "b");
  SnnsScanner end("a  ");
  EXPECT_EQ(end.literals("a b"), Found::End);
  EXPECT_EQ(SnnsScanner("a").literals("a "), Found::Yes);
}

TEST(SnnsScanner, CharacterSkipsNoWhitespace) {
  SnnsScanner in(" ,");
  EXPECT_FALSE(in.character(','));
  EXPECT_EQ(rest(in), " ,");
}

TEST(SnnsScanner, PipeNewlineLetterAndComma) {
  SnnsScanner in("  |  \n x , \n y");
  EXPECT_EQ(in.pipe(), Found::Yes);
  EXPECT_EQ(in.newline(), Found::Yes);
  EXPECT_EQ(in.pipe(), Found::No);
  EXPECT_EQ(in.letter(), Found::Yes);
  EXPECT_EQ(in.get(), 'x');
  EXPECT_EQ(in.comma(), Found::Yes);  // takes the whitespace after it too
  EXPECT_EQ(in.offset(), 13u);
  EXPECT_EQ(in.comma(), Found::No);
  EXPECT_EQ(rest(in), "y");
  EXPECT_EQ(in.pipe(), Found::End);
  EXPECT_EQ(in.comma(), Found::End);
  EXPECT_EQ(in.letter(), Found::End);
  EXPECT_EQ(in.newline(), Found::End);
  SnnsScanner digit(" 7");
  EXPECT_EQ(digit.letter(), Found::No);
  EXPECT_EQ(rest(digit), "7");
}

TEST(SnnsScanner, SymbolStopsAtCommaPipeAndNonPrintable) {
  SnnsScanner in(" s1,s2|x\ty");
  Symbol s = in.symbol();
  EXPECT_EQ(s.status, Symbol::Ok);
  EXPECT_EQ(s.text, "s1");
  EXPECT_EQ(in.symbol().status, Symbol::Empty);  // at ','
  EXPECT_EQ(rest(in), ",s2|x\ty");
  EXPECT_EQ(SnnsScanner("  ").symbol().status, Symbol::End);
}

TEST(SnnsScanner, SymbolLongerThan250IsReadToItsEndAndRefused) {
  const std::string longest = std::string(250, 's') + "|";
  SnnsScanner ok(longest);
  EXPECT_EQ(ok.symbol().text.size(), 250u);
  const std::string too_long = std::string(251, 's') + "|";
  SnnsScanner in(too_long);
  EXPECT_EQ(in.symbol().status, Symbol::TooLong);
  EXPECT_EQ(rest(in), "|");
}

TEST(SnnsScanner, DashLine) {
  SnnsScanner in("---|--|-- \nx");
  EXPECT_EQ(in.dash_line(2), DashLine::Yes);
  EXPECT_EQ(rest(in), "x");
  SnnsScanner too_few("---|--\n");
  EXPECT_EQ(too_few.dash_line(2), DashLine::Malformed);
  SnnsScanner no("x---");
  EXPECT_EQ(no.dash_line(1), DashLine::No);
  EXPECT_EQ(rest(no), "x---");
  SnnsScanner number("-5 |");
  EXPECT_EQ(number.dash_line(1), DashLine::No);
  EXPECT_EQ(rest(number), " |");  // what was read of it stays read, as in SNNS
  SnnsScanner trailing("--|-- x\n");
  EXPECT_EQ(trailing.dash_line(1), DashLine::No);
  EXPECT_EQ(rest(trailing), "x\n");
  EXPECT_EQ(SnnsScanner("--|--").dash_line(1), DashLine::End);
  EXPECT_EQ(SnnsScanner("--|--  ").dash_line(1), DashLine::End);
}

TEST(SnnsScanner, SkipCommentsAndSpace) {
  SnnsScanner in("  # one\n\t# two\n  x # not a comment");
  EXPECT_TRUE(in.skip_comments());
  EXPECT_EQ(in.get(), 'x');
  EXPECT_TRUE(in.skip_space());
  EXPECT_EQ(in.get(), '#');
  EXPECT_FALSE(SnnsScanner(" # only a comment").skip_comments());
  EXPECT_FALSE(SnnsScanner(" \n ").skip_space());
}

TEST(SnnsScanner, ReadLineStopsAfterNewlineOr250Characters) {
  SnnsScanner in("ab\ncd");
  EXPECT_EQ(in.read_line(), "ab\n");
  EXPECT_EQ(in.read_line(), "cd");
  EXPECT_EQ(in.read_line(), "");
  const std::string text = std::string(260, 'l') + "\n";
  SnnsScanner long_line(text);
  EXPECT_EQ(long_line.read_line(), std::string(250, 'l'));
  EXPECT_EQ(long_line.read_line(), std::string(10, 'l') + "\n");
}

TEST(SnnsScanner, PositionsAndLines) {
  SnnsScanner in("ab\n\ncde\nf");
  EXPECT_EQ(in.position(0).line, 1);
  EXPECT_EQ(in.position(0).column, 1);
  EXPECT_EQ(in.position(2).column, 3);  // the newline itself ends line 1
  EXPECT_EQ(in.position(3).line, 2);
  EXPECT_EQ(in.position(3).column, 1);
  EXPECT_EQ(in.position(6).line, 3);
  EXPECT_EQ(in.position(6).column, 3);
  EXPECT_EQ(in.position(9).line, 4);  // the end of input
  EXPECT_EQ(in.position(9).column, 2);
  EXPECT_EQ(in.line_text(6), "cde");
  EXPECT_EQ(in.line_text(3), "");
  EXPECT_EQ(in.line_text(9), "f");
  in.word();
  EXPECT_EQ(in.position().column, 3);
}

}  // namespace

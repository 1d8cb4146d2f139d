// The batch language's scanner: every token and its spellings, numbers as
// flex's longest match cuts them, strings, comments, positions, errors.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "lib/batch/lexer.h"

namespace {

using batch::Tok;
using batch::Token;

std::vector<Token> lex(const std::string& text, std::vector<batch::Diagnostic>* errors = nullptr) {
  std::vector<batch::Diagnostic> found;
  std::vector<Token> tokens = batch::tokenize(text, found);
  if (errors) *errors = found;
  else EXPECT_TRUE(found.empty()) << text << ": " << found.front().message;
  return tokens;
}

std::vector<Tok> kinds(const std::string& text) {
  std::vector<Tok> out;
  for (const Token& t : lex(text)) out.push_back(t.kind);
  return out;
}

TEST(BatchLexer, Keywords) {
  EXPECT_EQ(kinds("for to do endfor if then else endif while endwhile repeat until break continue"),
            (std::vector<Tok>{Tok::For, Tok::To, Tok::Do, Tok::EndFor, Tok::If, Tok::Then, Tok::Else, Tok::EndIf,
                              Tok::While, Tok::EndWhile, Tok::Repeat, Tok::Until, Tok::Break, Tok::Continue,
                              Tok::End}));
}

TEST(BatchLexer, KeywordsAreWholeWordsAndCaseSensitive) {
  // flex prefers the longer identifier; keywords are lower case.
  EXPECT_EQ(kinds("format For endfor2 TRUEs true"),
            (std::vector<Tok>{Tok::Ident, Tok::Ident, Tok::Ident, Tok::Ident, Tok::Ident, Tok::End}));
  EXPECT_EQ(kinds("TRUE FALSE _a1"), (std::vector<Tok>{Tok::True, Tok::False, Tok::Ident, Tok::End}));
}

TEST(BatchLexer, EveryOperatorSpelling) {
  EXPECT_EQ(kinds("not ! sqrt ln log ^ ** div mod % and && or || := = == <> != < <= =< > >= => + - * / ( ) ,"),
            (std::vector<Tok>{Tok::Not, Tok::Not, Tok::Sqrt, Tok::Ln, Tok::Log, Tok::Pow, Tok::Pow, Tok::Div,
                              Tok::Mod, Tok::Mod, Tok::And, Tok::And, Tok::Or, Tok::Or, Tok::Assign, Tok::Assign,
                              Tok::Eq, Tok::NotEq, Tok::NotEq, Tok::Less, Tok::LessEq, Tok::LessEq, Tok::Greater,
                              Tok::GreaterEq, Tok::GreaterEq, Tok::Plus, Tok::Minus, Tok::Times, Tok::Slash,
                              Tok::LParen, Tok::RParen, Tok::Comma, Tok::End}));
}

TEST(BatchLexer, LongestOperatorWins) {
  // "=<" is one token, "==" too; "a=-1" is '=' then '-'.
  EXPECT_EQ(kinds("a=<b"), (std::vector<Tok>{Tok::Ident, Tok::LessEq, Tok::Ident, Tok::End}));
  EXPECT_EQ(kinds("a=-1"), (std::vector<Tok>{Tok::Ident, Tok::Assign, Tok::Minus, Tok::Int, Tok::End}));
  EXPECT_EQ(kinds("!=!"), (std::vector<Tok>{Tok::NotEq, Tok::Not, Tok::End}));
  EXPECT_EQ(kinds("***"), (std::vector<Tok>{Tok::Pow, Tok::Times, Tok::End}));
}

TEST(BatchLexer, Numbers) {
  const std::vector<Token> t = lex("42 1.5 .5 1e3 0.7E-12 2e+2 007");
  ASSERT_EQ(t.size(), 8u);
  EXPECT_EQ(t[0].kind, Tok::Int);
  EXPECT_EQ(t[0].int_value, 42);
  EXPECT_EQ(t[1].kind, Tok::Real);
  EXPECT_EQ(t[1].real_value, 1.5);
  EXPECT_EQ(t[2].kind, Tok::Real);
  EXPECT_EQ(t[2].real_value, 0.5);
  EXPECT_EQ(t[3].kind, Tok::Real);
  EXPECT_EQ(t[3].real_value, 1000.0);
  EXPECT_EQ(t[4].kind, Tok::Real);
  EXPECT_EQ(t[4].real_value, 0.7E-12);
  EXPECT_EQ(t[5].real_value, 200.0);
  EXPECT_EQ(t[6].kind, Tok::Int);
  EXPECT_EQ(t[6].int_value, 7);
}

TEST(BatchLexer, NumbersCutAsFlexDoes) {
  // "1e" is 1 then the name e; "3abc" is 3 then abc; "1.5.5" is 1.5 then .5.
  EXPECT_EQ(kinds("1e"), (std::vector<Tok>{Tok::Int, Tok::Ident, Tok::End}));
  EXPECT_EQ(kinds("3abc"), (std::vector<Tok>{Tok::Int, Tok::Ident, Tok::End}));
  EXPECT_EQ(kinds("1.5.5"), (std::vector<Tok>{Tok::Real, Tok::Real, Tok::End}));
  EXPECT_EQ(kinds("1e+"), (std::vector<Tok>{Tok::Int, Tok::Ident, Tok::Plus, Tok::End}));
}

TEST(BatchLexer, IntegerOutOfRangeIsAnError) {
  std::vector<batch::Diagnostic> errors;
  lex("x := 2147483647\ny := 2147483648", &errors);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].line, 2);
  EXPECT_EQ(errors[0].column, 6);
}

TEST(BatchLexer, StringsKeepTheirTextWithoutQuotes) {
  const std::vector<Token> t = lex("\"a b # not a comment\" \"x\"");
  ASSERT_EQ(t.size(), 3u);
  EXPECT_EQ(t[0].kind, Tok::String);
  EXPECT_EQ(t[0].text, "a b # not a comment");
  EXPECT_EQ(t[1].text, "x");
}

TEST(BatchLexer, StringErrors) {
  std::vector<batch::Diagnostic> errors;
  lex("a := \"\"\nb := \"x\ty\"\nc := \"open\nd := 1", &errors);
  ASSERT_EQ(errors.size(), 3u);
  EXPECT_EQ(errors[0].message, "empty string");  // batchman's message
  EXPECT_EQ(errors[0].line, 1);
  EXPECT_EQ(errors[0].column, 6);
  EXPECT_EQ(errors[1].message, "invalid character in string: a tab");
  EXPECT_EQ(errors[1].line, 2);
  EXPECT_EQ(errors[1].column, 8);
  EXPECT_EQ(errors[2].line, 3);
  EXPECT_NE(errors[2].message.find("unterminated"), std::string::npos);
}

TEST(BatchLexer, CommentsAndDelimiters) {
  EXPECT_EQ(kinds("a # comment ; not a delimiter\nb;c"),
            (std::vector<Tok>{Tok::Ident, Tok::Delimiter, Tok::Ident, Tok::Delimiter, Tok::Ident, Tok::End}));
  // A DOS line end is one line end.
  EXPECT_EQ(kinds("a\r\nb"), (std::vector<Tok>{Tok::Ident, Tok::Delimiter, Tok::Ident, Tok::End}));
}

TEST(BatchLexer, PositionsAreLineAndByteColumn) {
  const std::vector<Token> t = lex("a := 1\n\tb  = 2");
  EXPECT_EQ(t[0].line, 1);
  EXPECT_EQ(t[0].column, 1);
  EXPECT_EQ(t[2].column, 6);
  EXPECT_EQ(t[4].line, 2);  // b
  EXPECT_EQ(t[4].column, 2);
  EXPECT_EQ(t[5].column, 5);  // =
}

TEST(BatchLexer, StrayCharactersAreReportedWithBatchmansText) {
  std::vector<batch::Diagnostic> errors;
  const std::vector<Token> t = lex("a & b\n  x := 5.", &errors);
  ASSERT_EQ(errors.size(), 2u);
  EXPECT_EQ(errors[0].message, "don't know what to do with the &");
  EXPECT_EQ(errors[0].column, 3);
  EXPECT_EQ(errors[1].message, "don't know what to do with the .");
  EXPECT_EQ(errors[1].line, 2);
  EXPECT_EQ(errors[1].column, 9);
  EXPECT_EQ(t[1].kind, Tok::Invalid);
}

}  // namespace

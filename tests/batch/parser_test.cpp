// The batch language's parser: every construct, statement separation,
// precedence and associativity (seen through evaluation), and every error
// with its line and column.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "formats/error.h"
#include "stand_in.h"

namespace {

using batch::Stmt;
using batch_test::printed;
using batch_test::StandInCalls;
using batch_test::syntax_errors;
using Errors = std::vector<std::string>;

batch::Program parse_ok(const std::string& text) {
  StandInCalls calls;
  return batch::parse(text, "t.bat", calls);
}

TEST(BatchParser, EveryStatement) {
  const batch::Program p = parse_ok(
      "a := 1\n"
      "b = 2\n"
      "print(a, b)\n"
      "for i := 1 to 3 do print(i) endfor\n"
      "while a < 3 do a := a + 1 endwhile\n"
      "repeat a := a - 1 until a == 0\n"
      "if a == 0 then print(1) else print(2) endif\n"
      "if TRUE then break endif\n"
      "continue\n"
      "loadNet(\"x.net\")\n");
  ASSERT_EQ(p.body.size(), 10u);
  const Stmt::Kind expected[] = {Stmt::Kind::Assign, Stmt::Kind::Assign, Stmt::Kind::Call,   Stmt::Kind::For,
                                 Stmt::Kind::While,  Stmt::Kind::Repeat, Stmt::Kind::If,     Stmt::Kind::If,
                                 Stmt::Kind::Continue, Stmt::Kind::Call};
  for (size_t i = 0; i < p.body.size(); ++i) EXPECT_EQ(p.body[i]->kind, expected[i]) << i;
  EXPECT_EQ(p.body[2]->args.size(), 2u);
  EXPECT_EQ(p.body[6]->else_body.size(), 1u);
  EXPECT_FALSE(p.body[7]->body[0]->in_loop);
  EXPECT_FALSE(p.body[8]->in_loop);
  EXPECT_EQ(p.variables, (std::vector<std::string>{"a", "b", "i"}));
}

TEST(BatchParser, BreakAndContinueKnowWhetherTheyAreInALoop) {
  const batch::Program p = parse_ok("while TRUE do if TRUE then continue endif\nbreak endwhile");
  const Stmt& loop = *p.body[0];
  EXPECT_TRUE(loop.body[0]->body[0]->in_loop);
  EXPECT_TRUE(loop.body[1]->in_loop);
}

TEST(BatchParser, StatementSeparators) {
  // Newlines and ';' separate; blocks need none around their statements;
  // empty statements anywhere.
  EXPECT_NO_THROW(parse_ok("a := 1; b := 2;;\n\n;print(a)"));
  EXPECT_NO_THROW(parse_ok("for i := 2 to 5 do print (\" here we are: \", i) endfor"));
  EXPECT_NO_THROW(parse_ok("if TRUE then\n\n print(1)\n\nelse\nendif"));
  EXPECT_NO_THROW(parse_ok("repeat\nuntil TRUE"));
  EXPECT_NO_THROW(parse_ok("print()"));
  EXPECT_NO_THROW(parse_ok(""));
  EXPECT_NO_THROW(parse_ok("# only a comment"));
}

TEST(BatchParser, TwoStatementsOnALineNeedASeparator) {
  EXPECT_EQ(syntax_errors("a := 1 b := 2"),
            (Errors{"1:8: syntax error: unexpected a name, expecting the end of the statement"}));
}

TEST(BatchParser, Precedence) {
  EXPECT_EQ(printed("2 + 3 * 4 ^ 2"), "50");
  EXPECT_EQ(printed("(2 + 3) * 4"), "20");
  EXPECT_EQ(printed("17 - 4 * 5 + (2 * ln 5) / 0.3"), "7.72959");
  EXPECT_EQ(printed("10 - 4 - 3"), "3");      // left-associative
  EXPECT_EQ(printed("2 ^ 3 ^ 2"), "64");      // '^' too, as in batchman's grammar
  EXPECT_EQ(printed("100 / 10 / 5"), "2");
  EXPECT_EQ(printed("-2 ^ 2"), "4");          // the sign binds tighter than '^'
  EXPECT_EQ(printed("sqrt 16 + 9"), "13");    // so do sqrt, ln, log
  EXPECT_EQ(printed("sqrt (16 + 9)"), "5");
  EXPECT_EQ(printed("sqrt 16 ^ 2"), "16");
  EXPECT_EQ(printed("2 * -3"), "-6");
  EXPECT_EQ(printed("- - 3"), "3");
  EXPECT_EQ(printed("+ 3"), "3");
  EXPECT_EQ(printed("1 + 2 < 4"), "TRUE");    // comparisons looser than arithmetic
  EXPECT_EQ(printed("1 < 2 == TRUE"), "TRUE");  // and tighter than equality
  EXPECT_EQ(printed("not FALSE == TRUE"), "TRUE");  // not binds tightest: (not FALSE) == TRUE
  // 'and' and 'or' share one level, left to right: (TRUE or TRUE) and FALSE
  EXPECT_EQ(printed("TRUE or TRUE and FALSE"), "FALSE");
  EXPECT_EQ(printed("FALSE and TRUE or TRUE"), "TRUE");
  EXPECT_EQ(printed("7 mod 4 * 2"), "6");     // mod, div, *, / share one level
  EXPECT_EQ(printed("7 * 4 mod 5"), "3");
}

TEST(BatchParser, CallsMustBeKnown) {
  EXPECT_NO_THROW(parse_ok("setSeed(1)\nexecute(\"true\")\nexit()"));
  EXPECT_EQ(syntax_errors("print(1)\nnoSuchCall(1, 2)\n"), (Errors{"2:1: Function name invalid"}));
  EXPECT_EQ(syntax_errors("5(1)"), (Errors{"1:1: Function name invalid"}));
}

TEST(BatchParser, ErrorsWithLineAndColumn) {
  EXPECT_EQ(syntax_errors("a := "), (Errors{"1:6: syntax error: unexpected the end of the program, expecting a value"}));
  EXPECT_EQ(syntax_errors("a := (1 + 2"),
            (Errors{"1:12: syntax error: unexpected the end of the program, expecting ')'"}));
  EXPECT_EQ(syntax_errors("for i = 1 do print(i) endfor"),
            (Errors{"1:11: syntax error: unexpected 'do', expecting 'to'"}));
  EXPECT_EQ(syntax_errors("for 1 to 3 do endfor"),
            (Errors{"1:7: syntax error: unexpected 'to', expecting ':='"}));
  EXPECT_EQ(syntax_errors("while TRUE print(1) endwhile"),
            (Errors{"1:12: syntax error: unexpected a name, expecting 'do'"}));
  EXPECT_EQ(syntax_errors("if TRUE then\n  print(1)\n"),
            (Errors{"3:1: syntax error: unexpected the end of the program, expecting 'else' or 'endif'"}));
  EXPECT_EQ(syntax_errors("repeat print(1)"),
            (Errors{"1:16: syntax error: unexpected the end of the program, expecting 'until'"}));
  EXPECT_EQ(syntax_errors("x\n"), (Errors{"1:2: syntax error: unexpected the end of the statement, expecting ':=' or "
                                          "'(' after a name 'x'"}));
  EXPECT_EQ(syntax_errors("  ) := 1"), (Errors{"1:3: syntax error: unexpected ')', expecting a statement"}));
  EXPECT_EQ(syntax_errors("endif"), (Errors{"1:1: syntax error: unexpected 'endif', expecting the end of the statement"}));
  EXPECT_EQ(syntax_errors("print(1,)"), (Errors{"1:9: syntax error: unexpected ')', expecting a value"}));
  EXPECT_EQ(syntax_errors("a := sqrt"),
            (Errors{"1:10: syntax error: unexpected the end of the program, expecting a value"}));
}

TEST(BatchParser, ReportsEveryErrorAndRecovers) {
  // One message a mistake: the parser skips to the statement's end.
  EXPECT_EQ(syntax_errors("a := * 2\nb := 1\nc := 2 +\nfor i := 1 to 3 do\n  d := )\nendfor\nprint(x"),
            (Errors{"1:6: syntax error: unexpected '*', expecting a value",
                    "3:9: syntax error: unexpected the end of the statement, expecting a value",
                    "5:8: syntax error: unexpected ')', expecting a value",
                    "7:8: syntax error: unexpected the end of the program, expecting ')'"}));
  // A scanner error is reported once, not again by the parser.
  EXPECT_EQ(syntax_errors("a := 1 & 2\nb := \"\""),
            (Errors{"1:8: don't know what to do with the &", "2:6: empty string"}));
}

TEST(BatchParser, DiagnosticHasTheLineAndACaret) {
  StandInCalls calls;
  try {
    batch::parse("a := 1\nb := (a +* 2)\n", "prog.bat", calls);
    FAIL() << "parsed";
  } catch (const batch::SyntaxErrors& e) {
    ASSERT_EQ(e.errors().size(), 1u);
    EXPECT_EQ(snns::diagnostic(e.errors()[0]),
              "prog.bat:2:10: syntax error: unexpected '*', expecting a value (near \"*\")\n"
              "b := (a +* 2)\n"
              "         ^\n");
  }
}

TEST(BatchParser, TooDeepNestingIsAnErrorNotACrash) {
  const std::string deep = "a := " + std::string(5000, '(') + "1" + std::string(5000, ')');
  const Errors e = syntax_errors(deep);
  ASSERT_FALSE(e.empty());
  EXPECT_NE(e[0].find("nested too deeply"), std::string::npos);
  std::string loops;
  for (int i = 0; i < 500; ++i) loops += "while TRUE do\n";
  EXPECT_FALSE(syntax_errors(loops).empty());
}

}  // namespace

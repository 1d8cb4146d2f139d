// The batch interpreter: batchman's types, conversions and printing
// (icopjmp.c, special_jacket.c), its loops, break and continue, undefined
// variables, run-time errors with their place, exit(), execute() and the
// SNNS calls through the Calls interface.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "stand_in.h"

namespace {

using batch_test::Outcome;
using batch_test::printed;
using batch_test::run_program;

TEST(BatchValues, Printing) {
  EXPECT_EQ(printed("42"), "42");
  EXPECT_EQ(printed("-7"), "-7");
  EXPECT_EQ(printed("1.5"), "1.5");
  EXPECT_EQ(printed("1e3"), "1000");  // %g
  EXPECT_EQ(printed("0.7E-12"), "7e-13");
  EXPECT_EQ(printed("3.0 / 7"), "0.428571");
  EXPECT_EQ(printed("123456789.0"), "1.23457e+08");
  EXPECT_EQ(printed("TRUE"), "TRUE");
  EXPECT_EQ(printed("FALSE"), "FALSE");
  EXPECT_EQ(printed("\"text\""), "text");
  EXPECT_EQ(printed("never_set"), "<undef>");
  EXPECT_EQ(printed("\"a\", 1, \" \", 2.5, TRUE"), "a1 2.5TRUE");  // arguments printed one after another
  EXPECT_EQ(run_program("print()").printed, "\n");
}

TEST(BatchValues, IntegerArithmetic) {
  EXPECT_EQ(printed("5 + 2"), "7");
  EXPECT_EQ(printed("5 - 7"), "-2");
  EXPECT_EQ(printed("5 * 2"), "10");
  EXPECT_EQ(printed("7 div 2"), "3");
  EXPECT_EQ(printed("-7 div 2"), "-3");  // C's truncation
  EXPECT_EQ(printed("7 mod 3"), "1");
  EXPECT_EQ(printed("-7 mod 3"), "-1");
  EXPECT_EQ(printed("7 % -3"), "1");
  EXPECT_EQ(printed("2147483647 + 1"), "-2147483648");  // C ints wrap
  EXPECT_EQ(printed("65536 * 65536"), "0");
  EXPECT_EQ(printed("(-2147483647 - 1) div -1"), "-2147483648");
  EXPECT_EQ(printed("(-2147483647 - 1) mod -1"), "0");
}

TEST(BatchValues, DivisionAndPowerAreReal) {
  EXPECT_EQ(printed("10 / 4"), "2.5");
  EXPECT_EQ(printed("9 / 3"), "3");  // the real 3, printed by %g ...
  EXPECT_EQ(printed("\"x\" + 9 / 3"), "x3.000000");  // ... as joining to a string shows
  EXPECT_EQ(printed("5 ^ 2"), "25");
  EXPECT_EQ(printed("\"x\" + 5 ^ 2"), "x25.000000");
  EXPECT_EQ(printed("2 ^ 30"), "1.07374e+09");
  EXPECT_EQ(printed("2.0 ** 40"), "1.09951e+12");
  EXPECT_EQ(printed("(-2) ^ 3"), "-8");
  EXPECT_EQ(printed("2 ^ -1"), "0.5");
}

TEST(BatchValues, MixedNumbersAreReal) {
  EXPECT_EQ(printed("7.25 + 5"), "12.25");
  EXPECT_EQ(printed("\"x\" + (2 + 0.0)"), "x2.000000");
  EXPECT_EQ(printed("\"x\" + (2 * 1.0)"), "x2.000000");
  EXPECT_EQ(printed("\"x\" + (2 - 0.5)"), "x1.500000");
  EXPECT_EQ(printed("-(0.0)"), "0");  // 0 - x: no negative zero
}

TEST(BatchValues, Functions) {
  EXPECT_EQ(printed("sqrt 16"), "4");
  EXPECT_EQ(printed("ln 1"), "0");
  EXPECT_EQ(printed("log 100"), "2");
  EXPECT_EQ(printed("ln (2^16)"), "11.0904");
  EXPECT_EQ(printed("\"x\" + sqrt 4"), "x2.000000");  // always a real
}

TEST(BatchValues, StringJoining) {
  EXPECT_EQ(printed("5 + \" plus \" + 4 + \" is \" + (8 + 1)"), "5 plus 4 is 9");
  EXPECT_EQ(printed("\"string and float: \" + 7.25"), "string and float: 7.250000");
  EXPECT_EQ(printed("\"big \" + 1e20"), "big 100000000000000000000.000000");
  EXPECT_EQ(printed("\"ab\" + \"cd\""), "abcd");
  EXPECT_EQ(printed("1 + 2 + \"x\""), "3x");  // left to right
}

TEST(BatchValues, Comparisons) {
  EXPECT_EQ(printed("5 > 2, 5 < 2, 5 >= 5, 5 <= 4, 5 == 5, 5 <> 5, 5 != 4"), "TRUEFALSETRUEFALSETRUEFALSETRUE");
  EXPECT_EQ(printed("7.25 == 7.25, 7.25 <> 7.5"), "TRUETRUE");
  EXPECT_EQ(printed("3 < 3.5, 4.0 >= 4"), "TRUETRUE");  // ordering mixes numbers
  EXPECT_EQ(printed("FALSE < TRUE, TRUE <= FALSE, TRUE == TRUE, TRUE <> FALSE"), "TRUEFALSETRUETRUE");
  EXPECT_EQ(printed("\"a\" == \"a\", \"a\" == \"b\""), "TRUEFALSE");
}

TEST(BatchValues, Logic) {
  EXPECT_EQ(printed("TRUE and FALSE, TRUE or FALSE, not TRUE, !FALSE, TRUE && TRUE, FALSE || FALSE"),
            "FALSETRUEFALSETRUETRUEFALSE");
}

// batchman's messages, at the operator that failed.
TEST(BatchValues, TypeErrors) {
  const auto error = [](const std::string& program) { return run_program(program).error; };
  EXPECT_EQ(error("x := 3 == 3.0"), "t.bat:1: Invalid operand type(s) for '=='");
  EXPECT_EQ(error("x := \"a\" <> \"b\""), "t.bat:1: Invalid operand type(s) for '!=' resp. '<>'");
  EXPECT_EQ(error("x := \"string\" + TRUE"), "t.bat:1: Invalid operand type(s) for '+'");
  EXPECT_EQ(error("x := \"a\" - 1"), "t.bat:1: Invalid operand type(s) for '-'");
  EXPECT_EQ(error("x := TRUE * 1"), "t.bat:1: Invalid operand type(s) for '*'");
  EXPECT_EQ(error("x := \"a\" / 1"), "t.bat:1: Invalid operand type(s) for '/'");
  EXPECT_EQ(error("x := 7.0 div 2"), "t.bat:1: Invalid operand type(s) for 'div'");
  EXPECT_EQ(error("x := 7 mod 2.0"), "t.bat:1: Invalid operand type(s) for 'mod'");
  EXPECT_EQ(error("x := TRUE ^ 2"), "t.bat:1: Invalid operand type(s) for '**' resp. '^'");
  EXPECT_EQ(error("x := 1 < TRUE"), "t.bat:1: Invalid operand type(s) for '<'");
  EXPECT_EQ(error("x := \"a\" > \"b\""), "t.bat:1: Invalid operand type(s) for '>'");
  EXPECT_EQ(error("x := 1 <= \"b\""), "t.bat:1: Invalid operand type(s) for '<='");
  EXPECT_EQ(error("x := 1 >= FALSE"), "t.bat:1: Invalid operand type(s) for '>='");
  EXPECT_EQ(error("x := 1 and TRUE"), "t.bat:1: Invalid operand type(s) for 'and'");
  EXPECT_EQ(error("x := TRUE or 0"), "t.bat:1: Invalid operand type(s) for 'or'");
  EXPECT_EQ(error("x := not 1"), "t.bat:1: Invalid operand type for 'not'");
  EXPECT_EQ(error("x := sqrt \"a\""), "t.bat:1: Invalid operand type for 'sqrt'");
  EXPECT_EQ(error("x := ln TRUE"), "t.bat:1: Invalid operand type for 'ln'");
  EXPECT_EQ(error("x := log \"a\""), "t.bat:1: Invalid operand type for 'log'");
  EXPECT_EQ(error("x := -TRUE"), "t.bat:1: Invalid operand type(s) for '-'");
  EXPECT_EQ(error("x := y + 1"), "t.bat:1: Invalid operand type(s) for '+'");  // y undefined
}

TEST(BatchValues, ArithmeticErrors) {
  const auto error = [](const std::string& program) { return run_program(program).error; };
  EXPECT_EQ(error("x := 1 / 0"), "t.bat:1: Division by zero attempted within '/'");
  EXPECT_EQ(error("x := 1 / 0.0"), "t.bat:1: Division by zero attempted within '/'");
  EXPECT_EQ(error("x := 1 div 0"), "t.bat:1: Division by zero attempted within 'div'");
  EXPECT_EQ(error("x := 1 mod 0"), "t.bat:1: Division by zero attempted within 'mod'");
  EXPECT_EQ(error("x := sqrt -1"), "t.bat:1: Argument for 'sqrt' has negative value");
  EXPECT_EQ(error("x := ln 0"), "t.bat:1: Argument for 'ln' is zero or negative");
  EXPECT_EQ(error("x := log -1.5"), "t.bat:1: Argument for 'log' is zero or negative");
  EXPECT_EQ(error("x := (-2) ^ 0.5"), "t.bat:1: Arg 2 of '**' resp. '^' must be of integral type if arg 1 is negative");
}

TEST(BatchValues, ErrorsSayWhereAndStopTheProgram) {
  const Outcome o = run_program("print(1)\nif 2 > 1 then\n  x := 1 + (2 == 2.0)\nendif\nprint(2)");
  EXPECT_EQ(o.printed, "1\n");  // what ran before the error stays
  EXPECT_EQ(o.status, 1);
  EXPECT_EQ(o.error, "t.bat:3: Invalid operand type(s) for '=='");
  batch_test::StandInCalls calls;
  batch_test::RecordingOutput out;
  const batch::Program p = batch::parse("a := 1\nb := a +  \"x\" * 2", "p.bat", calls);
  batch::Interpreter interpreter(calls, out);
  try {
    interpreter.run(p);
    FAIL() << "ran";
  } catch (const batch::RunError& e) {
    EXPECT_EQ(snns::diagnostic(e), "p.bat:2:15: Invalid operand type(s) for '*'\nb := a +  \"x\" * 2\n              ^\n");
  }
}

TEST(BatchVariables, AssignmentsAndUndefined) {
  EXPECT_EQ(run_program("a := 5\nb = a\na := \"now a string\"\nprint(a, \" \", b)").printed, "now a string 5\n");
  EXPECT_EQ(run_program("x := y").error, "t.bat:1: Right side of assignment is undefined");
  EXPECT_EQ(run_program("print(\"not yet set: \", nothing_here)").printed, "not yet set: <undef>\n");
}

TEST(BatchVariables, ConstantsAndBuiltInsAreReadOnly) {
  const char* message = "Assignment to constant or built-in variable";
  for (const char* program : {"SSE := 1", "CYCLES = 2", "TRUE := FALSE", "5 := 3", "\"s\" := 1", "print := 1",
                              "loadNet := 1", "for SIGNAL := 1 to 2 do endfor", "for 1 := 1 to 2 do endfor"})
    EXPECT_EQ(run_program(program).error, std::string("t.bat:1: ") + message) << program;
}

TEST(BatchVariables, StringsNeverMakeVariablesReadOnly) {
  // batchman keys its string constants by their text, so "i" made i
  // read-only; not here.
  EXPECT_EQ(run_program("for i := 1 to 3 do print(\"i\", i) endfor").printed, "i1\ni2\ni3\n");
}

TEST(BatchVariables, StringsBuiltInALoop) {
  EXPECT_EQ(run_program("s := \"x\"\nfor i := 1 to 5 do s := s + i + \",\" endfor\nprint(s)").printed,
            "x1,2,3,4,5,\n");
}

TEST(BatchVariables, SystemVariablesStartAsInBatchman) {
  EXPECT_EQ(run_program("print(SSE, \" \", MSE, \" \", SSEPU, \" \", CYCLES, \" \", PAT, \" \", EXIT_CODE, \" \", SIGNAL)")
                .printed,
            "3.40282e+38 3.40282e+38 3.40282e+38 0 0 0 0\n");
}

TEST(BatchVariables, CallsSetSystemVariables) {
  const Outcome o = run_program("while SSE > 3 do trainNet() endwhile\nprint(CYCLES, \" \", SSE)");
  EXPECT_EQ(o.printed, "4 2.5\n");
  EXPECT_EQ(o.calls.size(), 4u);
}

TEST(BatchLoops, ForCountsAndLeavesTheCounterPastTheEnd) {
  EXPECT_EQ(run_program("for j := 1 to 3 do print(j) endfor\nprint(\"j = \", j)").printed, "1\n2\n3\nj = 4\n");
  EXPECT_EQ(run_program("for j := 5 to 1 do print(j) endfor\nprint(j)").printed, "5\n");
  EXPECT_EQ(run_program("for x := 0.5 to 2 do print(x) endfor").printed, "0.5\n1.5\n");
  // The bound is evaluated once, after the start is assigned.
  EXPECT_EQ(run_program("n := 2\nfor i := 1 to n + i do n := 10\nprint(i) endfor").printed, "1\n2\n3\n");
  // The body may move the counter.
  EXPECT_EQ(run_program("for i := 1 to 10 do i := i * 3\nprint(i) endfor").printed, "3\n12\n");
  EXPECT_EQ(run_program("for i := \"a\" to 3 do endfor").error, "t.bat:1: Invalid operand type(s) for '<='");
}

TEST(BatchLoops, NestedForAsTheGoldenHasIt) {
  EXPECT_EQ(run_program("k := 1\nfor j := 1 to 3 do\n  for m := 1 to j do k := k * 2 endfor\nendfor\n"
                        "print(\"k = \", k, \", j = \", j, \", m = \", m)")
                .printed,
            "k = 64, j = 4, m = 4\n");
}

TEST(BatchLoops, WhileAndRepeat) {
  EXPECT_EQ(run_program("i := 2\nwhile i <= 4 do print(i)\ni := i + 1 endwhile").printed, "2\n3\n4\n");
  EXPECT_EQ(run_program("i := 9\nwhile i <= 4 do print(i) endwhile").printed, "");
  EXPECT_EQ(run_program("i := 9\nrepeat print(i)\ni := i + 1 until i > 5").printed, "9\n");  // at least once
  EXPECT_EQ(run_program("i := 0\nrepeat i := i + 1 until i == 3\nprint(i)").printed, "3\n");
}

TEST(BatchLoops, ConditionsMustBeBoolean) {
  EXPECT_EQ(run_program("while 1 do endwhile").error, "t.bat:1: Boolean type expression expected");
  EXPECT_EQ(run_program("repeat until \"x\"").error, "t.bat:1: Boolean type expression expected");
  EXPECT_EQ(run_program("if x then endif").error, "t.bat:1: Boolean type expression expected");
}

TEST(BatchLoops, BreakAndContinue) {
  EXPECT_EQ(run_program("n := 0\nfor i := 1 to 100 do\n  if i mod 2 == 0 then continue endif\n  n := n + i\n"
                        "  if i >= 15 then break endif\nendfor\nprint(n, \" \", i)")
                .printed,
            "64 15\n");  // break leaves the counter where it was
  EXPECT_EQ(run_program("i := 0\nwhile TRUE do i := i + 1\nif i == 3 then break endif endwhile\nprint(i)").printed,
            "3\n");
  EXPECT_EQ(run_program("i := 0\nwhile i < 5 do i := i + 1\nif i < 4 then continue endif\nprint(i) endwhile").printed,
            "4\n5\n");
  // continue in repeat goes to the until test
  EXPECT_EQ(run_program("i := 0\nrepeat i := i + 1\ncontinue\nprint(\"never\") until i == 2\nprint(i)").printed, "2\n");
  // break leaves the innermost loop only
  EXPECT_EQ(run_program("for i := 1 to 2 do for j := 1 to 5 do if j == 2 then break endif\nprint(i, j) endfor endfor")
                .printed,
            "11\n21\n");
}

TEST(BatchLoops, BreakOutsideALoopEndsTheProgram) {
  const Outcome o = run_program("print(1)\nif TRUE then break endif\nprint(2)");
  EXPECT_EQ(o.printed, "1\n");
  EXPECT_EQ(o.status, 0);
  EXPECT_TRUE(o.error.empty());
}

TEST(BatchLoops, ContinueOutsideALoopIsIgnoredWithAWarning) {
  const Outcome o = run_program("print(1)\ncontinue\nprint(2)");
  EXPECT_EQ(o.printed, "1\n2\n");
  EXPECT_EQ(o.warnings, (std::vector<std::string>{"t.bat:2:1: warning: Continue found outside of a block; ignored"}));
}

TEST(BatchLoops, IfRunsOneBranchEvenWhenTheThenBlockChangesTheCondition) {
  // batchman tests a plain variable again after the then-block and runs
  // the else-block too; not here.
  EXPECT_EQ(run_program("f := TRUE\nif f then f := FALSE\nprint(\"then\") else print(\"else\") endif").printed, "then\n");
}

TEST(BatchLoops, StepBudgetBoundsEndlessLoops) {
  EXPECT_THROW(run_program("while TRUE do endwhile", 1000), batch::StepBudgetExceeded);
  EXPECT_THROW(run_program("repeat until FALSE", 1000), batch::StepBudgetExceeded);
  EXPECT_EQ(run_program("for i := 1 to 10 do endfor\nprint(i)", 1000).printed, "11\n");
}

TEST(BatchCalls, ArgumentsReachTheCalls) {
  const Outcome o = run_program("x := 4\nsetSeed(x * 2, \"a\" + 1, 2.5, TRUE, y)");
  EXPECT_EQ(o.calls, (std::vector<std::string>{"setSeed(8,a1,2.5,TRUE,<undef>)"}));
}

TEST(BatchCalls, ACallErrorStopsTheProgramWithItsStatus) {
  const Outcome o = run_program("print(1)\n  failNet()\nprint(2)");
  EXPECT_EQ(o.printed, "1\n");
  EXPECT_EQ(o.error, "t.bat:2: Net failed on purpose");
  EXPECT_EQ(o.status, 3);
}

TEST(BatchCalls, WarningsOfACallCarryItsPlace) {
  EXPECT_EQ(run_program("\n warnNet(1)").warnings,
            (std::vector<std::string>{"t.bat:2:2: warning: Found more arguments than expected; ignored"}));
}

TEST(BatchCalls, AFunctionNameIsNoValue) {
  EXPECT_EQ(run_program("x := trainNet").error, "t.bat:1: 'trainNet' is a function, not a value");
}

TEST(BatchExit, EndsTheProgramWithItsStatus) {
  batch_test::StandInCalls calls;
  batch_test::RecordingOutput out;
  const batch::Program p = batch::parse("print(1)\nfor i := 1 to 3 do if i == 2 then exit(7) endif endfor\nprint(2)",
                                        "t.bat", calls);
  batch::Interpreter interpreter(calls, out);
  EXPECT_EQ(interpreter.run(p), 7);
  EXPECT_EQ(out.printed, (std::vector<std::string>{"1"}));
  EXPECT_EQ(out.progressed, (std::vector<std::string>{"Exiting with status 7"}));
  EXPECT_EQ(interpreter.variable("i").as_int(), 2);
}

TEST(BatchExit, DefaultsAndChecks) {
  EXPECT_EQ(run_program("exit()\nprint(1)").status, 0);
  EXPECT_EQ(run_program("exit()\nprint(1)").printed, "");
  EXPECT_EQ(run_program("exit(-1)").status, -1);
  EXPECT_EQ(run_program("exit(1.5)").error, "t.bat:1: Integer value argument expected");
  EXPECT_EQ(run_program("exit(300)").warnings, (std::vector<std::string>{"t.bat:1:1: warning: Exit status out of range"}));
  EXPECT_EQ(run_program("exit(3, 4)").warnings,
            (std::vector<std::string>{"t.bat:1:1: warning: Found more arguments than expected; ignored"}));
}

TEST(BatchExecute, ReadsTheCommandsWordsIntoVariables) {
  const Outcome o = run_program(
      "execute(\"echo 12 -3 2.5 1e3 TRUE FALSE word 4x; exit 3\", a, b, c, d, e, f, g, h)\n"
      "print(a + 1, \" \", b, \" \", c * 2, \" \", d, \" \", e, \" \", f, \" \", g, \" \", h, \" \", EXIT_CODE)");
  EXPECT_EQ(o.error, "");
  EXPECT_EQ(o.printed, "13 -3 5 1000 TRUE FALSE word 4x 3\n");
}

TEST(BatchExecute, FewerWordsLeaveVariablesAndMoreAreDropped) {
  EXPECT_EQ(run_program("a := 1\nb := 2\nexecute(\"echo 5\", a, b)\nprint(a, b)").printed, "52\n");
  EXPECT_EQ(run_program("execute(\"echo 5 6 7\", a)\nprint(a, \" \", EXIT_CODE)").printed, "5 0\n");
  EXPECT_EQ(run_program("execute(\"printf '1\\n2\\n'\", a, b)\nprint(a, b)").printed, "12\n");
}

TEST(BatchExecute, Errors) {
  EXPECT_EQ(run_program("execute()").error, "t.bat:1: Shell command line string missing");
  EXPECT_EQ(run_program("execute(3)").error, "t.bat:1: String argument expected");
  EXPECT_EQ(run_program("execute(\"echo 1\", 5)").error, "t.bat:1: Constants are not allowed as parameters here");
  EXPECT_EQ(run_program("execute(\"echo 1\", SSE)").error, "t.bat:1: Constants are not allowed as parameters here");
  EXPECT_EQ(run_program("execute(\"true\", 5)").error, "");  // no word, nothing assigned
}

}  // namespace

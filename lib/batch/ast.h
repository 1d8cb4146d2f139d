#pragma once
// A parsed batch program: statements and expressions as the parser builds
// them, each with where it stands in the program text (for error messages).
#include <memory>
#include <string>
#include <vector>

#include "lib/batch/value.h"

namespace batch {

struct Position {
  int line = 0;
  int column = 0;
};

// batchman's system variables, read-only for programs.
enum class SystemVar { Sse, Mse, Ssepu, Cycles, Pat, ExitCode, Signal };

enum class UnaryOp { Negate, Not, Sqrt, Ln, Log };

enum class BinaryOp { Add, Sub, Mul, Div, IntDiv, Mod, Pow, Less, Greater, LessEq, GreaterEq, Eq, NotEq, And, Or };

struct Expr {
  enum class Kind {
    Constant,  // a number, string, TRUE or FALSE
    Variable,  // a program variable: `slot` in the variable table
    System,    // SSE, CYCLES, ...
    Function,  // a call's name used as a value (an error when evaluated)
    Unary,
    Binary,
  };
  Kind kind = Kind::Constant;
  Position pos;  // of the name, constant or operator
  Value constant;
  int slot = -1;
  SystemVar system = SystemVar::Sse;
  std::string name;  // Variable, System, Function: as written
  UnaryOp unary = UnaryOp::Negate;
  BinaryOp binary = BinaryOp::Add;
  std::unique_ptr<Expr> left, right;  // Unary: left only
};
using ExprPtr = std::unique_ptr<Expr>;

struct Stmt;
using StmtPtr = std::unique_ptr<Stmt>;
using Block = std::vector<StmtPtr>;

struct Stmt {
  enum class Kind { Call, Assign, For, While, Repeat, If, Break, Continue };
  Kind kind = Kind::Call;
  Position pos;  // of the call's name, the assigned name, or the keyword
  // Call: the name and its argument expressions.
  std::string name;
  std::vector<ExprPtr> args;
  // Assign and For: the variable assigned; -1 when it cannot be assigned (a
  // constant, TRUE, a system variable, a call's name), which is an error
  // when the statement runs, as in batchman.
  int slot = -1;
  Position target_pos;
  ExprPtr value;      // Assign: the value; For: the start
  ExprPtr limit;      // For: the `to` bound (evaluated once, after the start is assigned)
  ExprPtr condition;  // While, Repeat (until), If
  Block body;         // For, While, Repeat, If (then)
  Block else_body;    // If
  bool in_loop = false;  // Break, Continue: inside a loop
};

struct Program {
  std::string file;                 // for messages
  std::vector<std::string> lines;   // the program's text by line, for carets
  std::vector<std::string> variables;  // variable names by slot
  Block body;
};

}  // namespace batch

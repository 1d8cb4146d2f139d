#include "lib/batch/parser.h"

#include <algorithm>
#include <map>
#include <utility>

#include "lib/batch/lexer.h"

namespace batch {
namespace {

// Unwinds the statement being parsed after its error was recorded.
struct Failure {};

int binary_precedence(Tok kind) {
  switch (kind) {
    case Tok::Or: case Tok::And: return 1;
    case Tok::Eq: case Tok::NotEq: return 2;
    case Tok::Less: case Tok::LessEq: case Tok::Greater: case Tok::GreaterEq: return 3;
    case Tok::Plus: case Tok::Minus: return 4;
    case Tok::Times: case Tok::Slash: case Tok::Div: case Tok::Mod: return 5;
    case Tok::Pow: return 6;
    default: return 0;
  }
}

BinaryOp binary_op(Tok kind) {
  switch (kind) {
    case Tok::Or: return BinaryOp::Or;
    case Tok::And: return BinaryOp::And;
    case Tok::Eq: return BinaryOp::Eq;
    case Tok::NotEq: return BinaryOp::NotEq;
    case Tok::Less: return BinaryOp::Less;
    case Tok::LessEq: return BinaryOp::LessEq;
    case Tok::Greater: return BinaryOp::Greater;
    case Tok::GreaterEq: return BinaryOp::GreaterEq;
    case Tok::Plus: return BinaryOp::Add;
    case Tok::Minus: return BinaryOp::Sub;
    case Tok::Times: return BinaryOp::Mul;
    case Tok::Slash: return BinaryOp::Div;
    case Tok::Div: return BinaryOp::IntDiv;
    case Tok::Mod: return BinaryOp::Mod;
    default: return BinaryOp::Pow;
  }
}

bool system_variable(const std::string& name, SystemVar& var) {
  static const std::pair<const char*, SystemVar> table[] = {
      {"SSE", SystemVar::Sse}, {"MSE", SystemVar::Mse},           {"SSEPU", SystemVar::Ssepu},
      {"CYCLES", SystemVar::Cycles}, {"PAT", SystemVar::Pat},   {"EXIT_CODE", SystemVar::ExitCode},
      {"SIGNAL", SystemVar::Signal},
  };
  for (const auto& [n, v] : table)
    if (name == n) {
      var = v;
      return true;
    }
  return false;
}

// Tokens that end a block: a statement list stops in front of them.
bool ends_block(Tok kind) {
  return kind == Tok::EndFor || kind == Tok::EndWhile || kind == Tok::EndIf || kind == Tok::Else ||
         kind == Tok::Until || kind == Tok::End;
}

class Parser {
 public:
  Parser(std::vector<Token> tokens, std::vector<Diagnostic> errors, const Calls& calls, Program& program)
      : tokens_(std::move(tokens)), errors_(std::move(errors)), calls_(calls), program_(program) {}

  std::vector<Diagnostic> run() {
    program_.body = block({});
    return std::move(errors_);
  }

 private:
  const Token& peek() const { return tokens_[p_]; }
  Tok kind() const { return tokens_[p_].kind; }
  const Token& take() {
    const Token& t = tokens_[p_];
    if (t.kind != Tok::End) ++p_;
    return t;
  }
  static Position at(const Token& t) { return {t.line, t.column}; }

  [[noreturn]] void fail(const Token& t, std::string message) {
    // An invalid token was reported by the scanner already; a construct
    // that ends where a nested one failed is not reported twice.
    const bool again = !errors_.empty() && errors_.back().line == t.line && errors_.back().column == t.column;
    if (t.kind != Tok::Invalid && !again) {
      std::string near = t.kind == Tok::Delimiter || t.kind == Tok::End ? std::string() : t.text;
      errors_.push_back({t.line, t.column, std::move(message), std::move(near)});
    }
    throw Failure{};
  }
  [[noreturn]] void unexpected(const std::string& expected) {
    fail(peek(), "syntax error: unexpected " + describe(kind()) + ", expecting " + expected);
  }
  void expect(Tok k) {
    if (kind() != k) unexpected(describe(k));
    take();
  }

  // stmtList: statements separated by delimiters, up to one of `closers`
  // (or the end of the text at the outermost level).
  Block block(std::vector<Tok> closers) {
    Nesting nesting(*this, peek());
    Block out;
    for (;;) {
      if (errors_.size() >= SyntaxErrors::kMaxErrors) return out;
      try {
        if (StmtPtr s = statement()) out.push_back(std::move(s));
        if (kind() == Tok::Delimiter) {
          take();
          continue;
        }
        for (Tok c : closers)
          if (kind() == c) return out;
        if (kind() == Tok::End) {
          if (!closers.empty()) {
            std::string expected;
            for (size_t i = 0; i < closers.size(); ++i)
              expected += (i ? " or " : "") + describe(closers[i]);
            unexpected(expected);
          }
          return out;
        }
        unexpected(closers.empty() ? "the end of the statement" : "the end of the statement or " +
                                                                      describe(closers.front()));
      } catch (const Failure&) {
        recover(closers);
        if (kind() == Tok::End) return out;
      }
    }
  }

  // Skips the rest of a bad statement: to its delimiter (taken), or to a
  // block's end, which a closer of this block takes and any other is skipped.
  void recover(const std::vector<Tok>& closers) {
    for (;;) {
      const Tok k = kind();
      if (k == Tok::End) return;
      if (k == Tok::Delimiter) {
        take();
        return;
      }
      if (ends_block(k)) {
        for (Tok c : closers)
          if (k == c) return;
      }
      take();
    }
  }

  int slot_of(const std::string& name) {
    auto [it, fresh] = slots_.emplace(name, static_cast<int>(program_.variables.size()));
    if (fresh) program_.variables.push_back(name);
    return it->second;
  }

  bool is_call_name(const std::string& name) const { return is_builtin_call(name) || calls_.knows(name); }

  // Whether a name (or constant) spelt at `t` can be assigned: its slot, or
  // -1 (batchman: "Assignment to constant or built-in variable" at run time).
  int target_slot(const Token& t) {
    SystemVar ignored;
    if (t.kind != Tok::Ident || system_variable(t.text, ignored) || is_call_name(t.text)) return -1;
    return slot_of(t.text);
  }

  static bool names_something(Tok k) {
    return k == Tok::Ident || k == Tok::Int || k == Tok::Real || k == Tok::String || k == Tok::True ||
           k == Tok::False;
  }

  StmtPtr statement() {
    const Token& first = peek();
    auto s = std::make_unique<Stmt>();
    s->pos = at(first);
    switch (first.kind) {
      case Tok::Delimiter:
        return nullptr;  // the empty statement
      case Tok::For: {
        take();
        s->kind = Stmt::Kind::For;
        if (!names_something(kind())) unexpected("the loop variable");
        const Token& var = take();
        s->target_pos = at(var);
        s->slot = target_slot(var);
        expect(Tok::Assign);
        s->value = expression();
        expect(Tok::To);
        s->limit = expression();
        expect(Tok::Do);
        ++loops_;
        s->body = block({Tok::EndFor});
        --loops_;
        expect(Tok::EndFor);
        return s;
      }
      case Tok::While:
        take();
        s->kind = Stmt::Kind::While;
        s->condition = expression();
        expect(Tok::Do);
        ++loops_;
        s->body = block({Tok::EndWhile});
        --loops_;
        expect(Tok::EndWhile);
        return s;
      case Tok::Repeat:
        take();
        s->kind = Stmt::Kind::Repeat;
        ++loops_;
        s->body = block({Tok::Until});
        --loops_;
        expect(Tok::Until);
        s->condition = expression();
        return s;
      case Tok::If:
        take();
        s->kind = Stmt::Kind::If;
        s->condition = expression();
        expect(Tok::Then);
        s->body = block({Tok::Else, Tok::EndIf});
        if (kind() == Tok::Else) {
          take();
          s->else_body = block({Tok::EndIf});
        }
        expect(Tok::EndIf);
        return s;
      case Tok::Break:
      case Tok::Continue:
        take();
        s->kind = first.kind == Tok::Break ? Stmt::Kind::Break : Stmt::Kind::Continue;
        s->in_loop = loops_ > 0;
        return s;
      default:
        break;
    }
    if (ends_block(first.kind)) return nullptr;  // the empty statement before a block's end
    if (!names_something(first.kind)) unexpected("a statement");
    const Token& name = take();
    if (kind() == Tok::LParen) {
      take();
      s->kind = Stmt::Kind::Call;
      s->name = name.text;
      if (kind() != Tok::RParen) {
        s->args.push_back(expression());
        while (kind() == Tok::Comma) {
          take();
          s->args.push_back(expression());
        }
      }
      expect(Tok::RParen);
      if (name.kind != Tok::Ident || !is_call_name(name.text)) fail(name, "Function name invalid");
      return s;
    }
    if (kind() == Tok::Assign) {
      take();
      s->kind = Stmt::Kind::Assign;
      s->target_pos = at(name);
      s->slot = target_slot(name);
      s->value = expression();
      return s;
    }
    unexpected("':=' or '(' after " + describe(name.kind) + (name.kind == Tok::Ident ? " '" + name.text + "'" : ""));
  }

  // Guards the recursion (and the interpreter's, which follows the tree):
  // deeper nesting than any real program has is refused.
  static constexpr int kMaxDepth = 200;
  struct Nesting {
    Parser& parser;
    explicit Nesting(Parser& p, const Token& t) : parser(p) {
      if (++parser.depth_ > kMaxDepth) {
        --parser.depth_;
        parser.fail(t, "nested too deeply (more than 200 levels)");
      }
    }
    ~Nesting() { --parser.depth_; }
  };

  ExprPtr expression(int min_precedence = 1) {
    Nesting nesting(*this, peek());
    ExprPtr left = unary();
    for (;;) {
      const int precedence = binary_precedence(kind());
      if (precedence == 0 || precedence < min_precedence) return left;
      const Token& op = take();
      auto e = std::make_unique<Expr>();
      e->kind = Expr::Kind::Binary;
      e->pos = at(op);
      e->binary = binary_op(op.kind);
      e->left = std::move(left);
      e->right = expression(precedence + 1);  // left-associative
      left = std::move(e);
    }
  }

  ExprPtr unary() {
    const Token& t = peek();
    Nesting nesting(*this, t);
    UnaryOp op;
    switch (t.kind) {
      case Tok::Plus:
        take();
        return unary();  // a meaningless sign: the operand itself
      case Tok::Minus: op = UnaryOp::Negate; break;
      case Tok::Not: op = UnaryOp::Not; break;
      case Tok::Sqrt: op = UnaryOp::Sqrt; break;
      case Tok::Ln: op = UnaryOp::Ln; break;
      case Tok::Log: op = UnaryOp::Log; break;
      default: return primary();
    }
    take();
    auto e = std::make_unique<Expr>();
    e->kind = Expr::Kind::Unary;
    e->pos = at(t);
    e->unary = op;
    e->left = unary();
    return e;
  }

  ExprPtr primary() {
    const Token& t = peek();
    auto e = std::make_unique<Expr>();
    e->pos = at(t);
    switch (t.kind) {
      case Tok::Int: e->constant = Value::integer(t.int_value); break;
      case Tok::Real: e->constant = Value::real(t.real_value); break;
      case Tok::String: e->constant = Value::string(t.text); break;
      case Tok::True: e->constant = Value::boolean(true); break;
      case Tok::False: e->constant = Value::boolean(false); break;
      case Tok::Ident:
        e->name = t.text;
        if (system_variable(t.text, e->system)) e->kind = Expr::Kind::System;
        else if (is_call_name(t.text)) e->kind = Expr::Kind::Function;
        else {
          e->kind = Expr::Kind::Variable;
          e->slot = slot_of(t.text);
        }
        break;
      case Tok::LParen: {
        take();
        ExprPtr inner = expression();
        expect(Tok::RParen);
        return inner;
      }
      default:
        unexpected("a value");
    }
    take();
    return e;
  }

  std::vector<Token> tokens_;
  std::vector<Diagnostic> errors_;
  const Calls& calls_;
  Program& program_;
  std::map<std::string, int> slots_;
  size_t p_ = 0;
  int loops_ = 0;
  int depth_ = 0;
};

std::vector<std::string> split_lines(std::string_view text) {
  std::vector<std::string> lines;
  size_t begin = 0;
  for (;;) {
    const size_t end = text.find('\n', begin);
    if (end == std::string_view::npos) {
      lines.emplace_back(text.substr(begin));
      return lines;
    }
    lines.emplace_back(text.substr(begin, end - begin));
    begin = end + 1;
  }
}

}  // namespace

SyntaxErrors::SyntaxErrors(std::vector<snns::FileError> errors)
    : std::runtime_error(errors.empty() ? "syntax error" : errors.front().what()), errors_(std::move(errors)) {}

bool is_builtin_call(const std::string& name) { return name == "print" || name == "execute" || name == "exit"; }

Program parse(std::string_view text, const std::string& file, const Calls& calls) {
  Program program;
  program.file = file;
  program.lines = split_lines(text);
  std::vector<Diagnostic> lexical;
  std::vector<Token> tokens = tokenize(text, lexical);
  std::vector<Diagnostic> found = Parser(std::move(tokens), std::move(lexical), calls, program).run();
  if (found.empty()) return program;
  // Scanner and parser errors in text order.
  std::stable_sort(found.begin(), found.end(), [](const Diagnostic& a, const Diagnostic& b) {
    return a.line != b.line ? a.line < b.line : a.column < b.column;
  });
  if (found.size() > SyntaxErrors::kMaxErrors) found.resize(SyntaxErrors::kMaxErrors);
  std::vector<snns::FileError> errors;
  for (const Diagnostic& d : found) {
    const std::string& line = d.line >= 1 && d.line <= static_cast<int>(program.lines.size())
                                  ? program.lines[d.line - 1]
                                  : std::string();
    errors.emplace_back(file, d.line, d.message, d.near, d.column, line);
  }
  throw SyntaxErrors(std::move(errors));
}

}  // namespace batch

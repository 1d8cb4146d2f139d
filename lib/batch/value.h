#pragma once
// A value of SNNS's batch language (batchman): an integer, a float, a
// boolean, a string, or undefined (a variable never assigned).
#include <string>

namespace batch {

class Value {
 public:
  enum class Type { Undefined, Int, Float, Bool, String };

  Value() = default;
  static Value integer(long v) { Value x; x.type_ = Type::Int; x.int_ = v; return x; }
  static Value real(double v) { Value x; x.type_ = Type::Float; x.float_ = v; return x; }
  static Value boolean(bool v) { Value x; x.type_ = Type::Bool; x.bool_ = v; return x; }
  static Value string(std::string v) { Value x; x.type_ = Type::String; x.string_ = std::move(v); return x; }

  Type type() const { return type_; }
  bool is_number() const { return type_ == Type::Int || type_ == Type::Float; }
  long as_int() const { return int_; }
  double as_float() const { return type_ == Type::Int ? static_cast<double>(int_) : float_; }
  bool as_bool() const { return bool_; }
  const std::string& as_string() const { return string_; }

 private:
  Type type_ = Type::Undefined;
  long int_ = 0;
  double float_ = 0;
  bool bool_ = false;
  std::string string_;
};

}  // namespace batch

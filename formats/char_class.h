#pragma once
// The C locale's character classes, as SNNS's loaders use them: fixed
// ranges, so that neither the process's locale (<cctype> follows setlocale)
// nor a byte above 0x7f (a negative char) changes what a file means.
namespace snns {

inline bool is_space(int c) { return c == ' ' || c == '\t' || c == '\n' || c == '\v' || c == '\f' || c == '\r'; }
inline bool is_alpha(int c) { return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z'); }
inline bool is_digit(int c) { return c >= '0' && c <= '9'; }
inline bool is_graph(int c) { return c > 0x20 && c < 0x7f; }
inline bool is_xdigit(int c) { return is_digit(c) || (c >= 'a' && c <= 'f') || (c >= 'A' && c <= 'F'); }

}  // namespace snns

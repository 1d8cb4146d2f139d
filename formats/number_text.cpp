#include "formats/number_text.h"

#include <cstdio>
#include <cstdlib>

namespace snns {

std::string printf_text(const char* format, double value) {
  char buffer[512];
  int n = std::snprintf(buffer, sizeof buffer, format, value);
  if (n < 0) return {};
  if (static_cast<size_t>(n) < sizeof buffer) return std::string(buffer, static_cast<size_t>(n));
  std::string big(static_cast<size_t>(n) + 1, '\0');
  std::snprintf(big.data(), big.size(), format, value);
  big.resize(static_cast<size_t>(n));
  return big;
}

std::string g_text(float value) { return printf_text("%g", value); }

std::string fixed_text(float value) { return printf_text("%8.5f", value); }

std::string result_text(float value) {
  std::string text = printf_text("%.5f", value);
  size_t dot = text.find('.');
  if (dot == std::string::npos) return text;  // inf, nan
  while (text.size() > dot + 1 && text.back() == '0') text.pop_back();
  if (text.back() == '.') text.pop_back();
  return text;
}

float pattern_number(std::string_view token) {
  // strtod needs a terminated string; number tokens are short.
  char buffer[64];
  if (token.size() < sizeof buffer) {
    token.copy(buffer, token.size());
    buffer[token.size()] = '\0';
    return static_cast<float>(std::strtod(buffer, nullptr));
  }
  std::string copy(token);
  return static_cast<float>(std::strtod(copy.c_str(), nullptr));
}

}  // namespace snns

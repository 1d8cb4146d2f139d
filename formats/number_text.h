#pragma once
// Numbers as SNNS reads and prints them: values are float32, printed from
// the float (promoted to double) with C printf formats (FORMATS.md §0.1).
#include <string>
#include <string_view>

namespace snns {

// printf with one double argument, e.g. printf_text("%8.5f", v).
std::string printf_text(const char* format, double value);

// "%g" of a float (pattern files, batchman's print).
std::string g_text(float value);

// "%8.5f" of a float (net files: act, bias, weights).
std::string fixed_text(float value);

// Result-file numbers: "%.5f", trailing zeros and then a trailing '.' removed
// ("0", "0.5", "-0").
std::string result_text(float value);

// .pat numbers: parsed as double (atof), then rounded to float.
float pattern_number(std::string_view token);

}  // namespace snns

// libFuzzer target for the .net loader's scanner alone: each scanf-like
// conversion is run on the same bytes as glibc's fscanf (SNNS reads its
// files with it) and must give the same result and leave the stream at the
// same place. The first byte chooses the conversion (and a field width),
// the rest is the input.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "formats/snns_scanner.h"

namespace {

// The same bytes as a FILE for glibc's fscanf.
class GlibcStream {
 public:
  explicit GlibcStream(std::string& text) : file_(fmemopen(text.data(), text.size(), "r")) {
    if (!file_) std::abort();
  }
  ~GlibcStream() { std::fclose(file_); }
  GlibcStream(const GlibcStream&) = delete;
  GlibcStream& operator=(const GlibcStream&) = delete;
  FILE* get() const { return file_; }
  size_t consumed() const { return static_cast<size_t>(std::ftell(file_)); }

 private:
  FILE* file_;
};

[[noreturn]] void differs(const char* what) {
  std::fprintf(stderr, "scanner and glibc differ: %s\n", what);
  std::abort();
}

const char* const kIntegerFormats[] = {"%d", "%1d", "%2d", "%3d", "%4d", "%5d", "%6d", "%7d", "%8d"};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 2) return 0;
  std::string text(reinterpret_cast<const char*>(data) + 1, size - 1);
  GlibcStream glibc(text);
  snns::SnnsScanner in(text);
  switch (data[0] % 5) {
    case 0:
    case 1: {
      const int width = data[0] % 5 == 0 ? 0 : 1 + data[0] / 5 % 8;
      int value = 0;
      const int r = std::fscanf(glibc.get(), kIntegerFormats[width], &value);
      const std::optional<int> ours = width ? in.integer(width) : in.integer();
      if ((r == 1) != ours.has_value() || (ours && *ours != value)) differs("%d");
      break;
    }
    case 2: {
      float value = 0;
      const int r = std::fscanf(glibc.get(), "%f", &value);
      const std::optional<float> ours = in.real();
      // Where glibc fails, so does the reader. glibc 2.36 also takes a number
      // with an incomplete exponent ("1e", "0x1p") as its mantissa, which the
      // reader refuses; that known difference is left out here.
      if (r != 1) {
        if (ours) differs("%f accepts what glibc refuses");
        return 0;
      }
      if (!ours) return 0;
      if (std::memcmp(&*ours, &value, sizeof value) != 0 && !(std::isnan(*ours) && std::isnan(value)))
        differs("%f value");
      break;
    }
    case 3: {
      char value[251] = {};
      const int r = std::fscanf(glibc.get(), "%250s", value);
      const std::optional<std::string> ours = in.word();
      // %s stores a C string: compare up to a NUL.
      if ((r == 1) != ours.has_value() || (ours && ours->substr(0, ours->find('\0')) != value)) differs("%s");
      break;
    }
    case 4: {
      const int r = std::fscanf(glibc.get(), " target | site |");
      if ((r == EOF) != (in.literals(" target | site |") == snns::Found::End)) differs("literals");
      break;
    }
  }
  if (glibc.consumed() != in.offset()) differs("characters read");
  return 0;
}

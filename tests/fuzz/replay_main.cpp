// Replays one fuzz target (linked in beside this main) on every file of its
// kept corpus, and on SNNS's example files and the hand-made variants in the
// shared folder when it exists, so that inputs which once broke a target
// are run on every ctest run (and under the sanitizers in CI). A target
// reports a violation by aborting, which fails the test.
//
// usage: NAME_replay CORPUS_DIR [SHARED_DIR]
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size);

namespace fs = std::filesystem;

namespace {

// Runs the target on every regular file below `dir`; returns how many.
int replay_tree(const fs::path& dir) {
  int count = 0;
  for (const fs::directory_entry& entry : fs::recursive_directory_iterator(dir)) {
    if (!entry.is_regular_file()) continue;
    std::ifstream in(entry.path(), std::ios::binary);
    if (!in) {
      std::fprintf(stderr, "%s: cannot open\n", entry.path().c_str());
      std::exit(1);
    }
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    LLVMFuzzerTestOneInput(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size());
    ++count;
  }
  return count;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || argc > 3) {
    std::fprintf(stderr, "usage: %s CORPUS_DIR [SHARED_DIR]\n", argv[0]);
    return 2;
  }
  const fs::path corpus = argv[1];
  if (!fs::is_directory(corpus)) {
    std::fprintf(stderr, "%s: no such corpus folder\n", corpus.c_str());
    return 1;
  }
  const int kept = replay_tree(corpus);
  if (kept == 0) {
    std::fprintf(stderr, "%s: empty corpus\n", corpus.c_str());
    return 1;
  }
  std::printf("%d kept inputs replayed from %s\n", kept, corpus.c_str());
  if (argc == 3) {
    for (const char* sub : {"snns-corpus", "golden/variants"}) {
      const fs::path dir = fs::path(argv[2]) / sub;
      if (fs::is_directory(dir))
        std::printf("%d shared files replayed from %s\n", replay_tree(dir), dir.c_str());
      else
        std::printf("SKIPPED: %s not found, its files were not replayed\n", dir.c_str());
    }
  }
  return 0;
}

#pragma once
// Device nodes for the output tests, made in the test's own folder (never
// the system's): a character device like /dev/null (1, 3) or /dev/full (1, 7).
#include <sys/stat.h>
#include <sys/sysmacros.h>

#include <string>

namespace cli_tests {

constexpr unsigned kNullMinor = 3, kFullMinor = 7;

// False where mknod is not allowed (not root).
inline bool make_memory_device(const std::string& path, unsigned minor) {
  return mknod(path.c_str(), S_IFCHR | 0666, makedev(1, minor)) == 0;
}

}  // namespace cli_tests

// Makes DIR/NAME or skips the test, visibly.
#define REQUIRE_DEVICE(dir, name, minor)                                     \
  do {                                                                       \
    if (!cli_tests::make_memory_device((dir) + "/" + (name), (minor)))       \
      GTEST_SKIP() << "mknod not allowed here (not root): device test skipped"; \
  } while (0)

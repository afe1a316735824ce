// capi_write_golden_pack OUT_DIR: saves the golden model pack to OUT_DIR for
// the tests that run outside C++ (the Python binding). Without
// ../shared/golden it removes OUT_DIR and succeeds, so those tests skip.
#include <cstdio>
#include <filesystem>
#include <string>

#include "golden_pack.h"
#include "test_paths.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: capi_write_golden_pack OUT_DIR\n");
    return 2;
  }
  namespace fs = std::filesystem;
  const fs::path out = argv[1];
  fs::remove_all(out);
  const std::string golden = c2g2::test::golden_dir();
  if (golden.empty()) {
    std::printf("golden data not found: no pack written (set C2G2_GOLDEN_DIR to ../shared/golden)\n");
    return 0;
  }
  // write_golden_pack's directory is removed at exit, so it is copied out.
  fs::copy(c2g2::test::write_golden_pack(golden), out, fs::copy_options::recursive);
  std::printf("wrote %s\n", out.c_str());
  return 0;
}

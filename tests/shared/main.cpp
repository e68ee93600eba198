// Main of the suite that reads the spec's ../shared folder: exits 77 (CTest
// "skipped") when that folder or its example files are absent.
#define DOCTEST_CONFIG_IMPLEMENT
#include <doctest/doctest.h>

#include <filesystem>
#include <iostream>

int main(int argc, char** argv) {
  const std::filesystem::path dir = std::filesystem::path(EFSIM_SHARED_DIR) / "pomdp-examples";
  if (!std::filesystem::exists(dir / "Tiger.pomdp") || !std::filesystem::exists(dir / "Hallway.pomdp")) {
    std::cout << "skipped: " << dir.string() << " is absent\n";
    return 77;
  }
  doctest::Context ctx(argc, argv);
  return ctx.run();
}

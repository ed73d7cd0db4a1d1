#pragma once
// A test that ran nothing says so. Catch2 v2 has no skip of its own, so the test prints
// the marker and returns; boomerang_test() sets ctest's SKIP_REGULAR_EXPRESSION to it,
// and the ctest summary counts the test as skipped instead of passed. ctest's skip wins
// over a failure, so skip only before asserting anything.
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <string>

#define BOOMERANG_SKIP(message)                                                   \
  do {                                                                            \
    std::ostringstream boomerang_skip_text;                                       \
    boomerang_skip_text << message;                                               \
    std::cout << "BOOMERANG_SKIPPED: " << boomerang_skip_text.str() << std::endl; \
    return;                                                                       \
  } while (0)

namespace boomerang::testing {

// The Autzen data pack's folder on the data search path (BOOMERANG_DATA's directories,
// then <repo>/../shared/data, as render::DataSearchPath), or "" when it is not there.
inline std::string AutzenDataDir() {
  namespace fs = std::filesystem;
  std::string dirs = std::getenv("BOOMERANG_DATA") ? std::getenv("BOOMERANG_DATA") : "";
  dirs += std::string(dirs.empty() ? "" : ":") + BOOMERANG_SOURCE_DIR + "/../shared/data";
  std::stringstream list(dirs);
  for (std::string dir; std::getline(list, dir, ':');) {
    if (!dir.empty() && fs::exists(fs::path(dir) / "ground/autzen/autzen.jpg")) return dir + "/ground/autzen";
  }
  return "";
}

}  // namespace boomerang::testing

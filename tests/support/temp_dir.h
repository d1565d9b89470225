// A fresh, empty folder under the system temp dir for one test, removed at scope exit. Its name
// carries the test's suite and name and the process id, so tests run in parallel (ctest -j)
// never share one.
#pragma once

#include <filesystem>
#include <string>

namespace specula::test {

struct TempDir {
  TempDir();
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  std::filesystem::path operator/(const std::string& name) const { return path / name; }
  std::filesystem::path path;
};

}  // namespace specula::test

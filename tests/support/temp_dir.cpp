#include "tests/support/temp_dir.h"

#include <gtest/gtest.h>
#include <unistd.h>

namespace specula::test {

TempDir::TempDir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::string test = info ? std::string(info->test_suite_name()) + "-" + info->name() : "none";
  path = std::filesystem::temp_directory_path() /
         ("specula-test-" + test + "-" + std::to_string(::getpid()));
  std::filesystem::remove_all(path);
  std::filesystem::create_directories(path);
}

TempDir::~TempDir() {
  std::error_code ec;
  std::filesystem::remove_all(path, ec);
}

}  // namespace specula::test

// The fixture of the tests that run the `specula` program from the outside (tests/test_*_cli.cpp):
// it skips the test when the program is not built, gives each test its own empty folder, and
// runs the program. Plus readers for the files the program writes.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "tests/support/run_command.h"
#include "tests/support/temp_dir.h"

namespace specula::test {

class CliTest : public ::testing::Test {
 protected:
  void SetUp() override;
  // Runs `specula ARGS` through /bin/sh (quote paths in ARGS with q()); stdout and stderr together.
  CommandResult specula(const std::string& args) const;
  // The same with `environment` (e.g. "SPECULA_PYTHON=/bin/false", shell-quoted values) set.
  CommandResult specula_with(const std::string& environment, const std::string& args) const;
  // The same, in the background, sent SIGINT (what Ctrl-C sends) as soon as its staging folder
  // (apps/staging_folder.h) appears in `folder`, so the signal always finds the command past its
  // start-up whatever the load; exit_code is the program's status.
  CommandResult specula_interrupted_once_staging(const std::filesystem::path& folder,
                                                 const std::string& args) const;
  // The shell-quoted path of `name` in this test's folder.
  std::string out(const std::string& name) const { return q(dir / name); }
  static std::string q(const std::filesystem::path& path) { return shell_quote(path.string()); }

  TempDir dir;
};

// The whole file as bytes ("" when it cannot be read).
std::string read_file(const std::filesystem::path& path);

// A CSV with a header line: one map from column name to value per row.
std::vector<std::map<std::string, std::string>> read_csv(const std::filesystem::path& path);

}  // namespace specula::test

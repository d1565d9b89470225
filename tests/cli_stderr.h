// Test helper for the CLI tests that check progress output: runs `specula ARGS` with its stderr
// going to a file (so not a terminal) instead of into the captured output.
#pragma once

#include <filesystem>
#include <string>

#include "tests/support/paths.h"
#include "tests/support/run_command.h"

namespace specula::test {

// output: stdout only; the program's stderr is in `stderr_file`.
inline CommandResult specula_stderr_to(const std::filesystem::path& stderr_file, const std::string& args) {
  return run_command("{ " + shell_quote(cli_path()) + " " + args + " 2>" + shell_quote(stderr_file.string()) +
                     "; }");
}

}  // namespace specula::test

// Runs a shell command from a test and captures its exit status and output.
#pragma once

#include <string>

namespace specula::test {

struct CommandResult {
  int exit_code = -1;  // the process's exit status; -1 when it did not exit normally
  std::string output;  // stdout and stderr together
};

// Runs `command` through /bin/sh with stderr merged into stdout.
CommandResult run_command(const std::string& command);

// Quotes `s` for /bin/sh.
std::string shell_quote(const std::string& s);

}  // namespace specula::test

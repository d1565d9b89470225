// Ctrl-C (SIGINT) and SIGTERM during the long commands (`cosn report`, `profile`): while an
// InterruptionScope lives, the signal only sets a flag; the command polls it between
// measurements (check()) and unwinds with Interrupted, so that its staging folder is removed by
// its destructor and the output folder is left as it was. A second signal ends the process at
// once (the default action), for a step that takes too long.
#pragma once

#include "apps/command.h"

namespace specula::cli {

// Thrown by InterruptionScope::check(); main reports it and exits with kExitInterrupted.
struct Interrupted : Failure {
  Interrupted() : Failure("interrupted; nothing was written") {}
};

inline constexpr int kExitInterrupted = 130;  // 128 + SIGINT, as shells report it

class InterruptionScope {
 public:
  InterruptionScope();   // installs the flag-setting handlers
  ~InterruptionScope();  // restores the previous handlers
  InterruptionScope(const InterruptionScope&) = delete;
  InterruptionScope& operator=(const InterruptionScope&) = delete;
  static void check();        // throws Interrupted once a signal has arrived
  static bool interrupted();  // whether one has (a failing child process may be its effect)
};

}  // namespace specula::cli

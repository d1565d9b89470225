#include "apps/interruption.h"

#include <signal.h>
#include <unistd.h>

namespace specula::cli {

namespace {

volatile sig_atomic_t g_interrupted = 0;
struct sigaction g_previous_int, g_previous_term;

extern "C" void on_interrupt(int) {
  g_interrupted = 1;
  // write() is async-signal-safe; stdio is not.
  constexpr char kMessage[] =
      "\nspecula: stopping after the current step (interrupt again to quit at once)\n";
  [[maybe_unused]] const ssize_t written = ::write(2, kMessage, sizeof kMessage - 1);
}

}  // namespace

InterruptionScope::InterruptionScope() {
  struct sigaction action {};
  action.sa_handler = on_interrupt;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESETHAND;  // the second signal takes the default action
  sigaction(SIGINT, &action, &g_previous_int);
  sigaction(SIGTERM, &action, &g_previous_term);
}

InterruptionScope::~InterruptionScope() {
  sigaction(SIGINT, &g_previous_int, nullptr);
  sigaction(SIGTERM, &g_previous_term, nullptr);
}

void InterruptionScope::check() {
  if (g_interrupted) throw Interrupted();
}

bool InterruptionScope::interrupted() { return g_interrupted != 0; }

}  // namespace specula::cli

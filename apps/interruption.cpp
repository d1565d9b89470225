#include "apps/interruption.h"

#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <cassert>
#include <cerrno>

namespace specula::cli {

namespace {

// Lock-free atomic, not volatile sig_atomic_t: the signal may be handled on a render worker
// thread while the main thread polls.
std::atomic<bool> g_interrupted{false};
static_assert(std::atomic<bool>::is_always_lock_free);
std::atomic<int> g_scopes{0};
struct sigaction g_previous_int, g_previous_term;

extern "C" void on_interrupt(int) {
  const int saved_errno = errno;  // write() may change it under the interrupted code
  g_interrupted.store(true);
  // write() is async-signal-safe; stdio is not.
  constexpr char kMessage[] =
      "\nspecula: stopping after the current step (interrupt again to quit at once)\n";
  [[maybe_unused]] const ssize_t written = ::write(2, kMessage, sizeof kMessage - 1);
  errno = saved_errno;
}

}  // namespace

InterruptionScope::InterruptionScope() {
  [[maybe_unused]] const int before = g_scopes.fetch_add(1);
  assert(before == 0 && "one InterruptionScope at a time: each saves the previous handlers");
  struct sigaction action {};
  action.sa_handler = on_interrupt;
  sigemptyset(&action.sa_mask);
  // The second signal takes the default action; blocking calls on other threads resume instead
  // of failing with EINTR.
  action.sa_flags = SA_RESETHAND | SA_RESTART;
  sigaction(SIGINT, &action, &g_previous_int);
  sigaction(SIGTERM, &action, &g_previous_term);
}

InterruptionScope::~InterruptionScope() {
  sigaction(SIGINT, &g_previous_int, nullptr);
  sigaction(SIGTERM, &g_previous_term, nullptr);
  g_scopes.fetch_sub(1);
}

void InterruptionScope::check() {
  if (g_interrupted.load()) throw Interrupted();
}

bool InterruptionScope::interrupted() { return g_interrupted.load(); }

}  // namespace specula::cli

// The command line refuses, with a clear message and exit code 2, to run an AVX2 build on a CPU
// without AVX2 (never SIGILL), and a scalar build runs there. The old CPU is emulated with
// qemu-user (-cpu Westmere: SSE4.2, no AVX); the test skips when qemu-x86_64 is not installed.
#include <gtest/gtest.h>

#include "tests/support/paths.h"
#include "tests/support/run_command.h"

namespace specula::test {
namespace {

bool have_qemu() { return run_command("command -v qemu-x86_64").exit_code == 0; }

TEST(CpuGuard, CommandLineOnCpuWithoutAvx2ExitsCleanlyOrRuns) {
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "sanitizer runtimes do not run under qemu-user";
#endif
  if (cli_path().empty()) GTEST_SKIP() << "the command line is not built";
  if (!have_qemu()) GTEST_SKIP() << "qemu-x86_64 not installed (Debian package qemu-user)";
  const CommandResult r = run_command("qemu-x86_64 -cpu Westmere " + shell_quote(cli_path()) + " --version");
#if defined(SPECULA_SIMD_AVX2)
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("unsupported CPU"), std::string::npos) << r.output;
#else
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("specula"), std::string::npos) << r.output;
#endif
}

TEST(CpuGuard, CommandLineOnCpuWithAvx2Runs) {
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "sanitizer runtimes do not run under qemu-user";
#endif
  if (cli_path().empty()) GTEST_SKIP() << "the command line is not built";
  if (!have_qemu()) GTEST_SKIP() << "qemu-x86_64 not installed (Debian package qemu-user)";
  const CommandResult r = run_command("qemu-x86_64 -cpu max " + shell_quote(cli_path()) + " --version");
  EXPECT_EQ(r.exit_code, 0) << r.output;
}

}  // namespace
}  // namespace specula::test

// The command line refuses, with a clear message and exit code 2, to run an AVX2 build on a CPU
// without AVX2 (never SIGILL), and a scalar build runs there. The old CPU is emulated with
// qemu-user (-cpu Westmere: SSE4.2, no AVX); the test skips when qemu-x86_64 is not installed.
#include <gtest/gtest.h>

#include <string>

#include "tests/support/cli_fixture.h"
#include "tests/support/paths.h"

namespace specula::test {
namespace {

class CpuGuard : public CliTest {
 protected:
  void SetUp() override {
#if defined(__SANITIZE_ADDRESS__)
    GTEST_SKIP() << "sanitizer runtimes do not run under qemu-user";
#endif
    CliTest::SetUp();
    if (IsSkipped()) return;
    if (run_command("command -v qemu-x86_64").exit_code != 0)
      GTEST_SKIP() << "qemu-x86_64 not installed (Debian package qemu-user)";
  }
  // Runs `specula ARGS` under qemu-user emulating `cpu` (a qemu -cpu model name).
  static CommandResult specula_on_cpu(const std::string& cpu, const std::string& args) {
    return run_command("qemu-x86_64 -cpu " + cpu + " " + shell_quote(cli_path()) + " " + args);
  }
};

TEST_F(CpuGuard, CommandLineOnCpuWithoutAvx2ExitsCleanlyOrRuns) {
  const CommandResult r = specula_on_cpu("Westmere", "--version");
#if defined(SPECULA_SIMD_AVX2)
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("unsupported CPU"), std::string::npos) << r.output;
#else
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("specula"), std::string::npos) << r.output;
#endif
}

TEST_F(CpuGuard, CommandLineOnCpuWithAvx2Runs) {
  const CommandResult r = specula_on_cpu("max", "--version");
  EXPECT_EQ(r.exit_code, 0) << r.output;
}

}  // namespace
}  // namespace specula::test

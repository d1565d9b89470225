// The one command line runs on every x86-64: on a CPU without AVX2 (emulated with qemu-user,
// -cpu Westmere: SSE4.2, no AVX) it takes the portable lanes and renders the bytes the host's
// AVX2 lanes render; SPECULA_LANES=avx2 there is a clear error (exit 2), never SIGILL. A build
// with only the AVX2 lanes (SPECULA_SIMD=avx2) refuses such a CPU with exit 2. The test skips
// when qemu-x86_64 is not installed.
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
  // Runs `specula ARGS` with `lanes` as SPECULA_LANES ("" : unset) under qemu-user emulating
  // `cpu` (a qemu -cpu model name), or on the host when `cpu` is empty.
  static CommandResult specula_on_cpu(const std::string& cpu, const std::string& lanes,
                                      const std::string& args) {
    const std::string env = lanes.empty() ? "env -u SPECULA_LANES " : "env SPECULA_LANES=" + lanes + " ";
    const std::string emulator = cpu.empty() ? "" : "qemu-x86_64 -cpu " + cpu + " ";
    return run_command(env + emulator + shell_quote(cli_path()) + " " + args);
  }
};

#if defined(SPECULA_LANE_SETS_PORTABLE)
TEST_F(CpuGuard, CommandLineOnCpuWithoutAvx2RendersTheHostsBytes) {
  const CommandResult version = specula_on_cpu("Westmere", "", "--version");
  EXPECT_EQ(version.exit_code, 0) << version.output;
  EXPECT_NE(version.output.find("(portable)"), std::string::npos) << version.output;

  const std::string args = "render default --width 200 --height 120 --ssaa 2 --threads 2 -o ";
  const CommandResult emulated = specula_on_cpu("Westmere", "", args + out("westmere.png"));
  ASSERT_EQ(emulated.exit_code, 0) << emulated.output;
  const CommandResult host = specula_on_cpu("", "", args + out("host.png"));
  ASSERT_EQ(host.exit_code, 0) << host.output;
  const std::string westmere_png = read_file(dir / "westmere.png");
  EXPECT_FALSE(westmere_png.empty());
  EXPECT_TRUE(westmere_png == read_file(dir / "host.png"));
}
#else
TEST_F(CpuGuard, Avx2OnlyCommandLineOnCpuWithoutAvx2ExitsCleanly) {
  const CommandResult r = specula_on_cpu("Westmere", "", "--version");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("unsupported CPU"), std::string::npos) << r.output;
}
#endif

#if defined(SPECULA_LANE_SETS_AVX2)
TEST_F(CpuGuard, ForcingAvx2OnCpuWithoutAvx2IsAClearError) {
  const CommandResult r = specula_on_cpu("Westmere", "avx2", "--version");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("SPECULA_LANES=avx2, but this CPU lacks AVX2"), std::string::npos)
      << r.output;
}
#endif

TEST_F(CpuGuard, UnknownLanesValueIsAClearError) {
  const CommandResult r = specula_on_cpu("", "sse9", "--version");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("SPECULA_LANES='sse9' is neither avx2 nor portable"), std::string::npos)
      << r.output;
}

TEST_F(CpuGuard, CommandLineOnCpuWithAvx2Runs) {
  const CommandResult r = specula_on_cpu("max", "", "--version");
  EXPECT_EQ(r.exit_code, 0) << r.output;
}

}  // namespace
}  // namespace specula::test

// scripts/fit_cosn.py --check: the Remez fits, rounded to float, reproduce the committed
// shading/cosn/cosn_coefficients.h (same numpy, same output).
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "tests/support/run_command.h"

namespace specula::test {
namespace {

TEST(CosnFitScript, ReproducesTheCommittedCoefficients) {
  const std::string python = "/usr/bin/python3";
  if (run_command(python + " -c 'import numpy'").exit_code != 0)
    GTEST_SKIP() << "Debian python3 with numpy not found";
  // This file is tests/test_cosn_fit_script.cpp (CMake compiles it by absolute path).
  const auto root = std::filesystem::path(__FILE__).parent_path().parent_path();
  const std::string script = (root / "scripts" / "fit_cosn.py").string();
  const CommandResult r = run_command(python + " " + shell_quote(script) + " --check");
  EXPECT_EQ(r.exit_code, 0) << r.output;
}

}  // namespace
}  // namespace specula::test

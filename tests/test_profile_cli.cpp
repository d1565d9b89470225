// `specula profile`: the table it writes is complete and its error columns are real (the exact
// baseline differs by 0, a shape-only approximation by many levels, auto stays within the
// tolerance), and bad input leaves nothing behind.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "tests/support/cli_fixture.h"

namespace specula::test {
namespace {

namespace fs = std::filesystem;

class ProfileCli : public CliTest {
 protected:
  CommandResult profile(const std::string& args) const { return specula("profile " + args); }
};

TEST_F(ProfileCli, WritesOneRowPerMethodAndExponentWithRealErrors) {
  const CommandResult r = profile(
      "sphere:2000:2 --n 8,256 --methods schlick,exp2-poly-mid --width 96 --height 54 --repeat 1 "
      "--out " + q(dir.path));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* f : {"profile.csv", "frame_time_vs_n.png", "frame_time_vs_error.png", "worst_error.png"})
    EXPECT_TRUE(fs::is_regular_file(dir / f)) << f << "\n" << r.output;
  const auto rows = read_csv(dir / "profile.csv");
  ASSERT_EQ(rows.size(), 2u * 4u);  // n x (exact, schlick, exp2-poly-mid, auto)
  int schlick_worst = 0;
  for (const auto& row : rows) {
    const int diff = std::stoi(row.at("max_diff_levels"));
    EXPECT_GT(std::stod(row.at("median_ms")), 0.0);
    if (row.at("method") == "exact") {
      EXPECT_EQ(diff, 0);
    }
    if (row.at("method") == "auto") {
      EXPECT_LE(diff, 1) << "auto exceeded the 1-level tolerance";
    }
    if (row.at("method") == "schlick") schlick_worst = std::max(schlick_worst, diff);
  }
  EXPECT_GT(schlick_worst, 1) << "Schlick's shape-only approximation should show";
  for (const auto& e : fs::directory_iterator(dir.path))
    EXPECT_EQ(e.path().filename().string().rfind(".specula-staging", 0), std::string::npos);
}

// Ctrl-C (here SIGINT once the run has begun, with 40 exponents to render): exit 130 at the end
// of the current step, and the folder is left as it was.
TEST_F(ProfileCli, InterruptedRunExits130AndWritesNothing) {
  std::string ns = "1";
  for (int n = 2; n <= 40; ++n) ns += ',' + std::to_string(n);
  const CommandResult r = specula_interrupted_once_staging(
      dir.path, "profile sphere:1000 --width 320 --height 180 --repeat 20 --n " + ns + " --out " + q(dir.path));
  if (r.exit_code == 2 && r.output.find("matplotlib") != std::string::npos)
    GTEST_SKIP() << "Python 3 with matplotlib is missing: " << r.output;
  EXPECT_EQ(r.exit_code, 130) << r.output;
  EXPECT_NE(r.output.find("interrupted; nothing was written"), std::string::npos) << r.output;
  EXPECT_TRUE(fs::is_empty(dir.path));
}

TEST_F(ProfileCli, BadInputExitsTwoAndWritesNothing) {
  const std::string to_dir = " --width 32 --height 18 --out " + q(dir.path);
  for (const std::string& args : {std::string("sphere:100 --repeat 1 --n ''") + to_dir,
                                  std::string("sphere:100 --repeat 1 --n 8,-1") + to_dir,
                                  std::string("sphere:100 --repeat 1 --methods nosuch") + to_dir,
                                  std::string("no-such-file.gltf --repeat 1") + to_dir,
                                  std::string("sphere:100 --repeat 0") + to_dir}) {
    const CommandResult r = profile(args);
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.output;
    EXPECT_NE(r.output.find("specula:"), std::string::npos) << r.output;
  }
  EXPECT_TRUE(fs::is_empty(dir.path));
  const CommandResult unwritable = profile("sphere:100 --out /proc/specula-nope");
  EXPECT_EQ(unwritable.exit_code, 2) << unwritable.output;
}

}  // namespace
}  // namespace specula::test

// `specula profile`: the table it writes is complete and its error columns are real (the exact
// baseline differs by 0, a shape-only approximation by many levels, auto stays within the
// tolerance), its charts are complete PNGs of a size that reads on a laptop screen, its progress
// suits a log (or is absent, with --quiet), and bad input leaves nothing behind.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "tests/cli_stderr.h"
#include "tests/png_file.h"
#include "tests/support/cli_fixture.h"

namespace specula::test {
namespace {

namespace fs = std::filesystem;

class ProfileCli : public CliTest {
 protected:
  CommandResult profile(const std::string& args) const { return specula("profile " + args); }
};

TEST_F(ProfileCli, WritesOneRowPerMethodAndExponentWithRealErrors) {
  const fs::path out = dir / "profile", err = dir / "stderr.txt";
  const CommandResult r = specula_stderr_to(
      err, "profile sphere:2000:2 --n 8,256 --methods schlick,exp2-poly-mid --width 96 --height 54 --repeat 1 "
           "--out " + q(out));
  const std::string progress = read_file(err);
  ASSERT_EQ(r.exit_code, 0) << r.output << progress;
  // stderr is a file, not a terminal: one line per n and one for the charts, no redraws.
  EXPECT_EQ(progress,
            "profile: n = 8 (1 of 2) (0/8 steps done)\n"
            "profile: n = 256 (2 of 2) (4/8 steps done)\n"
            "profile: charts (8/8 steps done)\n");
  EXPECT_TRUE(fs::is_regular_file(out / "profile.csv"));
  // The charts read on a laptop screen (the error image too, although the frame is 96 x 54).
  for (const char* f : {"frame_time_vs_n.png", "frame_time_vs_error.png", "worst_error.png"}) {
    const auto size = read_png_size(out / f);
    ASSERT_TRUE(size) << f << " is not a complete PNG\n" << r.output;
    EXPECT_GE(size->width, 700u) << f;
    EXPECT_GE(size->height, 350u) << f;
    EXPECT_LE(size->width, 1600u) << f;
    EXPECT_LE(size->height, 1200u) << f;
  }
  const auto rows = read_csv(out / "profile.csv");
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
  // The worst case is named in the summary; nothing hidden is left (staging, the raw difference).
  EXPECT_NE(r.output.find("worst case: schlick at n = "), std::string::npos) << r.output;
  for (const auto& e : fs::directory_iterator(out))
    EXPECT_NE(e.path().filename().string()[0], '.') << e.path();
}

TEST_F(ProfileCli, QuietWritesNothingOnStderr) {
  const fs::path err = dir / "stderr.txt";
  const CommandResult r = specula_stderr_to(
      err, "profile sphere:200 --n 8 --methods schlick --width 32 --height 18 --repeat 1 --quiet --out " +
               q(dir / "profile"));
  ASSERT_EQ(r.exit_code, 0) << r.output << read_file(err);
  EXPECT_EQ(read_file(err), "");
  EXPECT_TRUE(fs::is_regular_file(dir / "profile" / "worst_error.png"));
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

// `specula cosn ...` on bad input: a clear message, exit code 2, and no output file. And the
// happy paths write their files (small --n/--methods so the test stays fast).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "tests/support/cli_fixture.h"

namespace specula::test {
namespace {

namespace fs = std::filesystem;

class CosnCli : public CliTest {
 protected:
  bool folder_is_empty() const { return fs::is_empty(dir.path); }
};

TEST_F(CosnCli, UnknownMethodExitsTwoAndNamesIt) {
  const auto csv = (dir / "a.csv").string();
  const auto r = specula("cosn accuracy --methods exact,nope --n 2 --csv " + shell_quote(csv));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("unknown method 'nope'"), std::string::npos) << r.output;
  EXPECT_TRUE(folder_is_empty());
}

TEST_F(CosnCli, BadExponentsExitTwo) {
  const auto csv = (dir / "a.csv").string();
  for (const std::string n : {"-1", "nan", "NaN", "inf", "1,,2", "\"\"", "abc", "2x", "20000"}) {
    const auto r = specula("cosn accuracy --methods exact --n " + n + " --csv " + shell_quote(csv));
    EXPECT_EQ(r.exit_code, 2) << "--n " << n << ": " << r.output;
    EXPECT_NE(r.output.find("--n"), std::string::npos) << r.output;
  }
  EXPECT_TRUE(folder_is_empty());
  const auto bench = specula("cosn bench --methods exact --n -3");
  EXPECT_EQ(bench.exit_code, 2) << bench.output;
}

TEST_F(CosnCli, UnwritablePathsExitTwoWithoutOutput) {
  const auto missing = (dir / "no" / "such" / "a.csv").string();
  auto r = specula("cosn accuracy --methods exact --n 2 --csv " + shell_quote(missing));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find(missing), std::string::npos) << r.output;
  // --out naming an existing file, not a folder.
  const auto file = dir / "plain-file";
  std::ofstream(file) << "keep";
  r = specula("cosn stability --methods schlick --out " + shell_quote(file.string()));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  std::ifstream in(file);
  std::string content;
  in >> content;
  EXPECT_EQ(content, "keep");
  // --csv naming a folder.
  r = specula("cosn accuracy --methods exact --n 2 --csv " + shell_quote(dir.path.string()));
  EXPECT_EQ(r.exit_code, 2) << r.output;
}

TEST_F(CosnCli, AccuracyWritesCsvWithOneRowPerMethodAndExponent) {
  const auto csv = dir / "acc.csv";
  const auto r = specula("cosn accuracy --methods exact,schlick --n 1,8 --csv " + shell_quote(csv.string()));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::ifstream in(csv);
  std::string line;
  int rows = 0;
  std::getline(in, line);
  EXPECT_EQ(line, "method,n,max_abs_error,mean_abs_error,x_at_max,bound,bound_kind");
  std::getline(in, line);
  EXPECT_EQ(line.substr(line.rfind(',') + 1), "certified") << line;  // exact, n = 1
  rows = 1;
  while (std::getline(in, line)) ++rows;
  EXPECT_EQ(rows, 4);
  // Only the CSV: no temporary left behind.
  EXPECT_EQ(std::distance(fs::directory_iterator(dir.path), fs::directory_iterator()), 1);
}

TEST_F(CosnCli, StabilityWritesOneHeatmapPerMethod) {
  const auto out = dir / "maps";
  const auto r = specula("cosn stability --methods schlick,limit-k4 --out " + shell_quote(out.string()));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(fs::is_regular_file(out / "cosn-stability-schlick.png"));
  EXPECT_TRUE(fs::is_regular_file(out / "cosn-stability-limit-k4.png"));
  EXPECT_GT(fs::file_size(out / "cosn-stability-schlick.png"), 1000u);
}

}  // namespace
}  // namespace specula::test

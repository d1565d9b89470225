// `specula cosn ...` on bad input: a clear message, exit code 2, and no output file. And the
// happy paths write their files (small --n/--methods so the test stays fast).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "tests/support/paths.h"
#include "tests/support/run_command.h"

namespace specula::test {
namespace {

namespace fs = std::filesystem;

class CosnCli : public ::testing::Test {
 protected:
  void SetUp() override {
    if (cli_path().empty()) GTEST_SKIP() << "the specula CLI is not built";
    dir_ = fs::temp_directory_path() /
           ("specula-cosn-cli-" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
            "-" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  CommandResult run(const std::string& args) { return run_command(shell_quote(cli_path()) + " " + args); }
  bool folder_is_empty() const { return fs::is_empty(dir_); }
  fs::path dir_;
};

TEST_F(CosnCli, UnknownMethodExitsTwoAndNamesIt) {
  const auto csv = (dir_ / "a.csv").string();
  const auto r = run("cosn accuracy --methods exact,nope --n 2 --csv " + shell_quote(csv));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("unknown method 'nope'"), std::string::npos) << r.output;
  EXPECT_TRUE(folder_is_empty());
}

TEST_F(CosnCli, BadExponentsExitTwo) {
  const auto csv = (dir_ / "a.csv").string();
  for (const std::string n : {"-1", "nan", "NaN", "inf", "1,,2", "\"\"", "abc", "2x", "20000"}) {
    const auto r = run("cosn accuracy --methods exact --n " + n + " --csv " + shell_quote(csv));
    EXPECT_EQ(r.exit_code, 2) << "--n " << n << ": " << r.output;
    EXPECT_NE(r.output.find("--n"), std::string::npos) << r.output;
  }
  EXPECT_TRUE(folder_is_empty());
  const auto bench = run("cosn bench --methods exact --n -3");
  EXPECT_EQ(bench.exit_code, 2) << bench.output;
}

TEST_F(CosnCli, UnwritablePathsExitTwoWithoutOutput) {
  const auto missing = (dir_ / "no" / "such" / "a.csv").string();
  auto r = run("cosn accuracy --methods exact --n 2 --csv " + shell_quote(missing));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find(missing), std::string::npos) << r.output;
  // --out naming an existing file, not a folder.
  const auto file = dir_ / "plain-file";
  std::ofstream(file) << "keep";
  r = run("cosn stability --methods schlick --out " + shell_quote(file.string()));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  std::ifstream in(file);
  std::string content;
  in >> content;
  EXPECT_EQ(content, "keep");
  // --csv naming a folder.
  r = run("cosn accuracy --methods exact --n 2 --csv " + shell_quote(dir_.string()));
  EXPECT_EQ(r.exit_code, 2) << r.output;
}

TEST_F(CosnCli, AccuracyWritesCsvWithOneRowPerMethodAndExponent) {
  const auto csv = dir_ / "acc.csv";
  const auto r = run("cosn accuracy --methods exact,schlick --n 1,8 --csv " + shell_quote(csv.string()));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::ifstream in(csv);
  std::string line;
  int rows = 0;
  std::getline(in, line);
  EXPECT_EQ(line, "method,n,max_abs_error,mean_abs_error,x_at_max,certified_bound");
  while (std::getline(in, line)) ++rows;
  EXPECT_EQ(rows, 4);
  // Only the CSV: no temporary left behind.
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_), fs::directory_iterator()), 1);
}

TEST_F(CosnCli, StabilityWritesOneHeatmapPerMethod) {
  const auto out = dir_ / "maps";
  const auto r = run("cosn stability --methods schlick,limit-k4 --out " + shell_quote(out.string()));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(fs::is_regular_file(out / "cosn-stability-schlick.png"));
  EXPECT_TRUE(fs::is_regular_file(out / "cosn-stability-limit-k4.png"));
  EXPECT_GT(fs::file_size(out / "cosn-stability-schlick.png"), 1000u);
}

}  // namespace
}  // namespace specula::test

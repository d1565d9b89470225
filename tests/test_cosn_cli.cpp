// `specula cosn ...` on bad input: a clear message, exit code 2, and no output file. And the
// happy paths write their files (small --n/--methods so the test stays fast): heatmaps that are
// complete PNGs of a size that reads on a laptop screen, and progress that suits a log.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <string>

#include "tests/cli_stderr.h"
#include "tests/png_file.h"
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

// A chart that reads on a laptop screen: at least 700 x 500 pixels, at most 1600 x 1200.
void expect_readable_chart(const fs::path& png) {
  const auto size = read_png_size(png);
  ASSERT_TRUE(size) << png << " is not a complete PNG";
  EXPECT_GE(size->width, 700u) << png;
  EXPECT_GE(size->height, 500u) << png;
  EXPECT_LE(size->width, 1600u) << png;
  EXPECT_LE(size->height, 1200u) << png;
}

TEST_F(CosnCli, StabilityWritesOneHeatmapChartPerMethodAndNothingElse) {
  const auto out = dir / "maps";
  const auto r = specula("cosn stability --methods schlick,limit-k4 --out " + shell_quote(out.string()));
  if (r.exit_code == 2 && r.output.find("matplotlib") != std::string::npos)
    GTEST_SKIP() << "Python 3 with matplotlib is missing: " << r.output;
  ASSERT_EQ(r.exit_code, 0) << r.output;
  expect_readable_chart(out / "cosn-stability-schlick.png");
  expect_readable_chart(out / "cosn-stability-limit-k4.png");
  // The grid the charts were drawn from was a temporary file.
  EXPECT_EQ(std::distance(fs::directory_iterator(out), fs::directory_iterator()), 2);
}

// With --csv the charts are drawn from that file, which stays: 256 n x 256 x rows per method.
TEST_F(CosnCli, StabilityWithCsvKeepsTheGridAndDrawsFromIt) {
  const auto out = dir / "maps";
  const auto csv = dir / "grid.csv";
  const auto r = specula("cosn stability --methods sg --csv " + shell_quote(csv.string()) + " --out " +
                         shell_quote(out.string()));
  if (r.exit_code == 2 && r.output.find("matplotlib") != std::string::npos)
    GTEST_SKIP() << "Python 3 with matplotlib is missing: " << r.output;
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(read_csv(csv).size(), 256u * 256u);
  expect_readable_chart(out / "cosn-stability-sg.png");
  EXPECT_EQ(std::distance(fs::directory_iterator(out), fs::directory_iterator()), 1);
}

// The heatmaps need matplotlib: without it, exit 2 before any work, no file written.
TEST_F(CosnCli, StabilityChartsWithoutMatplotlibExitTwoBeforeAnyWork) {
  const auto out = dir / "maps";
  const auto r = specula_with("SPECULA_PYTHON=/bin/false",
                              "cosn stability --methods schlick --csv " + q(dir / "grid.csv") + " --out " +
                                  shell_quote(out.string()));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("matplotlib"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir / "grid.csv"));
  EXPECT_TRUE(!fs::exists(out) || fs::is_empty(out));
}

// Progress on stderr that is not a terminal: one line per n, no carriage return; --quiet: none.
TEST_F(CosnCli, BenchProgressIsOneLinePerExponentOffATerminalAndNoneWhenQuiet) {
  const auto err = dir / "stderr.txt";
  const std::string args =
      "cosn bench --methods schlick --n 8,1000 --min-time 0.001 --csv " + q(dir / "b.csv");
  const auto r = specula_stderr_to(err, args);
  ASSERT_EQ(r.exit_code, 0) << r.output << read_file(err);
  const std::string progress = read_file(err);
  EXPECT_EQ(progress.find('\r'), std::string::npos) << progress;
  // Half the measurements are done when the second n begins.
  const std::regex lines(R"(cosn bench: n = 8 \(0/(\d+) steps done\)\n)"
                         R"(cosn bench: n = 1000 \((\d+)/\1 steps done\)\n)");
  std::smatch m;
  ASSERT_TRUE(std::regex_match(progress, m, lines)) << progress;
  EXPECT_EQ(2 * std::stoi(m[2]), std::stoi(m[1])) << progress;
  const auto quiet = specula_stderr_to(err, args + " --quiet");
  ASSERT_EQ(quiet.exit_code, 0) << quiet.output;
  EXPECT_EQ(read_file(err), "");
}

// On a terminal (here a pseudo-terminal made by util-linux `script`), the bar is redrawn in place.
TEST_F(CosnCli, BenchProgressRedrawsOneLineOnATerminal) {
  if (run_command("command -v script").exit_code != 0)
    GTEST_SKIP() << "util-linux 'script' is missing: no pseudo-terminal to run the program on";
  const std::string command = shell_quote(cli_path()) +
                              " cosn bench --methods schlick --n 8 --min-time 0.001 --csv " + q(dir / "b.csv");
  const auto r = run_command("script -qec " + shell_quote(command) + " /dev/null");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("\r\033[Kcosn bench ["), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("cosn bench: n = 8"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace specula::test

// `specula cosn report`: bad input exits 2 naming the problem and leaves the report folder as it
// was (not created when it did not exist); a small real run writes a report that opens offline
// (every image it shows is in the folder, nothing is fetched from elsewhere), the CSVs it shows
// with one row per measurement, a generated text per method, charts that are complete PNGs of a
// size that reads on a laptop screen, and progress that suits a log (or none, with --quiet).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "tests/cli_stderr.h"
#include "tests/png_file.h"
#include "tests/support/cli_fixture.h"

namespace specula::test {
namespace {

namespace fs = std::filesystem;

class CosnReportCli : public CliTest {
 protected:
  CommandResult report(const std::string& args) const { return specula("cosn report " + args); }
};

TEST_F(CosnReportCli, BadInputExitsTwoNamingTheProblemAndWritesNothing) {
  const fs::path out = dir / "report";
  const std::string to = " --min-time 0.001 --out " + q(out);
  // {arguments, what the message must name}. (Every CLI start costs a noticeable fraction of a
  // second; the other bad exponents are the same parser, tested in test_cosn_cli.cpp.)
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"--methods schlick,nope --n 8" + to, "unknown method 'nope'"},
      {"--methods schlick --n ''" + to, "--n: empty list"},
      {"--methods schlick --n 8,-1" + to, "'-1' is negative"},
      {"--methods schlick --n 8 --min-time 0 --out " + q(out), "min-time"},
      {"--methods schlick --n 8", "--out"}};
  for (const auto& [args, word] : cases) {
    const CommandResult r = report(args);
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.output;
    EXPECT_NE(r.output.find(word), std::string::npos) << args << "\n" << r.output;
    EXPECT_FALSE(fs::exists(out)) << args;
  }
  // An existing report folder is left exactly as it was.
  fs::create_directories(out);
  std::ofstream(out / "report.html") << "old report";
  EXPECT_EQ(report("--methods nope --n 8" + to).exit_code, 2);
  EXPECT_EQ(read_file(out / "report.html"), "old report");
  EXPECT_EQ(std::distance(fs::directory_iterator(out), fs::directory_iterator()), 1);
  // --out naming a file, or a folder that cannot be made.
  const CommandResult file = report("--methods schlick --n 8 --min-time 0.001 --out " + q(out / "report.html"));
  EXPECT_EQ(file.exit_code, 2) << file.output;
  EXPECT_NE(file.output.find("not a folder"), std::string::npos) << file.output;
  EXPECT_EQ(read_file(out / "report.html"), "old report");
  const CommandResult unwritable = report("--methods schlick --n 8 --min-time 0.001 --out /proc/specula-nope");
  EXPECT_EQ(unwritable.exit_code, 2) << unwritable.output;
  EXPECT_NE(unwritable.output.find("/proc/specula-nope"), std::string::npos) << unwritable.output;
}

// Ctrl-C in the middle of the measurements: the run stops at the end of its current step with
// exit 130, and the folder is as it was (no staging folder, no half a report). The SIGINT comes
// as soon as the run has begun, with 30 exponents at 0.5 s per benchmark entry to measure.
TEST_F(CosnReportCli, InterruptedRunExits130AndLeavesTheFolderAsItWas) {
  const fs::path out = dir / "report";
  fs::create_directories(out);
  std::ofstream(out / "report.html") << "old report";
  std::string ns = "1";
  for (int n = 2; n <= 30; ++n) ns += ',' + std::to_string(n);
  const CommandResult r = specula_interrupted_once_staging(
      out, "cosn report --methods schlick --min-time 0.5 --n " + ns + " --out " + q(out));
  if (r.exit_code == 2 && r.output.find("matplotlib") != std::string::npos)
    GTEST_SKIP() << "Python 3 with matplotlib is missing: " << r.output;
  EXPECT_EQ(r.exit_code, 130) << r.output;
  EXPECT_NE(r.output.find("interrupted; nothing was written"), std::string::npos) << r.output;
  EXPECT_EQ(read_file(out / "report.html"), "old report");
  EXPECT_EQ(std::distance(fs::directory_iterator(out), fs::directory_iterator()), 1);
}

// Ctrl-C while the chart script runs: system() ignores SIGINT in specula then, so only the
// script's death by the signal tells; that too exits 130 and writes nothing. The "Python" here
// passes the matplotlib probe and dies of SIGINT when asked to run the script.
TEST_F(CosnReportCli, ChartScriptKilledByInterruptExits130AndWritesNothing) {
  const fs::path out = dir / "report";
  const fs::path python = dir / "python-killed-by-sigint";
  std::ofstream(python) << "#!/bin/sh\n[ \"$1\" = -c ] && exit 0\nkill -INT $$\n";
  fs::permissions(python, fs::perms::owner_all);
  const CommandResult r = specula_with("SPECULA_PYTHON=" + q(python),
                                       "cosn report --methods schlick --n 8 --min-time 0.001 --out " + q(out));
  EXPECT_EQ(r.exit_code, 130) << r.output;
  EXPECT_NE(r.output.find("interrupted; nothing was written"), std::string::npos) << r.output;
  EXPECT_TRUE(fs::is_empty(out)) << "the staging folder or a file was left in " << out;
}

// SPECULA_PYTHON names the interpreter: one without matplotlib is an error before any work,
// not a silent fall-back to another Python.
TEST_F(CosnReportCli, PythonWithoutMatplotlibIsAClearErrorBeforeAnyWork) {
  const fs::path out = dir / "report";
  const CommandResult r =
      specula_with("SPECULA_PYTHON=/bin/false", "cosn report --methods schlick --n 8 --out " + q(out));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("SPECULA_PYTHON='/bin/false'"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("matplotlib"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(CosnReportCli, SmallRunWritesASelfContainedReport) {
  const fs::path out = dir / "report";
  const fs::path err = dir / "stderr.txt";
  const CommandResult r = specula_stderr_to(
      // (A method or n given twice is measured once.)
      err, "cosn report --methods schlick,exp2-poly-mid,schlick --n 8,1000,8 --min-time 0.001 --out " + q(out));
  const std::string progress = read_file(err);
  if (r.exit_code == 2 && progress.find("matplotlib") != std::string::npos)
    GTEST_SKIP() << "Python 3 with matplotlib is missing: " << progress;
  ASSERT_EQ(r.exit_code, 0) << r.output << progress;
  // stderr is a file, not a terminal: one line per major step, no carriage-return redraws.
  EXPECT_EQ(progress.find('\r'), std::string::npos) << progress;
  EXPECT_EQ(progress,
            "cosn report: accuracy, 2 exponents (0/7 steps done)\n"
            "cosn report: error of the pow peers (2/7 steps done)\n"
            "cosn report: bench, 2 exponents (2/7 steps done)\n"
            "cosn report: stability grid, 2 methods (4/7 steps done)\n"
            "cosn report: charts and report.html (6/7 steps done)\n");

  const std::string page = read_file(out / "report.html");
  ASSERT_FALSE(page.empty());
  // Opens offline: every image is a file in the folder, and nothing points elsewhere.
  std::set<std::string> images;
  const std::regex img(R"(<img src="([^"]+)\")");
  for (auto it = std::sregex_iterator(page.begin(), page.end(), img); it != std::sregex_iterator(); ++it)
    images.insert((*it)[1].str());
  for (const std::string& src : images) {
    EXPECT_EQ(src.find('/'), std::string::npos) << src;
    // Every chart reads on a laptop screen: at least 700 x 500 pixels, at most 1600 x 1200.
    const auto size = read_png_size(out / src);
    ASSERT_TRUE(size) << src << " is not a complete PNG";
    EXPECT_GE(size->width, 700u) << src;
    EXPECT_GE(size->height, 500u) << src;
    EXPECT_LE(size->width, 1600u) << src;
    EXPECT_LE(size->height, 1200u) << src;
  }
  for (const char* chart : {"pareto_n8.png", "pareto_n1000.png", "cost_vs_n.png", "error_vs_n.png",
                            "cosn-stability-schlick.png", "cosn-stability-exp2-poly-mid.png"})
    EXPECT_EQ(images.count(chart), 1u) << chart;
  for (const char* external : {"http:", "https:", "<script", "<link", "@import", "//"})
    EXPECT_EQ(page.find(external), std::string::npos) << external;

  // The CSVs: one row per measurement, with the columns the charts read.
  const auto accuracy = read_csv(out / "accuracy.csv");
  ASSERT_EQ(accuracy.size(), 2u * 2u);  // methods x n
  for (const auto& row : accuracy) {
    EXPECT_TRUE(row.count("max_abs_error") && row.count("bound") && row.count("bound_kind"));
    EXPECT_LE(std::stod(row.at("max_abs_error")), std::stod(row.at("bound"))) << row.at("method");
  }
  const auto bench = read_csv(out / "bench.csv");
  EXPECT_EQ(bench.size(), 2u * 2u * 2u * 2u);  // methods x n x (lobe, uniform) x (IEEE, FTZ)
  for (const auto& row : bench) EXPECT_GT(std::stod(row.at("ns_per_8")), 0.0);
  const auto peers = read_csv(out / "pow_peers_accuracy.csv");
  ASSERT_GE(peers.size(), 2u);  // at least the scalar powf loop, at both n
  EXPECT_EQ(peers.size() % 2, 0u);
  for (const auto& row : peers) {
    if (row.at("peer") == "powf") {
      EXPECT_LT(std::stod(row.at("max_abs_error")), 1e-6);  // an exact pow
    }
  }
  const auto stability = read_csv(out / "stability_summary.csv");
  ASSERT_EQ(stability.size(), 2u);
  for (const auto& row : stability) {
    EXPECT_EQ(row.at("cells"), "65536");
    if (row.at("method") == "schlick") {
      EXPECT_GT(std::stoi(row.at("cells_over_1_255")), 0);  // shape only
    }
  }
  EXPECT_EQ(read_csv(out / "methods.csv").size(), 2u);

  // A generated text per method, with the facts it is computed from.
  for (const char* method : {"schlick", "exp2-poly-mid"}) {
    const size_t at = page.find(std::string("id=\"method-") + method + "\"");
    ASSERT_NE(at, std::string::npos) << method;
    const std::string text = page.substr(at, page.find("</div></div>", at) - at);
    for (const char* fact : {"Largest measured error", "Cost, ns per eight lanes", "Pareto front", "Stability grid"})
      EXPECT_NE(text.find(fact), std::string::npos) << method << ": " << fact << "\n" << text;
  }
  // Schlick's form is shape-only (error 0.17 at n = 8); exp2-poly-mid stays within 1/1023.
  EXPECT_NE(page.find("<b>Exceeds 1/255</b> for n in [8, 1000]"), std::string::npos);
  EXPECT_NE(page.find("Max abs error &le; 1/1023 for n in [8, 1000]"), std::string::npos);

  // Nothing but the report: no staging folder, no temporary grid.
  for (const auto& e : fs::directory_iterator(out))
    EXPECT_NE(e.path().filename().string()[0], '.') << e.path();
}

// A second report into the same folder removes the files of the first that it does not write
// again (here the Pareto chart of an exponent no longer asked for), and nothing else.
TEST_F(CosnReportCli, RerunRemovesOnlyTheStaleFilesOfThePreviousReport) {
  const fs::path out = dir / "report";
  const std::string rest = " --methods schlick --min-time 0.001 --out " + q(out);
  const CommandResult first = report("--n 8,1000" + rest);
  if (first.exit_code == 2 && first.output.find("matplotlib") != std::string::npos)
    GTEST_SKIP() << "Python 3 with matplotlib is missing: " << first.output;
  ASSERT_EQ(first.exit_code, 0) << first.output;
  ASSERT_TRUE(fs::is_regular_file(out / "pareto_n1000.png"));
  std::ofstream(out / "my-notes.txt") << "the user's";

  // --quiet: nothing at all on stderr.
  const fs::path err = dir / "stderr.txt";
  const CommandResult second = specula_stderr_to(err, "cosn report --quiet --n 8" + rest);
  ASSERT_EQ(second.exit_code, 0) << second.output << read_file(err);
  EXPECT_EQ(read_file(err), "");
  EXPECT_FALSE(fs::exists(out / "pareto_n1000.png"));
  EXPECT_TRUE(fs::is_regular_file(out / "pareto_n8.png"));
  EXPECT_TRUE(fs::is_regular_file(out / "report.html"));
  EXPECT_EQ(read_file(out / "my-notes.txt"), "the user's");
  // The manifest lists exactly what the second run wrote.
  std::set<std::string> listed, present;
  std::ifstream manifest(out / "specula-files.txt");
  for (std::string line; std::getline(manifest, line);) listed.insert(line);
  for (const auto& e : fs::directory_iterator(out)) present.insert(e.path().filename().string());
  present.erase("my-notes.txt");
  EXPECT_EQ(listed, present);
}

}  // namespace
}  // namespace specula::test

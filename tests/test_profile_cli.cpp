// `specula profile`: the table it writes is complete and its error columns are real (the exact
// baseline differs by 0, a shape-only approximation by many levels, auto stays within the
// tolerance), and bad input leaves nothing behind.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "tests/support/paths.h"
#include "tests/support/run_command.h"

namespace specula::test {
namespace {

namespace fs = std::filesystem;

fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("specula-profile-test-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::vector<std::map<std::string, std::string>> read_csv(const fs::path& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> header;
  std::stringstream hs(line);
  for (std::string h; std::getline(hs, h, ',');) header.push_back(h);
  std::vector<std::map<std::string, std::string>> rows;
  while (std::getline(in, line)) {
    std::stringstream ls(line);
    std::map<std::string, std::string> row;
    size_t i = 0;
    for (std::string v; std::getline(ls, v, ',') && i < header.size(); ++i) row[header[i]] = v;
    rows.push_back(row);
  }
  return rows;
}

std::string profile(const std::string& args) { return shell_quote(cli_path()) + " profile " + args; }

TEST(ProfileCli, WritesOneRowPerMethodAndExponentWithRealErrors) {
  if (cli_path().empty()) GTEST_SKIP() << "the command line is not built";
  const fs::path dir = fresh_dir("ok");
  const CommandResult r = run_command(
      profile("sphere:2000:2 --n 8,256 --methods schlick,exp2-poly-mid --width 96 --height 54 "
              "--repeat 1 --out " + shell_quote(dir.string())));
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
  for (const auto& e : fs::directory_iterator(dir))
    EXPECT_EQ(e.path().filename().string().rfind(".specula-staging", 0), std::string::npos);
  fs::remove_all(dir);
}

TEST(ProfileCli, BadInputExitsTwoAndWritesNothing) {
  if (cli_path().empty()) GTEST_SKIP() << "the command line is not built";
  const fs::path dir = fresh_dir("bad");
  const std::string out = " --width 32 --height 18 --out " + shell_quote(dir.string());
  for (const std::string& args : {std::string("sphere:100 --repeat 1 --n ''") + out,
                                  std::string("sphere:100 --repeat 1 --n 8,-1") + out,
                                  std::string("sphere:100 --repeat 1 --methods nosuch") + out,
                                  std::string("no-such-file.gltf --repeat 1") + out,
                                  std::string("sphere:100 --repeat 0") + out}) {
    const CommandResult r = run_command(profile(args));
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.output;
    EXPECT_NE(r.output.find("specula:"), std::string::npos) << r.output;
  }
  EXPECT_TRUE(fs::is_empty(dir));
  const CommandResult unwritable = run_command(profile("sphere:100 --out /proc/specula-nope"));
  EXPECT_EQ(unwritable.exit_code, 2) << unwritable.output;
  fs::remove_all(dir);
}

}  // namespace
}  // namespace specula::test

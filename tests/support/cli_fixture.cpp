#include "tests/support/cli_fixture.h"

#include <fstream>
#include <sstream>

#include "tests/support/paths.h"

namespace specula::test {

void CliTest::SetUp() {
  if (cli_path().empty()) GTEST_SKIP() << "the specula CLI is not built";
}

CommandResult CliTest::specula(const std::string& args) const {
  return run_command(shell_quote(cli_path()) + " " + args);
}

CommandResult CliTest::specula_with(const std::string& environment, const std::string& args) const {
  std::string command = environment;
  command += ' ';
  command += shell_quote(cli_path());
  command += ' ';
  command += args;
  return run_command(command);
}

CommandResult CliTest::specula_interrupted_once_staging(const std::filesystem::path& folder,
                                                        const std::string& args) const {
  // Polls every 50 ms for up to 2 minutes, and stops waiting if the program has already ended.
  // In a subshell, so that run_command's 2>&1 covers the program's stderr too.
  std::string command = "( ";
  command += shell_quote(cli_path());
  command += ' ';
  command += args;
  command += " & pid=$!; i=0; while [ ! -d ";
  command += shell_quote(folder.string());
  command += "/.specula-staging-$pid ] && kill -0 $pid 2>/dev/null && [ $i -lt 2400 ]; do "
             "sleep 0.05; i=$((i+1)); done; kill -INT $pid 2>/dev/null; wait $pid )";
  return run_command(command);
}

std::string read_file(const std::filesystem::path& path) {
  std::ifstream f(path, std::ios::binary);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

std::vector<std::map<std::string, std::string>> read_csv(const std::filesystem::path& path) {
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

}  // namespace specula::test

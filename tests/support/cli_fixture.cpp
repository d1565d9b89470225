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

CommandResult CliTest::specula_interrupted_after(int seconds, const std::string& args) const {
  std::string command = "timeout --preserve-status -s INT ";
  command += std::to_string(seconds);
  command += ' ';
  command += shell_quote(cli_path());
  command += ' ';
  command += args;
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

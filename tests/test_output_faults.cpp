// Every file the command line writes goes through apps/atomic_file.h. Its system calls fail on
// demand (SPECULA_TEST_WRITE_FAULT), since tests run as root, for whom no folder is read-only:
// a full disk, a failed fsync or a failed rename exit 2 with a message naming the file and the
// reason, leave no temporary file and leave an existing file as it was; short writes are
// continued, so the file comes out whole.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "tests/support/cli_fixture.h"

namespace specula {
namespace {

namespace fs = std::filesystem;

struct Writer {
  std::string name;       // what is written
  std::string file;       // the output's file name
  std::string arguments;  // the command, "%" standing for the output's quoted path
};

const std::vector<Writer>& writers() {
  static const std::vector<Writer> w = {
      {"render png", "out.png", "render sphere:200:2 --width 32 --height 18 -o %"},
      {"render exr", "out.exr", "render sphere:200:2 --width 32 --height 18 -o %"},
      {"cosn csv", "out.csv", "cosn accuracy --methods schlick --n 8 --csv %"}};
  return w;
}

// The file's bytes with an EXR header's capDate value (the time of writing, 19 characters after
// its type and size) blanked.
std::string without_date(std::string bytes) {
  const std::string key("capDate\0string\0\x13\0\0\0", 19);
  const size_t at = bytes.find(key);
  if (at != std::string::npos && at + key.size() + 19 <= bytes.size()) bytes.replace(at + key.size(), 19, 19, '-');
  return bytes;
}

class OutputFaults : public test::CliTest {
 protected:
  test::CommandResult run(const Writer& w, const std::string& fault) const {
    std::string args = w.arguments;
    args.replace(args.find('%'), 1, out(w.file));
    return specula_with(fault.empty() ? "" : "SPECULA_TEST_WRITE_FAULT=" + fault, args);
  }
  std::vector<std::string> files_in_folder() const {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir.path)) names.push_back(e.path().filename().string());
    return names;
  }
};

TEST_F(OutputFaults, FailedWritesExitTwoNameTheFileAndKeepTheExistingOne) {
  // {fault, a word of the system's reason}
  const std::vector<std::pair<std::string, std::string>> faults = {
      {"full_disk", "No space left"}, {"fsync", "fsync"}, {"rename", "rename"}};
  for (const Writer& w : writers()) {
    for (const auto& [fault, reason] : faults) {
      const fs::path target = dir / w.file;
      // No file before: none after.
      fs::remove(target);
      auto r = run(w, fault);
      EXPECT_EQ(r.exit_code, 2) << w.name << ", " << fault << ": " << r.output;
      EXPECT_NE(r.output.find(target.string()), std::string::npos) << w.name << ", " << fault << ": " << r.output;
      EXPECT_NE(r.output.find(reason), std::string::npos) << w.name << ", " << fault << ": " << r.output;
      EXPECT_EQ(files_in_folder(), std::vector<std::string>{}) << w.name << ", " << fault;
      // An existing file: the same bytes after.
      { std::ofstream(target) << "precious"; }
      r = run(w, fault);
      EXPECT_EQ(r.exit_code, 2) << w.name << ", " << fault << ": " << r.output;
      EXPECT_EQ(test::read_file(target), "precious") << w.name << ", " << fault;
      EXPECT_EQ(files_in_folder(), std::vector<std::string>{w.file}) << w.name << ", " << fault;
    }
    fs::remove(dir / w.file);
  }
}

TEST_F(OutputFaults, ShortWritesAreContinuedToTheWholeFile) {
  for (const Writer& w : writers()) {
    const fs::path target = dir / w.file;
    auto r = run(w, "");
    ASSERT_EQ(r.exit_code, 0) << w.name << ": " << r.output;
    const std::string whole = without_date(test::read_file(target));
    ASSERT_GT(whole.size(), 7u) << w.name;
    { std::ofstream(target) << "precious"; }
    r = run(w, "short_write");
    ASSERT_EQ(r.exit_code, 0) << w.name << ": " << r.output;
    EXPECT_TRUE(without_date(test::read_file(target)) == whole) << w.name << ": not the same bytes";
    EXPECT_EQ(files_in_folder(), std::vector<std::string>{w.file}) << w.name;
    fs::remove(target);
  }
}

TEST_F(OutputFaults, AFailedCommitOfAResultFolderLeavesTheOldResults) {
  // profile --out: its files are moved into the folder by StagingFolder::commit.
  const fs::path results = dir / "results";
  fs::create_directory(results);
  { std::ofstream(results / "profile.csv") << "precious"; }
  const std::string args = "profile sphere:200 --n 8 --methods schlick --width 32 --height 18 --repeat 1 --quiet --out " +
                           q(results);
  for (const std::string fault : {"fsync", "rename"}) {
    const auto r = specula_with("SPECULA_TEST_WRITE_FAULT=" + fault, args);
    EXPECT_EQ(r.exit_code, 2) << fault << ": " << r.output;
    EXPECT_NE(r.output.find(results.string()), std::string::npos) << fault << ": " << r.output;
    EXPECT_EQ(test::read_file(results / "profile.csv"), "precious") << fault;
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(results)) names.push_back(e.path().filename().string());
    EXPECT_EQ(names, std::vector<std::string>{"profile.csv"}) << fault;
  }
}

}  // namespace
}  // namespace specula

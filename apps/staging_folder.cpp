#include "apps/staging_folder.h"

#include <unistd.h>

#include <fstream>
#include <set>
#include <string>

#include "apps/atomic_file.h"
#include "apps/command.h"

namespace specula::cli {

namespace {

namespace fs = std::filesystem;

// The file names a previous commit listed; only plain names (no folder part, not hidden), so a
// hand-edited manifest cannot point a removal outside the folder.
std::set<std::string> read_manifest(const fs::path& file) {
  std::set<std::string> names;
  std::ifstream in(file);
  for (std::string line; std::getline(in, line);)
    if (!line.empty() && line[0] != '.' && line.find('/') == std::string::npos) names.insert(line);
  return names;
}

}  // namespace

StagingFolder::StagingFolder(const fs::path& destination)
    : destination_(destination),
      staging_(destination / (".specula-staging-" + std::to_string(::getpid()))) {
  std::error_code ec;
  fs::remove_all(staging_, ec);
  if (!fs::create_directory(staging_, ec))
    throw Failure("cannot create a folder in '" + destination.string() + "': " + ec.message());
}

StagingFolder::~StagingFolder() {
  std::error_code ec;
  fs::remove_all(staging_, ec);
}

void StagingFolder::commit() {
  std::error_code ec;
  std::set<std::string> written;
  for (const auto& entry : fs::directory_iterator(staging_, ec)) written.insert(entry.path().filename().string());
  if (ec) throw Failure("cannot read '" + staging_.string() + "': " + ec.message());
  // Every result is made durable before the first one is moved, so that a crash after the
  // moves cannot leave an empty or truncated file under a result's name.
  for (const std::string& name : written) sync_file(staging_ / name);
  std::string manifest;
  written.insert(kManifestName);
  for (const std::string& name : written) manifest += name + '\n';
  write_file_atomically(staging_ / kManifestName, std::string_view(manifest));
  const std::set<std::string> previous = read_manifest(destination_ / kManifestName);
  for (const std::string& name : written) rename_file(staging_ / name, destination_ / name);
  sync_file(destination_);
  for (const std::string& name : previous) {
    // A stale result of the previous run; a folder of that name is not ours to remove.
    if (!written.count(name) && fs::is_regular_file(destination_ / name, ec)) fs::remove(destination_ / name, ec);
  }
  fs::remove_all(staging_, ec);
}

}  // namespace specula::cli

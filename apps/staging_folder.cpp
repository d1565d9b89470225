#include "apps/staging_folder.h"

#include <unistd.h>

#include <string>

#include "apps/command.h"

namespace specula::cli {

StagingFolder::StagingFolder(const std::filesystem::path& destination)
    : destination_(destination),
      staging_(destination / (".specula-staging-" + std::to_string(::getpid()))) {
  std::error_code ec;
  std::filesystem::remove_all(staging_, ec);
  if (!std::filesystem::create_directory(staging_, ec))
    throw Failure("cannot create a folder in '" + destination.string() + "': " + ec.message());
}

StagingFolder::~StagingFolder() {
  std::error_code ec;
  std::filesystem::remove_all(staging_, ec);
}

void StagingFolder::commit() {
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(staging_, ec)) {
    const std::filesystem::path target = destination_ / entry.path().filename();
    std::filesystem::rename(entry.path(), target, ec);
    if (ec) throw Failure("cannot move results into '" + destination_.string() + "': " + ec.message());
  }
  if (ec) throw Failure("cannot read '" + staging_.string() + "': " + ec.message());
  std::filesystem::remove_all(staging_, ec);
}

}  // namespace specula::cli

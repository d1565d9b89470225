// A folder of results that appears complete or not at all: files are written into a hidden
// staging folder inside the destination and moved into it by commit(); if commit() is never
// reached (an error), the staging folder is removed and the destination is as it was.
#pragma once

#include <filesystem>

namespace specula::cli {

class StagingFolder {
 public:
  explicit StagingFolder(const std::filesystem::path& destination);  // destination must exist
  ~StagingFolder();
  StagingFolder(const StagingFolder&) = delete;
  StagingFolder& operator=(const StagingFolder&) = delete;

  const std::filesystem::path& path() const { return staging_; }
  // Moves every file of the staging folder into the destination (replacing files of the same
  // name) and removes the staging folder. Throws Failure on an I/O error.
  void commit();

 private:
  std::filesystem::path destination_, staging_;
};

}  // namespace specula::cli

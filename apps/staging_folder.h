// A folder of results that appears complete or not at all: files are written into a hidden
// staging folder inside the destination and moved into it by commit(); if commit() is never
// reached (an error), the staging folder is removed and the destination is as it was. Files are
// fsync'd before they are moved; should a move fail part way (an error naming the file), the
// files already moved are complete.
// commit() also lists the files it moved in the destination's kManifestName, so that the next
// commit into the same folder removes the files of this one that it does not write again (a
// report of other exponents leaves no stale charts behind); files it did not write are never
// touched.
#pragma once

#include <filesystem>

namespace specula::cli {

class StagingFolder {
 public:
  static constexpr const char* kManifestName = "specula-files.txt";  // one file name per line

  explicit StagingFolder(const std::filesystem::path& destination);  // destination must exist
  ~StagingFolder();
  StagingFolder(const StagingFolder&) = delete;
  StagingFolder& operator=(const StagingFolder&) = delete;

  const std::filesystem::path& path() const { return staging_; }
  // Moves every file of the staging folder into the destination (replacing files of the same
  // name), writes the manifest, removes the files the previous manifest lists that were not
  // written again, and removes the staging folder. Throws Failure on an I/O error.
  void commit();

 private:
  std::filesystem::path destination_, staging_;
};

}  // namespace specula::cli

// The one check every command makes before a long computation that ends in writing a file
// (`render -o`, `cosn ... --csv`): fail fast, naming the file, instead of failing at the end.
#pragma once

#include <filesystem>

namespace specula::cli {

// Throws Failure naming `path` when it cannot be written: it is empty or a folder, its folder
// is missing or not writable, or it exists and is not writable.
void check_output_path(const std::filesystem::path& path);

}  // namespace specula::cli

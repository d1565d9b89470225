#include "apps/output_path.h"

#include <unistd.h>

#include <string>
#include <system_error>

#include "apps/command.h"

namespace specula::cli {

void check_output_path(const std::filesystem::path& path) {
  if (path.empty()) throw Failure("no output file given");
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw Failure("output file '" + path.string() + "' is a folder");
  const std::filesystem::path folder = path.has_parent_path() ? path.parent_path() : ".";
  if (!std::filesystem::is_directory(folder, ec))
    throw Failure("output file '" + path.string() + "': folder '" + folder.string() +
                  "' does not exist");
  if (::access(folder.c_str(), W_OK) != 0)
    throw Failure("output file '" + path.string() + "': folder '" + folder.string() +
                  "' is not writable");
  if (std::filesystem::exists(path, ec) && ::access(path.c_str(), W_OK) != 0)
    throw Failure("output file '" + path.string() + "' exists and is not writable");
}

}  // namespace specula::cli

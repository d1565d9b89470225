// The one way the command line writes a file: to a temporary name in the destination's folder,
// written in full (short writes are continued), fsync'd, closed and renamed over the destination
// (then the folder is fsync'd). On any error the temporary file is removed, the destination is
// as it was (absent, or its old complete content) and Failure names the destination and the
// system's reason.
//
// Fault injection for tests (tests run as root, for whom no folder is read-only): the
// environment variable SPECULA_TEST_WRITE_FAULT makes the system calls of these functions fail:
//   short_write   every write() stores at most 7 bytes (the file must still come out whole)
//   full_disk     write() fails with ENOSPC once half of the bytes are stored
//   fsync         fsync() of the file fails with EIO
//   rename        rename() fails with EXDEV
#pragma once

#include <cstddef>
#include <filesystem>
#include <span>
#include <string_view>

namespace specula::cli {

void write_file_atomically(const std::filesystem::path& path, std::span<const std::byte> bytes);
void write_file_atomically(const std::filesystem::path& path, std::string_view bytes);

// Makes the file at `path` durable (open, fsync, close); throws Failure naming it.
void sync_file(const std::filesystem::path& path);

// rename(2) through the same fault injection; throws Failure naming `to`.
void rename_file(const std::filesystem::path& from, const std::filesystem::path& to);

}  // namespace specula::cli

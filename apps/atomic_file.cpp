#include "apps/atomic_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "apps/command.h"

namespace specula::cli {
namespace {

namespace fs = std::filesystem;

enum class Fault { none, short_write, full_disk, fsync, rename };

// Read on every call, so that a test may change it between writes.
Fault injected_fault() {
  const char* v = std::getenv("SPECULA_TEST_WRITE_FAULT");
  if (!v) return Fault::none;
  const std::string_view s(v);
  if (s == "short_write") return Fault::short_write;
  if (s == "full_disk") return Fault::full_disk;
  if (s == "fsync") return Fault::fsync;
  if (s == "rename") return Fault::rename;
  return Fault::none;
}

std::string reason(int error) { return std::strerror(error); }

[[noreturn]] void fail(const fs::path& path, const std::string& what) {
  throw Failure("cannot write '" + path.string() + "': " + what);
}

// Closes the descriptor and removes the temporary file unless released.
class TemporaryFile {
 public:
  explicit TemporaryFile(const fs::path& destination)
      : path_(destination.parent_path() /
              ("." + destination.filename().string() + ".tmp-" + std::to_string(::getpid()))) {
    fd_ = ::open(path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
    if (fd_ < 0) fail(destination, "cannot create '" + path_.string() + "': " + reason(errno));
  }
  ~TemporaryFile() {
    if (fd_ >= 0) ::close(fd_);
    if (!released_) ::unlink(path_.c_str());
  }
  TemporaryFile(const TemporaryFile&) = delete;
  TemporaryFile& operator=(const TemporaryFile&) = delete;

  int fd() const { return fd_; }
  const fs::path& path() const { return path_; }
  // 0 or the errno of close(2).
  int close() {
    const int rc = ::close(fd_);
    fd_ = -1;
    return rc == 0 ? 0 : errno;
  }
  void release() { released_ = true; }

 private:
  fs::path path_;
  int fd_ = -1;
  bool released_ = false;
};

// 0 or an errno; continues after short writes and EINTR.
int write_all(int fd, std::span<const std::byte> bytes, Fault fault) {
  size_t done = 0;
  while (done < bytes.size()) {
    size_t chunk = bytes.size() - done;
    if (fault == Fault::short_write) chunk = std::min<size_t>(chunk, 7);
    if (fault == Fault::full_disk && done >= bytes.size() / 2) return ENOSPC;
    if (fault == Fault::full_disk) chunk = std::min(chunk, bytes.size() / 2 - done + 1);
    const ssize_t n = ::write(fd, bytes.data() + done, chunk);
    if (n < 0) {
      if (errno == EINTR) continue;
      return errno;
    }
    done += static_cast<size_t>(n);
  }
  return 0;
}

// 0 or an errno.
int sync_fd(int fd, Fault fault) {
  if (fault == Fault::fsync) return EIO;
  return ::fsync(fd) == 0 ? 0 : errno;
}

// A folder's entry (a rename) is durable once the folder is fsync'd; best effort.
void sync_folder(const fs::path& folder) {
  const int fd = ::open(folder.empty() ? "." : folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;
  ::fsync(fd);
  ::close(fd);
}

}  // namespace

void write_file_atomically(const fs::path& path, std::span<const std::byte> bytes) {
  const Fault fault = injected_fault();
  TemporaryFile tmp(path);
  if (const int e = write_all(tmp.fd(), bytes, fault)) fail(path, reason(e));
  if (const int e = sync_fd(tmp.fd(), fault)) fail(path, "fsync: " + reason(e));
  if (const int e = tmp.close()) fail(path, "close: " + reason(e));
  rename_file(tmp.path(), path);
  tmp.release();
  sync_folder(path.parent_path());
}

void write_file_atomically(const fs::path& path, std::string_view bytes) {
  write_file_atomically(path, std::as_bytes(std::span(bytes.data(), bytes.size())));
}

void sync_file(const fs::path& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) fail(path, reason(errno));
  const int e = sync_fd(fd, injected_fault());
  ::close(fd);
  if (e) fail(path, "fsync: " + reason(e));
}

void rename_file(const fs::path& from, const fs::path& to) {
  const int e = injected_fault() == Fault::rename ? EXDEV
                : ::rename(from.c_str(), to.c_str()) == 0 ? 0
                                                           : errno;
  if (e) fail(to, "rename from '" + from.string() + "': " + reason(e));
}

}  // namespace specula::cli

// Errors as values: every specula call that can fail on user data returns a Result<T> (or a
// Status, for calls with nothing else to return). No exception crosses the public API.
//
// The message names the file or argument and the problem, in one line, e.g.
//   "duck.gltf: accessor 3 reads bytes 0..4096 of buffer view 1, which has 2048"
//   "width 0 is outside 1..16384"
// It is meant for a person (a log, a dialog); code branches on ok() only.
#pragma once

#include <optional>
#include <string>
#include <utility>

namespace specula {

// What went wrong, for a person to read.
struct Error {
  std::string message;
};

// A value or an Error. Cheap to move; value() on an error (or error() on a value) is a
// programming mistake, checked by assert in debug builds.
template <class T>
class [[nodiscard]] Result {
 public:
  Result(T value) : value_(std::move(value)) {}       // NOLINT: implicit, so `return value;` works
  Result(Error error) : error_(std::move(error)) {}   // NOLINT: implicit, so `return Error{...};`

  bool ok() const { return value_.has_value(); }
  explicit operator bool() const { return ok(); }

  T& value() & { return *value_; }
  const T& value() const& { return *value_; }
  T&& value() && { return std::move(*value_); }
  T* operator->() { return &*value_; }
  const T* operator->() const { return &*value_; }
  T& operator*() & { return *value_; }
  const T& operator*() const& { return *value_; }

  // The message; empty when ok().
  const std::string& error() const { return error_.message; }

 private:
  std::optional<T> value_;
  Error error_;
};

// Success, or an Error.
class [[nodiscard]] Status {
 public:
  Status() = default;                                  // success
  Status(Error error) : error_(std::move(error)), ok_(false) {}  // NOLINT: implicit

  bool ok() const { return ok_; }
  explicit operator bool() const { return ok_; }
  const std::string& error() const { return error_.message; }

 private:
  Error error_;
  bool ok_ = true;
};

}  // namespace specula

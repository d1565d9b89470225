// A one-line progress bar on stderr for long measurements (`cosn report`, `profile`). Drawn only
// when stderr is a terminal; otherwise silent, so logs and tests stay clean.
#pragma once

#include <cstddef>
#include <string>

namespace specula::cli {

class ProgressBar {
 public:
  ProgressBar(std::string label, size_t total);
  void step(size_t count = 1);  // advances and redraws
  void finish();                // clears the line
  ~ProgressBar() { finish(); }

 private:
  void draw() const;
  std::string label_;
  size_t total_, done_ = 0;
  bool active_;
};

}  // namespace specula::cli

#include "apps/progress_bar.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>

namespace specula::cli {

ProgressMode progress_mode(bool quiet) {
  if (quiet) return ProgressMode::quiet;
  return ::isatty(2) == 1 ? ProgressMode::terminal : ProgressMode::lines;
}

ProgressBar::ProgressBar(std::string label, size_t total, ProgressMode mode)
    : label_(std::move(label)), total_(std::max<size_t>(total, 1)), mode_(mode) {
  draw();
}

void ProgressBar::begin(const std::string& what) {
  what_ = what;
  if (mode_ == ProgressMode::lines) {
    std::fprintf(stderr, "%s: %s (%zu/%zu steps done)\n", label_.c_str(), what.c_str(), done_, total_);
    std::fflush(stderr);
  }
  draw();
}

void ProgressBar::step(size_t count) {
  done_ = std::min(total_, done_ + count);
  draw();
}

void ProgressBar::finish() {
  if (mode_ != ProgressMode::terminal) return;
  std::fprintf(stderr, "\r\033[K");
  std::fflush(stderr);
  mode_ = ProgressMode::quiet;
}

void ProgressBar::draw() const {
  if (mode_ != ProgressMode::terminal) return;
  constexpr int kWidth = 30;
  const int filled = static_cast<int>(kWidth * done_ / total_);
  std::fprintf(stderr, "\r\033[K%s [%.*s%*s] %zu/%zu %s", label_.c_str(), filled,
               "##############################", kWidth - filled, "", done_, total_, what_.c_str());
  std::fflush(stderr);
}

}  // namespace specula::cli

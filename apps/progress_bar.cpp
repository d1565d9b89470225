#include "apps/progress_bar.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>

namespace specula::cli {

ProgressBar::ProgressBar(std::string label, size_t total)
    : label_(std::move(label)), total_(std::max<size_t>(total, 1)), active_(::isatty(2) == 1) {
  draw();
}

void ProgressBar::step(size_t count) {
  done_ = std::min(total_, done_ + count);
  draw();
}

void ProgressBar::finish() {
  if (!active_) return;
  std::fprintf(stderr, "\r\033[K");
  std::fflush(stderr);
  active_ = false;
}

void ProgressBar::draw() const {
  if (!active_) return;
  constexpr int kWidth = 30;
  const int filled = static_cast<int>(kWidth * done_ / total_);
  std::fprintf(stderr, "\r%s [%.*s%*s] %zu/%zu", label_.c_str(), filled,
               "##############################", kWidth - filled, "", done_, total_);
  std::fflush(stderr);
}

}  // namespace specula::cli

// Progress of a long measurement (`cosn bench`, `cosn report`, `profile`) on stderr. On a
// terminal, one line redrawn with carriage returns; elsewhere (a log file, CI, a pipe) one plain
// line per major step, so a log reads line by line; with `--quiet`, nothing.
#pragma once

#include <cstddef>
#include <string>

namespace specula::cli {

enum class ProgressMode { terminal, lines, quiet };

// quiet when `quiet`; otherwise terminal when stderr is a terminal (isatty), else lines.
ProgressMode progress_mode(bool quiet);

class ProgressBar {
 public:
  // `label` names the command ("cosn report"); `total` counts the steps of the whole run.
  ProgressBar(std::string label, size_t total, ProgressMode mode);
  // Starts a major step (e.g. "bench, 16 exponents"): lines mode writes "LABEL: WHAT (DONE/TOTAL
  // steps done)"; terminal mode shows WHAT after the bar.
  void begin(const std::string& what);
  void step(size_t count = 1);  // advances; terminal mode redraws
  void finish();                // terminal mode clears its line; idempotent
  ~ProgressBar() { finish(); }
  ProgressBar(const ProgressBar&) = delete;
  ProgressBar& operator=(const ProgressBar&) = delete;

 private:
  void draw() const;
  std::string label_, what_;
  size_t total_, done_ = 0;
  ProgressMode mode_;
};

}  // namespace specula::cli

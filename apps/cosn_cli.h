// Shared pieces of `specula cosn accuracy|bench|stability`: option parsing and validation,
// atomic output files. Errors are specula::cli::Failure (exit 2).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "apps/progress_bar.h"
#include "shading/cosn/cosn.h"

namespace specula::cli::cosn_cli {

// "0.5,1,2" -> {0.5, 1, 2}; rejects an empty list, non-numbers, NaN, inf, negative values and
// values above 10000, naming the offending item.
std::vector<double> parse_exponents(const std::string& list);

// "exact,schlick" or "all" -> methods; rejects unknown names (listing the known ones).
std::vector<const cosn::Method*> parse_methods(const std::string& list);

// The default exponents of the accuracy and bench tables.
std::vector<double> default_exponents();

// Writes `content` to `path` through a temporary file in the same folder and a rename, so no
// partial file is ever left; Failure naming the path on any error.
void write_file_atomically(const std::filesystem::path& path, const std::string& content);

// Creates `dir` if needed and checks it is a writable folder.
void require_writable_dir(const std::filesystem::path& dir);

// printf-style formatting into a std::string.
std::string format(const char* fmt, ...) __attribute__((format(printf, 1, 2)));

void run_accuracy(const std::vector<const cosn::Method*>& methods, const std::vector<double>& ns,
                  const std::string& csv);
// The (x, n) grid errors of every method: the grid as CSV into `csv` (when not empty) and, when
// `out_dir` is not empty, one heatmap per method drawn from that CSV by bench/plot_stability.py
// (cosn-stability-METHOD.png; Failure before any work when no Python with matplotlib is found).
void run_stability(const std::vector<const cosn::Method*>& methods, const std::string& csv,
                   const std::string& out_dir);
// `progress`: how the count of finished measurements is shown on stderr (progress_bar.h).
void run_bench(const std::vector<const cosn::Method*>& methods, const std::vector<double>& ns,
               double min_time, const std::string& csv, ProgressMode progress);

}  // namespace specula::cli::cosn_cli

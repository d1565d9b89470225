// `specula cosn stability`: where each method breaks down. The error |eval - x^n| over an
// (x, n) grid: 256 n log-spaced over [0.25, 10000]; 256 x, the upper half dense near 1
// (1 - x log-spaced from 2^-24 to 1/2) and the lower half dense near 0 (x log-spaced from 2^-30
// to 1/2). CSV (method, n, x, error), one heatmap per method (cosn-stability-METHOD.png, drawn
// from that CSV by bench/plot_stability.py), and the special-input table.
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "apps/command.h"
#include "apps/cosn_cli.h"
#include "apps/python_script.h"

namespace specula::cli::cosn_cli {

namespace {
constexpr int kGrid = 256;

std::vector<float> stability_xs() {
  std::vector<float> xs(kGrid);
  for (int r = 0; r < kGrid / 2; ++r) {  // top half: 1 - x from 2^-24 to 1/2
    const double s = -24.0 + 23.0 * r / (kGrid / 2 - 1);
    xs[r] = static_cast<float>(1.0 - std::exp2(s));
  }
  for (int r = 0; r < kGrid / 2; ++r) {  // bottom half: x from 1/2 down to 2^-30
    const double s = -1.0 - 29.0 * r / (kGrid / 2 - 1);
    xs[kGrid / 2 + r] = static_cast<float>(std::exp2(s));
  }
  return xs;
}

std::vector<double> stability_ns() {
  std::vector<double> ns(kGrid);
  for (int c = 0; c < kGrid; ++c)
    ns[c] = 0.25 * std::pow(10000.0 / 0.25, static_cast<double>(c) / (kGrid - 1));
  return ns;
}

// Removes a temporary file when it goes out of scope, also on an exception.
struct RemovedAtExit {
  std::filesystem::path path;
  ~RemovedAtExit() {
    std::error_code ec;
    std::filesystem::remove(path, ec);
  }
};

void print_special_inputs(const std::vector<const cosn::Method*>& methods) {
  const float inf = std::numeric_limits<float>::infinity();
  struct Special {
    const char* label;
    float x;
  };
  const Special specials[] = {{"-1", -1.0f}, {"-0", -0.0f}, {"+0", 0.0f}, {"2^-140", 0x1p-140f},
                              {"NaN", std::nanf("")}, {"+inf", inf}, {"-inf", -inf}, {"1.5", 1.5f},
                              {"0.5", 0.5f}};
  const double exponents[] = {0.0, 0.5, 8.0, 10000.0};
  std::printf("\nSpecial inputs (IEEE mode): eval(prepare(n), x); contract: 0 for x <= 0 or NaN, 1 "
              "for x >= 1, finite in [0,1]\n%-18s %7s", "method", "n");
  for (const auto& s : specials) std::printf(" %11s", s.label);
  std::printf("\n");
  for (const cosn::Method* m : methods) {
    for (double n : exponents) {
      const cosn::Prepared p = cosn::prepare(*m, n);
      std::printf("%-18s %7g", std::string(m->name).c_str(), n);
      for (const auto& s : specials) std::printf(" %11.4g", cosn::eval(p, F8(s.x))[0]);
      std::printf("\n");
    }
  }
}
}  // namespace

void run_stability(const std::vector<const cosn::Method*>& methods, const std::string& csv,
                   const std::string& out_dir) {
  std::optional<PythonScript> plot;
  if (!out_dir.empty()) plot = find_python_script("plot_stability.py");  // fails before any work
  ScopedFlushDenormals ieee(false);
  const bool keep_table = !csv.empty() || !out_dir.empty();
  const auto xs = stability_xs();
  const auto ns = stability_ns();
  std::string table = "method,n,x,abs_error\n";
  std::printf("cos^n stability: %d x %d grid (n log-spaced 0.25..10000; x dense near 1 and near 0)\n",
              kGrid, kGrid);
  std::printf("%-18s %12s %12s %12s %s\n", "method", "max_error", "cells>1/255", "first_n_ok", "");
  for (const cosn::Method* m : methods) {
    double worst = 0.0;
    int bad = 0;
    // first_n_ok: smallest n above which every column stays within 1/255
    int last_bad_col = -1;
    for (int c = 0; c < kGrid; ++c) {
      const cosn::Prepared p = cosn::prepare(*m, ns[c]);
      for (int r = 0; r < kGrid; r += 8) {
        const F8 y = cosn::eval(p, F8::loadu(&xs[r]));
        for (int l = 0; l < 8; ++l) {
          const double e = std::abs(static_cast<double>(y[l]) - cosn::reference(xs[r + l], ns[c]));
          worst = std::max(worst, e);
          if (e > 1.0 / 255.0) ++bad, last_bad_col = c;
          if (keep_table)
            table += format("%s,%.6g,%.9g,%.3e\n", std::string(m->name).c_str(), ns[c], xs[r + l], e);
        }
      }
    }
    const std::string first_ok =
        last_bad_col < 0 ? "all" : last_bad_col + 1 < kGrid ? format("%.4g", ns[last_bad_col + 1]) : "none";
    std::printf("%-18s %12.3e %12d %12s\n", std::string(m->name).c_str(), worst, bad, first_ok.c_str());
  }
  print_special_inputs(methods);
  if (!csv.empty()) {
    write_file_atomically(csv, table);
    std::printf("wrote %s\n", csv.c_str());
  }
  if (plot) {
    std::fflush(stdout);
    if (!csv.empty()) {
      plot->run({csv, out_dir});
    } else {
      const RemovedAtExit grid{std::filesystem::path(out_dir) /
                               format(".cosn-stability-grid-%d.csv", ::getpid())};
      write_file_atomically(grid.path, table);
      plot->run({grid.path.string(), out_dir});
    }
    std::printf("wrote %zu heatmaps to %s\n", methods.size(), out_dir.c_str());
  }
}

}  // namespace specula::cli::cosn_cli

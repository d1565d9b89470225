// `specula cosn stability`: where each method breaks down. The error |eval - x^n| over an
// (x, n) grid: 256 n log-spaced over [0.25, 10000]; 256 x, the upper half dense near 1
// (1 - x log-spaced from 2^-24 to 1/2) and the lower half dense near 0 (x log-spaced from 2^-30
// to 1/2). CSV (method, n, x, error), one heatmap PNG per method, and the special-input table.
//
// Heatmap (cosn-stability-METHOD.png, 512 x 512, 2 x 2 pixels per cell): n grows to the right;
// x = 1 at the top, 1/2 in the middle, 0 at the bottom. Cells with error <= 1/255 are shades of
// blue (darker = smaller, log scale 1e-8 .. 1/255); cells above 1/255 are red to yellow
// (log scale 1/255 .. 1).
#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include "apps/command.h"
#include "apps/cosn_cli.h"

namespace specula::cli::cosn_cli {

namespace {
constexpr int kGrid = 256, kScale = 2;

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

void colour(double err, unsigned char rgb[3]) {
  const double limit = 1.0 / 255.0;
  if (err <= limit) {
    const double t = std::clamp((std::log10(std::max(err, 1e-8)) + 8.0) / (8.0 + std::log10(limit)), 0.0, 1.0);
    rgb[0] = static_cast<unsigned char>(10 + 40 * t);
    rgb[1] = static_cast<unsigned char>(20 + 120 * t);
    rgb[2] = static_cast<unsigned char>(60 + 195 * t);
  } else {
    const double t = std::clamp(std::log10(err / limit) / -std::log10(limit), 0.0, 1.0);
    rgb[0] = 230;
    rgb[1] = static_cast<unsigned char>(30 + 200 * t);
    rgb[2] = 20;
  }
}

void write_png_atomically(const std::filesystem::path& path, const std::vector<unsigned char>& pixels,
                          int width, int height) {
  std::filesystem::path tmp = path;
  tmp += ".tmp.png";
  auto out = OIIO::ImageOutput::create(tmp.string());
  if (!out) throw Failure("cannot write '" + path.string() + "': no PNG writer");
  OIIO::ImageSpec spec(width, height, 3, OIIO::TypeDesc::UINT8);
  if (!out->open(tmp.string(), spec) || !out->write_image(OIIO::TypeDesc::UINT8, pixels.data()) ||
      !out->close()) {
    std::error_code ec;
    std::filesystem::remove(tmp, ec);
    throw Failure("cannot write '" + path.string() + "': " + out->geterror());
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) throw Failure("cannot write '" + path.string() + "': " + ec.message());
}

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
  ScopedFlushDenormals ieee(false);
  const auto xs = stability_xs();
  const auto ns = stability_ns();
  std::string table = "method,n,x,abs_error\n";
  std::printf("cos^n stability: %d x %d grid (n log-spaced 0.25..10000; x dense near 1 and near 0)\n",
              kGrid, kGrid);
  std::printf("%-18s %12s %12s %12s %s\n", "method", "max_error", "cells>1/255", "first_n_ok", "");
  for (const cosn::Method* m : methods) {
    std::vector<unsigned char> pixels(kGrid * kScale * kGrid * kScale * 3);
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
          if (!csv.empty())
            table += format("%s,%.6g,%.9g,%.3e\n", std::string(m->name).c_str(), ns[c], xs[r + l], e);
          unsigned char rgb[3];
          colour(e, rgb);
          for (int dy = 0; dy < kScale; ++dy)
            for (int dx = 0; dx < kScale; ++dx) {
              unsigned char* px = &pixels[(((r + l) * kScale + dy) * kGrid * kScale + c * kScale + dx) * 3];
              px[0] = rgb[0], px[1] = rgb[1], px[2] = rgb[2];
            }
        }
      }
    }
    const std::string first_ok =
        last_bad_col < 0 ? "all" : last_bad_col + 1 < kGrid ? format("%.4g", ns[last_bad_col + 1]) : "none";
    std::printf("%-18s %12.3e %12d %12s\n", std::string(m->name).c_str(), worst, bad, first_ok.c_str());
    if (!out_dir.empty()) {
      const auto path = std::filesystem::path(out_dir) / ("cosn-stability-" + std::string(m->name) + ".png");
      write_png_atomically(path, pixels, kGrid * kScale, kGrid * kScale);
    }
  }
  print_special_inputs(methods);
  if (!csv.empty()) {
    write_file_atomically(csv, table);
    std::printf("wrote %s\n", csv.c_str());
  }
  if (!out_dir.empty()) std::printf("wrote %zu heatmaps to %s\n", methods.size(), out_dir.c_str());
}

}  // namespace specula::cli::cosn_cli

// `specula profile [SCENE] --n LIST --methods LIST --out DIR`: the cost of n in whole frames.
//
// For each exponent n (applied to every material, as --shininess would) and each cos^n method
// (plus `auto`, which picks per material), renders the frame `--repeat` times after one warm-up
// frame and reports the median frame time with its spread (min, max), the share of the shading
// stage in it, and the image error against the exact-pow render of the same frame: the max 8-bit
// difference, the PSNR over RGB and the count of pixels that differ. Writes into DIR:
//   profile.csv             one row per (method, n)
//   frame_time_vs_n.png     frame time against n, one line per method
//   frame_time_vs_error.png frame time against the max 8-bit difference, one point per (method, n)
//                           marked by n, joined per method in order of n
//   worst_error.png         |method - exact| per pixel (max over R, G, B, in 8-bit levels) for the
//                           (method, n) with the largest error, with its colour scale
// The charts are drawn by bench/plot_profile.py.
//   specula-files.txt       what this run wrote (staging_folder.h: a rerun removes stale files)
// Nothing is half-written: files are made in a staging folder inside DIR and moved in at the end.
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "apps/command.h"
#include "apps/cosn_cli.h"
#include "apps/image_output.h"
#include "apps/interruption.h"
#include "apps/progress_bar.h"
#include "apps/python_script.h"
#include "apps/scene_argument.h"
#include "apps/staging_folder.h"
#include "renderer/rgba8_image.h"

namespace specula::cli {
namespace {

struct ProfileArgs {
  std::string scene = "default";
  int scene_index = -1;
  std::string n_list = "1,8,32,128,512,1000";
  std::string methods = "all";
  std::string out;
  int width = 1280, height = 720;
  int repeat = 5;
  int threads = 1;
  std::string model;  // "" = the materials'
  double gain = 0.0;  // 0: 255 / max difference
  bool quiet = false;  // no progress on stderr
};

// One (method, n) measurement.
struct Row {
  std::string method;
  double n = 0;
  double median_ms = 0, min_ms = 0, max_ms = 0;
  double shade_share = 0;  // shading stage / whole frame, median frame
  int max_diff = 0;        // max |method - exact| over RGB, 8-bit levels
  double psnr = 0;         // dB over RGB; +inf when identical
  uint64_t differing_pixels = 0;
  double bound_levels = 0;  // worst certified bound over materials, in 8-bit levels
  std::string chosen;       // for auto: the methods chosen, "a/b/..."
};

struct ImageError {
  int max_diff = 0;
  double psnr = INFINITY;
  uint64_t differing_pixels = 0;
};

ImageError compare(const std::vector<uint8_t>& a, const std::vector<uint8_t>& b) {
  ImageError e;
  double squared = 0;
  for (size_t p = 0; p < a.size(); p += 4) {
    bool differs = false;
    for (int c = 0; c < 3; ++c) {
      const int d = std::abs(int(a[p + c]) - int(b[p + c]));
      e.max_diff = std::max(e.max_diff, d);
      squared += double(d) * d;
      differs |= d != 0;
    }
    e.differing_pixels += differs;
  }
  const double mse = squared / (a.size() / 4 * 3.0);
  if (mse > 0) e.psnr = 10.0 * std::log10(255.0 * 255.0 / mse);
  return e;
}

// The methods to profile besides the exact baseline: the list (or all), with `auto` last.
std::vector<std::string> profiled_methods(const std::string& list) {
  std::string named;  // the list without "auto", which parse_methods does not know
  size_t start = 0;
  while (start <= list.size()) {
    const size_t comma = std::min(list.find(',', start), list.size());
    const std::string item = list.substr(start, comma - start);
    if (item != "auto") named += (named.empty() ? "" : ",") + item;
    start = comma + 1;
  }
  std::vector<std::string> methods;
  if (!named.empty())
    for (const cosn::Method* m : cosn_cli::parse_methods(named))
      if (m->name != "exact") methods.emplace_back(m->name);
  methods.push_back("auto");
  return methods;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const size_t m = v.size() / 2;
  return v.size() % 2 ? v[m] : 0.5 * (v[m - 1] + v[m]);
}

struct Timed {
  Rgba8Image image;
  std::vector<double> wall_ms, shade_share;
};

Timed render_timed(const Scene& scene, const FrameOptions& options, int repeat) {
  Timed t;
  t.image = render_rgba8(scene, options);  // warm-up; its image is the one compared
  for (int i = 0; i < repeat; ++i) {
    const Rgba8Image frame = render_rgba8(scene, options);
    t.wall_ms.push_back(frame.result.wall_seconds * 1e3);
    t.shade_share.push_back(frame.result.stats.shade_seconds / frame.result.wall_seconds);
  }
  return t;
}

std::string csv_of(const std::vector<Row>& rows) {
  std::string s =
      "method,n,median_ms,min_ms,max_ms,shade_share,max_diff_levels,psnr_db,differing_pixels,"
      "bound_levels,chosen\n";
  for (const Row& r : rows)
    s += cosn_cli::format("%s,%g,%.4f,%.4f,%.4f,%.4f,%d,%.3f,%llu,%.4g,%s\n", r.method.c_str(), r.n,
                          r.median_ms, r.min_ms, r.max_ms, r.shade_share, r.max_diff, r.psnr,
                          static_cast<unsigned long long>(r.differing_pixels), r.bound_levels,
                          r.chosen.c_str());
  return s;
}

void run_profile(const ProfileArgs& a) {
  if (a.out.empty()) throw Failure("no output folder: give --out DIR");
  if (a.repeat < 1 || a.repeat > 1000) throw Failure("--repeat " + std::to_string(a.repeat) + ": use 1..1000");
  if (a.gain < 0 || !std::isfinite(a.gain)) throw Failure("--gain must be >= 0 (0: automatic)");
  const std::vector<double> ns = cosn_cli::parse_exponents(a.n_list);
  const std::vector<std::string> methods = profiled_methods(a.methods);
  const Scene scene = load_scene_argument(a.scene, a.scene_index);

  FrameOptions base;
  base.width = a.width;
  base.height = a.height;
  base.threads = a.threads;
  base.overrides.has_shininess = true;
  if (!a.model.empty()) {
    base.overrides.has_model = true;
    if (a.model == "phong") base.overrides.model = ShadingModel::phong;
    else if (a.model == "blinn") base.overrides.model = ShadingModel::blinn;
    else throw Failure("--model '" + a.model + "': use phong or blinn");
  }
  try {
    validate_frame_options(scene, base);
  } catch (const std::invalid_argument& e) {
    throw Failure(e.what());
  }
  const PythonScript plot = find_python_script("plot_profile.py");  // fails before any work
  cosn_cli::require_writable_dir(a.out);
  const std::filesystem::path out(a.out);
  const InterruptionScope interruption;  // Ctrl-C: stop between steps, write nothing
  StagingFolder staging(out);

  std::vector<Row> rows;
  ProgressBar progress("profile", ns.size() * (methods.size() + 1), progress_mode(a.quiet));
  std::vector<uint8_t> worst_a, worst_b;
  Row worst;
  worst.max_diff = -1;
  for (size_t i = 0; i < ns.size(); ++i) {
    const double n = ns[i];
    progress.begin(cosn_cli::format("n = %g (%zu of %zu)", n, i + 1, ns.size()));
    FrameOptions options = base;
    options.overrides.shininess = static_cast<float>(n);
    options.cosn = "exact";
    const Timed exact = render_timed(scene, options, a.repeat);
    progress.step();
    InterruptionScope::check();
    auto row_of = [&](const std::string& method, const Timed& t) {
      Row r;
      r.method = method;
      r.n = n;
      r.median_ms = median(t.wall_ms);
      r.min_ms = *std::min_element(t.wall_ms.begin(), t.wall_ms.end());
      r.max_ms = *std::max_element(t.wall_ms.begin(), t.wall_ms.end());
      r.shade_share = median(t.shade_share);
      const ImageError e = compare(t.image.pixels, exact.image.pixels);
      r.max_diff = e.max_diff;
      r.psnr = e.psnr;
      r.differing_pixels = e.differing_pixels;
      for (const MaterialChoice& c : t.image.result.materials) {
        r.bound_levels = std::max(r.bound_levels, c.bound_levels);
        if (method == "auto" && r.chosen.find(c.method) == std::string::npos)
          r.chosen += (r.chosen.empty() ? "" : "/") + c.method;
      }
      return r;
    };
    rows.push_back(row_of("exact", exact));
    for (const std::string& method : methods) {
      options.cosn = method;
      const Timed t = render_timed(scene, options, a.repeat);
      rows.push_back(row_of(method, t));
      const Row& r = rows.back();
      if (r.max_diff > worst.max_diff ||
          (r.max_diff == worst.max_diff && r.differing_pixels > worst.differing_pixels)) {
        worst = r;
        worst_a = t.image.pixels;
        worst_b = exact.image.pixels;
      }
      progress.step();
      InterruptionScope::check();
    }
  }

  // The worst case's difference in 8-bit levels, max over R, G, B, as a grey image for the
  // script (not kept); the colour scale of its chart spans 0 .. 255 / gain levels.
  const double gain = a.gain > 0 ? a.gain : (worst.max_diff > 0 ? 255.0 / worst.max_diff : 1.0);
  std::vector<uint8_t> difference(worst_a.size());
  for (size_t p = 0; p < worst_a.size(); p += 4) {
    int d = 0;
    for (int c = 0; c < 3; ++c) d = std::max(d, std::abs(int(worst_a[p + c]) - int(worst_b[p + c])));
    difference[p] = difference[p + 1] = difference[p + 2] = static_cast<uint8_t>(d);
    difference[p + 3] = 255;
  }
  const std::filesystem::path csv = staging.path() / "profile.csv";
  const std::filesystem::path levels = staging.path() / ".worst-difference.png";
  cosn_cli::write_file_atomically(csv, csv_of(rows));
  write_png_srgb8(levels, a.width, a.height, difference.data());
  progress.begin("charts");
  plot.run({csv.string(), staging.path().string(), "--worst", levels.string(), worst.method,
            cosn_cli::format("%g", worst.n), cosn_cli::format("%.6g", 255.0 / gain)});
  std::filesystem::remove(levels);
  progress.finish();
  staging.commit();

  std::printf("%-18s %7s %10s %18s %7s %8s %9s %10s\n", "method", "n", "median_ms", "spread_ms",
              "shade%", "maxdiff", "psnr_db", "diff_px");
  for (const Row& r : rows)
    std::printf("%-18s %7g %10.3f %8.3f..%-8.3f %6.1f%% %8d %9.2f %10llu%s%s\n", r.method.c_str(),
                r.n, r.median_ms, r.min_ms, r.max_ms, 100.0 * r.shade_share, r.max_diff, r.psnr,
                static_cast<unsigned long long>(r.differing_pixels), r.chosen.empty() ? "" : "  ",
                r.chosen.c_str());
  std::printf("worst case: %s at n = %g (max difference %d levels), error image scale 0..%.3g levels\n",
              worst.method.c_str(), worst.n, worst.max_diff, 255.0 / gain);
  std::error_code ec;
  std::printf("wrote %s\n", std::filesystem::absolute(out, ec).c_str());
}

void setup_profile(CLI::App& app) {
  auto args = std::make_shared<ProfileArgs>();
  CLI::App* cmd = app.add_subcommand(
      "profile", "The cost of n in whole frames: frame time and image error per cos^n method and n");
  cmd->footer(
      "Every material is shaded with exponent n (as --shininess n). Errors are against the "
      "exact-pow render of the same frame. Writes profile.csv, frame_time_vs_n.png, "
      "frame_time_vs_error.png and worst_error.png into DIR.");
  cmd->add_option("scene", args->scene, "default | large | sphere:N[:LIGHTS] | FILE.gltf/.glb")
      ->capture_default_str();
  cmd->add_option("--scene", args->scene_index, "scene index in a glTF file, from 0 (default: its own)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--n", args->n_list, "exponents, comma separated")->capture_default_str();
  cmd->add_option("--methods", args->methods, "cos^n methods, comma separated, or all (auto is always added)")
      ->capture_default_str();
  cmd->add_option("--out", args->out, "output folder")->required();
  cmd->add_option("--width", args->width, "image width in pixels")->capture_default_str();
  cmd->add_option("--height", args->height, "image height in pixels")->capture_default_str();
  cmd->add_option("--repeat", args->repeat, "timed frames per (method, n), after one warm-up")
      ->capture_default_str();
  cmd->add_option("--threads", args->threads, "render threads")->capture_default_str();
  cmd->add_option("--model", args->model, "phong | blinn: override every material's model");
  cmd->add_option("--gain", args->gain,
                  "error image colour scale: its top is 255 / GAIN levels (0: the max difference)")
      ->capture_default_str();
  cmd->add_flag("--quiet", args->quiet,
                "no progress on stderr (by default: a redrawn bar on a terminal, else one line per n)");
  cmd->callback([args] { run_profile(*args); });
}

const CommandRegistration registration(30, setup_profile);

}  // namespace
}  // namespace specula::cli

// `specula cosn accuracy|bench|stability`: the cos^n method library measured against exact pow.
// This file registers the subcommands and holds their shared option handling.
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <sstream>

#include "apps/atomic_file.h"
#include "apps/command.h"
#include "apps/cosn_cli.h"
#include "apps/output_path.h"

namespace specula::cli::cosn_cli {

namespace {
std::vector<std::string> split(const std::string& list) {
  std::vector<std::string> items;
  std::stringstream ss(list);
  std::string item;
  while (std::getline(ss, item, ',')) {
    const auto b = item.find_first_not_of(" \t"), e = item.find_last_not_of(" \t");
    items.push_back(b == std::string::npos ? "" : item.substr(b, e - b + 1));
  }
  return items;
}
}  // namespace

std::string format(const char* fmt, ...) {
  va_list args;
  va_start(args, fmt);
  char buffer[512];
  std::vsnprintf(buffer, sizeof buffer, fmt, args);
  va_end(args);
  return buffer;
}

std::vector<double> default_exponents() { return {0.5, 1, 2, 5, 8, 16, 32, 64, 128, 256, 512, 1000}; }

std::vector<double> parse_exponents(const std::string& list) {
  const auto items = split(list);
  if (items.empty() || (items.size() == 1 && items[0].empty()))
    throw Failure("--n: empty list (give exponents like --n 1,8,32.5)");
  std::vector<double> ns;
  for (const auto& item : items) {
    char* end = nullptr;
    errno = 0;
    const double n = item.empty() ? NAN : std::strtod(item.c_str(), &end);
    if (item.empty() || end != item.c_str() + item.size() || errno == ERANGE)
      throw Failure("--n: '" + item + "' is not a number");
    if (!std::isfinite(n)) throw Failure("--n: '" + item + "' is not finite");
    if (n < 0.0) throw Failure("--n: '" + item + "' is negative (n must be in [0, 10000])");
    if (n > 10000.0) throw Failure("--n: '" + item + "' is above 10000 (n must be in [0, 10000])");
    ns.push_back(n);
  }
  return ns;
}

std::vector<const cosn::Method*> parse_methods(const std::string& list) {
  std::vector<const cosn::Method*> methods;
  if (list == "all") {
    for (const cosn::Method* m : cosn::all_methods()) methods.push_back(m);
    return methods;
  }
  const auto items = split(list);
  if (items.empty()) throw Failure("--methods: empty list");
  for (const auto& item : items) {
    const cosn::Method* m = cosn::find_method(item);
    if (!m) {
      std::string known;
      for (const cosn::Method* k : cosn::all_methods()) known += (known.empty() ? "" : ", ") + std::string(k->name);
      throw Failure("--methods: unknown method '" + item + "' (known: " + known + ", or all)");
    }
    methods.push_back(m);
  }
  return methods;
}

void require_writable_dir(const std::filesystem::path& dir) {
  std::error_code ec;
  if (dir.empty()) throw Failure("--out: empty folder name");
  if (std::filesystem::exists(dir, ec) && !std::filesystem::is_directory(dir, ec))
    throw Failure("--out: '" + dir.string() + "' exists and is not a folder");
  std::filesystem::create_directories(dir, ec);
  if (ec || !std::filesystem::is_directory(dir))
    throw Failure("--out: cannot create folder '" + dir.string() + "': " + ec.message());
  if (::access(dir.c_str(), W_OK) != 0) throw Failure("--out: folder '" + dir.string() + "' is not writable");
}

void write_file_atomically(const std::filesystem::path& path, const std::string& content) {
  check_output_path(path);
  cli::write_file_atomically(path, std::string_view(content));
}

}  // namespace specula::cli::cosn_cli

namespace specula::cli {
namespace {

void setup_cosn(CLI::App& app) {
  CLI::App* cosn = app.add_subcommand("cosn", "The cos^n method library: accuracy, speed, stability");
  cosn->require_subcommand(1);

  struct Options {
    std::string n, methods = "all", csv, out;
    double min_time = 0.05;
    bool quiet = false;
  };
  static Options accuracy, bench, stability;

  CLI::App* acc = cosn->add_subcommand(
      "accuracy", "Max/mean abs error and bound (certified or estimated) of each method per n, against double "
                  "std::pow (2^20+1 uniform x in [0,1] plus every float in [0.99, 1])");
  static CLI::Option* acc_n = nullptr;
  static CLI::Option* bench_n = nullptr;
  acc_n = acc->add_option("--n", accuracy.n, "Comma-separated exponents in [0, 10000] (default 0.5,1,2,5,8,16,32,64,128,256,512,1000)");
  acc->add_option("--methods", accuracy.methods, "Comma-separated method names, or all")->capture_default_str();
  acc->add_option("--csv", accuracy.csv, "Also write the table as CSV to FILE");
  acc->callback([] {
    const auto methods = cosn_cli::parse_methods(accuracy.methods);
    const auto ns = acc_n->count() == 0 ? cosn_cli::default_exponents() : cosn_cli::parse_exponents(accuracy.n);
    if (!accuracy.csv.empty()) check_output_path(accuracy.csv);
    cosn_cli::run_accuracy(methods, ns, accuracy.csv);
  });

  CLI::App* ben = cosn->add_subcommand(
      "bench", "ns per eight lanes of each method and n beside powf, libmvec, SLEEF (Google "
               "Benchmark); lobe and uniform inputs; IEEE and FTZ modes; speed-up columns");
  bench_n = ben->add_option("--n", bench.n, "Comma-separated exponents in [0, 10000] (default as accuracy)");
  ben->add_option("--methods", bench.methods, "Comma-separated method names, or all")->capture_default_str();
  ben->add_option("--min-time", bench.min_time, "Seconds per measurement (Google Benchmark min time)")
      ->capture_default_str()
      ->check(CLI::Range(0.001, 60.0));
  ben->add_option("--csv", bench.csv, "Also write the table as CSV to FILE");
  ben->add_flag("--quiet", bench.quiet, "No progress on stderr (by default: a redrawn bar on a terminal, "
                                        "else one line per n)");
  ben->callback([] {
    const auto methods = cosn_cli::parse_methods(bench.methods);
    const auto ns = bench_n->count() == 0 ? cosn_cli::default_exponents() : cosn_cli::parse_exponents(bench.n);
    if (!bench.csv.empty()) check_output_path(bench.csv);
    cosn_cli::run_bench(methods, ns, bench.min_time, bench.csv, progress_mode(bench.quiet));
  });

  CLI::App* sta = cosn->add_subcommand(
      "stability", "Error over an (x, n) grid (x dense near 1 and near 0, n from 0.25 to 10000) "
                   "as CSV and heatmap charts (matplotlib) outlining error > 1/255, plus the "
                   "special-input table");
  sta->add_option("--methods", stability.methods, "Comma-separated method names, or all")->capture_default_str();
  sta->add_option("--csv", stability.csv, "Write the grid errors as CSV to FILE");
  sta->add_option("--out", stability.out,
                  "Write one heatmap chart per method into DIR (needs Python 3 with matplotlib)");
  sta->callback([] {
    const auto methods = cosn_cli::parse_methods(stability.methods);
    if (!stability.csv.empty()) check_output_path(stability.csv);
    if (!stability.out.empty()) cosn_cli::require_writable_dir(stability.out);
    cosn_cli::run_stability(methods, stability.csv, stability.out);
  });
}

const CommandRegistration kRegisterCosn(20, setup_cosn);

}  // namespace
}  // namespace specula::cli

// `specula cosn report --out DIR`: the cos^n method library in one self-contained folder.
//
// Runs `cosn accuracy`, `cosn bench` and `cosn stability` (their own functions, piece by piece
// so that a progress bar can follow), measures the error of the pow peers (cosn_peers.h) over
// the accuracy inputs, and hands the CSVs to bench/plot_cosn_report.py, which draws the charts
// and writes report.html with a generated text per method. Writes into DIR:
//   report.html             opens offline: no external CSS, JS or fonts; images by relative path
//   accuracy.csv            `cosn accuracy --csv` rows for every method and n
//   bench.csv               `cosn bench --csv` rows (ns per eight lanes, speed-ups vs the peers)
//   pow_peers_accuracy.csv  max abs error of each pow peer per n, against the double reference
//   methods.csv             name, formula and source of each method
//   stability_summary.csv   per method: where on the stability grid the error exceeds 1/255
//   measurements.txt        the tables the measurements print
//   *.png                   the charts and the stability heatmaps (all drawn by the script)
//   specula-files.txt       what this run wrote (staging_folder.h: a rerun removes stale files)
// Nothing is half-written: files are made in a staging folder inside DIR and moved in at the end.
#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "apps/command.h"
#include "apps/cosn_cli.h"
#include "apps/cosn_peers.h"
#include "apps/interruption.h"
#include "apps/progress_bar.h"
#include "apps/python_script.h"
#include "apps/staging_folder.h"
#include "shading/cosn/accuracy_grid.h"

namespace specula::cli {
namespace {

namespace fs = std::filesystem;

struct ReportArgs {
  std::string out;
  // Dense enough for the cost-against-n steps of square-multiply; includes the Pareto n.
  std::string n_list = "0.5,1,2,3,5,8,12,16,32,50,64,100,128,256,512,1000";
  std::string methods = "all";
  double min_time = 0.02;  // seconds per Google Benchmark entry
  bool quiet = false;      // no progress on stderr
};

// While alive, stdout and stderr go to the end of `log` (the tables the measurement functions
// print, and their own progress counter), so the terminal shows only the progress bar.
class OutputToLog {
 public:
  explicit OutputToLog(const fs::path& log) {
    std::fflush(stdout);
    std::fflush(stderr);
    const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
    if (fd < 0) throw Failure("cannot write '" + log.string() + "'");
    saved_out_ = ::dup(1);
    saved_err_ = ::dup(2);
    ::dup2(fd, 1);
    ::dup2(fd, 2);
    ::close(fd);
  }
  ~OutputToLog() {
    std::fflush(stdout);
    std::fflush(stderr);
    ::dup2(saved_out_, 1);
    ::dup2(saved_err_, 2);
    ::close(saved_out_);
    ::close(saved_err_);
  }
  OutputToLog(const OutputToLog&) = delete;
  OutputToLog& operator=(const OutputToLog&) = delete;

 private:
  int saved_out_, saved_err_;
};

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Appends the CSV `piece` to `whole` (its header only when `whole` is still empty) and removes
// the piece.
void append_csv(std::string& whole, const fs::path& piece) {
  std::string text = read_text(piece);
  fs::remove(piece);
  if (!whole.empty()) text.erase(0, std::min(text.size(), text.find('\n') + 1));
  whole += text;
}

std::string csv_field(std::string_view s) {
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

// Max abs error of each pow peer per n against cosn::reference over the accuracy inputs (IEEE
// mode). x = 0 is left out: powf(0, 0) = 1, where the cosn rule says 0 by definition, not error.
std::string pow_peers_accuracy(const std::vector<double>& ns) {
  ScopedFlushDenormals ieee(false);
  std::vector<float> xs = cosn::accuracy_grid();
  xs.erase(std::remove(xs.begin(), xs.end(), 0.0f), xs.end());
  const std::size_t count = xs.size();
  while (xs.size() % 8) xs.push_back(1.0f);  // padding, not counted
  std::string csv = "peer,n,max_abs_error,x_at_max,detail\n";
  std::vector<double> ref(xs.size());
  for (double n : ns) {
    for (std::size_t i = 0; i < xs.size(); ++i) ref[i] = cosn::reference(xs[i], n);
    for (const cosn_cli::PowPeer& peer : cosn_cli::pow_peers()) {
      const F8 nv(static_cast<float>(n));
      double worst = 0.0;
      float at = 1.0f;
      for (std::size_t i = 0; i < xs.size(); i += 8) {
        const F8 y = peer.pow8(F8::loadu(&xs[i]), nv);
        for (std::size_t l = 0; l < 8 && i + l < count; ++l) {
          const double e = std::abs(static_cast<double>(y[l]) - ref[i + l]);
          if (!(e <= worst)) worst = e, at = xs[i + l];  // a NaN result counts as the worst
        }
      }
      csv += cosn_cli::format("%s,%.9g,%.6e,%.9f,%s\n", peer.name, n, worst, at,
                              csv_field(peer.detail).c_str());
    }
  }
  return csv;
}

std::string methods_csv(const std::vector<const cosn::Method*>& methods) {
  std::string csv = "method,formula,source,bound_kind\n";
  for (const cosn::Method* m : methods)
    csv += std::string(m->name) + "," + csv_field(m->formula) + "," + csv_field(m->source) + "," +
           std::string(cosn::to_string(m->bound_kind)) + "\n";
  return csv;
}

// Keeps the first of equal elements, in order.
template <class T>
void drop_repeats(std::vector<T>& v) {
  for (auto it = v.begin(); it != v.end(); ++it) v.erase(std::remove(it + 1, v.end(), *it), v.end());
}

void run_report(const ReportArgs& a, const std::string& command_line) {
  if (a.out.empty()) throw Failure("--out: give the report folder");
  // Each method and n once, in the order given (a repeat would be a second row of the same key).
  auto methods = cosn_cli::parse_methods(a.methods);
  auto ns = cosn_cli::parse_exponents(a.n_list);
  drop_repeats(methods);
  drop_repeats(ns);
  const PythonScript plot = find_python_script("plot_cosn_report.py");  // fails before any work
  cosn_cli::require_writable_dir(a.out);
  const InterruptionScope interruption;  // Ctrl-C: stop between steps, write nothing
  StagingFolder staging{fs::path(a.out)};
  const fs::path dir = staging.path();
  const fs::path log = dir / "measurements.txt";
  const fs::path piece = dir / ".piece.csv";

  ProgressBar progress("cosn report", 2 * ns.size() + methods.size() + 1, progress_mode(a.quiet));
  std::string accuracy, bench, stability;
  progress.begin(cosn_cli::format("accuracy, %zu exponents", ns.size()));
  for (double n : ns) {
    {
      OutputToLog quiet(log);
      cosn_cli::run_accuracy(methods, {n}, piece.string());
    }
    append_csv(accuracy, piece);
    progress.step();
    InterruptionScope::check();
  }
  progress.begin("error of the pow peers");
  const std::string peers = pow_peers_accuracy(ns);
  progress.begin(cosn_cli::format("bench, %zu exponents", ns.size()));
  for (double n : ns) {
    {
      OutputToLog quiet(log);
      cosn_cli::run_bench(methods, {n}, a.min_time, piece.string(), ProgressMode::quiet);
    }
    append_csv(bench, piece);
    progress.step();
    InterruptionScope::check();
  }
  progress.begin(cosn_cli::format("stability grid, %zu methods", methods.size()));
  for (const cosn::Method* m : methods) {
    {
      OutputToLog quiet(log);
      cosn_cli::run_stability({m}, piece.string(), "");
    }
    append_csv(stability, piece);
    progress.step();
    InterruptionScope::check();
  }
  cosn_cli::write_file_atomically(dir / "accuracy.csv", accuracy);
  cosn_cli::write_file_atomically(dir / "bench.csv", bench);
  cosn_cli::write_file_atomically(dir / "pow_peers_accuracy.csv", peers);
  cosn_cli::write_file_atomically(dir / "methods.csv", methods_csv(methods));
  // The full (x, n) grid is 65536 rows per method: the script summarises it and draws the
  // heatmaps from it, and `cosn stability --csv` writes it; the report does not keep it.
  const fs::path grid = dir / ".stability-grid.csv";
  cosn_cli::write_file_atomically(grid, stability);
  progress.begin("charts and report.html");
  plot.run({dir.string(), grid.string(), kLaneIsa, cosn_cli::format("%g", a.min_time), command_line});
  fs::remove(grid);
  progress.step();
  InterruptionScope::check();
  progress.finish();
  staging.commit();

  std::error_code ec;
  std::printf("cos^n report: %zu methods, %zu exponents, min time %g s per benchmark entry\n",
              methods.size(), ns.size(), a.min_time);
  std::printf("wrote %s\n", (fs::absolute(a.out, ec) / "report.html").c_str());
}

void setup_report(CLI::App& app) {
  CLI::App* cosn = app.get_subcommand("cosn");
  auto args = std::make_shared<ReportArgs>();
  CLI::App* cmd = cosn->add_subcommand(
      "report", "accuracy, bench and stability together, as a self-contained HTML report with "
                "charts (Pareto fronts, cost and error against n, stability heatmaps) and CSVs");
  cmd->footer(
      "Pareto charts are drawn for the n of {1, 8, 32, 128, 1000} that are in --n (for every n of "
      "--n when none is). The default run takes about two minutes; --min-time 0.001 with two "
      "methods and two n takes seconds.");
  cmd->add_option("--out", args->out, "report folder (created if needed)")->required();
  cmd->add_option("--n", args->n_list, "exponents, comma separated, in [0, 10000]")->capture_default_str();
  cmd->add_option("--methods", args->methods, "cos^n methods, comma separated, or all")->capture_default_str();
  cmd->add_option("--min-time", args->min_time, "seconds per Google Benchmark entry")
      ->capture_default_str()
      ->check(CLI::Range(0.001, 60.0));
  cmd->add_flag("--quiet", args->quiet,
                "no progress on stderr (by default: a redrawn bar on a terminal, else one line per step)");
  cmd->callback([args] {
    const std::string line = "specula cosn report --out " + args->out + " --n " + args->n_list +
                             " --methods " + args->methods + " --min-time " +
                             cosn_cli::format("%g", args->min_time);
    run_report(*args, line);
  });
}

// After `cosn` (order 20), which it extends.
const CommandRegistration registration(21, setup_report);

}  // namespace
}  // namespace specula::cli

// `specula cosn bench`: ns per eight lanes of each method and n, beside the pow peers
// (cosn_peers.h), all measured by Google Benchmark in the same run; inputs in the highlight lobe
// (x with x^n in [1e-3, 1]) and uniform in [0, 1]; IEEE and FTZ+DAZ modes; speed-up columns
// (peer ns / method ns) and the uniform/lobe ratio in IEEE mode (the subnormal cliff).
// Our methods are timed two ways over the same 1024 inputs: through the span entry
// (cosn::eval over spans, one call for all 1024: what a shader that collects its x values calls;
// the speed-ups use this figure) and one Method::eval call per eight lanes (the "call" column).
// The peers are a loop of eight-lane calls (that is their API).
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "apps/cosn_cli.h"
#include "apps/cosn_peers.h"

namespace specula::cli::cosn_cli {

namespace {
constexpr int kVectors = 128;  // 1024 inputs per iteration: 4 KiB, in L1

struct Inputs {
  std::vector<float> lobe, uniform;
};

Inputs make_inputs(double n) {
  std::mt19937 rng(12345);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  Inputs in;
  for (int i = 0; i < 8 * kVectors; ++i) {
    // x^n = 10^(-3u): x = 10^(-3u/n); n = 0: x in [1/2, 1].
    const double u = u01(rng);
    in.lobe.push_back(static_cast<float>(n > 0.0 ? std::pow(10.0, -3.0 * u / n) : 0.5 + 0.5 * u));
    in.uniform.push_back(static_cast<float>(u01(rng)));
  }
  return in;
}

// Collects the times by benchmark name ("who/n/input/mode"); a major progress step per n.
class Collector : public benchmark::BenchmarkReporter {
 public:
  Collector(int total, ProgressMode mode) : progress_("cosn bench", total, mode) {}
  bool ReportContext(const Context&) override { return true; }
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& r : runs) {
      const std::string& name = r.run_name.function_name;
      ns[name] = r.GetAdjustedCPUTime() / kVectors;
      const size_t a = name.find('/'), b = name.find('/', a + 1);
      const std::string n = name.substr(a + 1, b - a - 1);
      if (n != n_) progress_.begin("n = " + (n_ = n));
      progress_.step();
    }
  }
  void finish_progress() { progress_.finish(); }
  std::map<std::string, double> ns;

 private:
  ProgressBar progress_;
  std::string n_;
};

std::string key(const std::string& who, double n, const char* input, bool ftz) {
  return who + "/" + format("%g", n) + "/" + input + "/" + (ftz ? "ftz" : "ieee");
}
}  // namespace

void run_bench(const std::vector<const cosn::Method*>& methods, const std::vector<double>& ns,
               double min_time, const std::string& csv, ProgressMode progress) {
  const auto& peers = pow_peers();
  static std::vector<Inputs> inputs;  // kept alive for the benchmark lambdas
  inputs.clear();
  for (double n : ns) inputs.push_back(make_inputs(n));
  const char* kInputs[] = {"lobe", "uniform"};
  int total = 0;
  for (std::size_t ni = 0; ni < ns.size(); ++ni) {
    const double n = ns[ni];
    for (const char* input : kInputs) {
      const std::vector<float>& xs = std::string(input) == "lobe" ? inputs[ni].lobe : inputs[ni].uniform;
      for (bool ftz : {false, true}) {
        for (const cosn::Method* m : methods) {
          const cosn::Prepared p = cosn::prepare(*m, n);
          benchmark::RegisterBenchmark(key(std::string(m->name), n, input, ftz).c_str(),
                                       [p, &xs, ftz](benchmark::State& state) {
                                         ScopedFlushDenormals mode(ftz);
                                         alignas(32) float out[8 * kVectors];
                                         for (auto _ : state) {
                                           cosn::eval(p, xs, out);
                                           benchmark::DoNotOptimize(out);
                                           benchmark::ClobberMemory();
                                         }
                                       })
              ->MinTime(min_time);
          benchmark::RegisterBenchmark(key(std::string(m->name) + "@call", n, input, ftz).c_str(),
                                       [p, &xs, ftz](benchmark::State& state) {
                                         ScopedFlushDenormals mode(ftz);
                                         alignas(32) float out[8 * kVectors];
                                         for (auto _ : state) {
                                           for (int i = 0; i < kVectors; ++i)
                                             cosn::eval(p, F8::loadu(&xs[8 * i])).store(&out[8 * i]);
                                           benchmark::DoNotOptimize(out);
                                           benchmark::ClobberMemory();
                                         }
                                       })
              ->MinTime(min_time);
          total += 2;
        }
        for (const PowPeer& peer : peers) {
          const float nf = static_cast<float>(n);
          benchmark::RegisterBenchmark(key(peer.name, n, input, ftz).c_str(),
                                       [peer, nf, &xs, ftz](benchmark::State& state) {
                                         ScopedFlushDenormals mode(ftz);
                                         alignas(32) float out[8 * kVectors];
                                         const F8 nv(nf);
                                         for (auto _ : state) {
                                           for (int i = 0; i < kVectors; ++i)
                                             peer.pow8(F8::loadu(&xs[8 * i]), nv).store(&out[8 * i]);
                                           benchmark::DoNotOptimize(out);
                                           benchmark::ClobberMemory();
                                         }
                                       })
              ->MinTime(min_time);
          ++total;
        }
      }
    }
  }
  int argc = 1;
  char arg0[] = "specula";
  char* argv[] = {arg0, nullptr};
  benchmark::Initialize(&argc, argv);
  Collector collector(total, progress);
  benchmark::RunSpecifiedBenchmarks(&collector);
  collector.finish_progress();
  benchmark::ClearRegisteredBenchmarks();

  std::printf("cos^n bench: ns per eight lanes (Google Benchmark CPU time, min time %.3g s per "
              "entry, one thread, %s lanes); ns/8: method through the span entry (1024 values per call), call: one Method::eval call per eight lanes; xPEER = PEER ns / method span ns\n",
              min_time, kLaneIsa);
  for (const PowPeer& peer : peers) std::printf("  %-10s %s\n", peer.name, peer.detail);
  std::string table = "method,n,input,mode,ns_per_8,ns_per_8_per_call";
  for (const PowPeer& peer : peers) table += std::string(",speedup_vs_") + peer.name;
  table += "\n";
  for (const char* input : kInputs) {
    for (bool ftz : {false, true}) {
      std::printf("\n[%s inputs, %s]\n%-18s %7s %9s %9s", input, ftz ? "FTZ+DAZ" : "IEEE", "method", "n",
                  "ns/8", "call");
      for (const PowPeer& peer : peers) std::printf(" %11s", (std::string("x") + peer.name).c_str());
      std::printf("\n");
      for (double n : ns) {
        for (const PowPeer& peer : peers)
          std::printf("%-18s %7g %9.2f %9s\n", (std::string("(") + peer.name + ")").c_str(), n,
                      collector.ns[key(peer.name, n, input, ftz)], "");
        for (const cosn::Method* m : methods) {
          const double t = collector.ns[key(std::string(m->name), n, input, ftz)];
          const double call = collector.ns[key(std::string(m->name) + "@call", n, input, ftz)];
          std::printf("%-18s %7g %9.2f %9.2f", std::string(m->name).c_str(), n, t, call);
          std::string row = format("%s,%g,%s,%s,%.4f,%.4f", std::string(m->name).c_str(), n, input,
                                   ftz ? "ftz" : "ieee", t, call);
          for (const PowPeer& peer : peers) {
            const double s = collector.ns[key(peer.name, n, input, ftz)] / t;
            std::printf(" %11.1f", s);
            row += format(",%.3f", s);
          }
          std::printf("\n");
          table += row + "\n";
        }
      }
    }
  }
  std::printf("\n[subnormal cliff, IEEE mode, span entry: uniform ns / lobe ns (target <= 1.5)]\n"
              "%-18s %7s %9s %9s %7s\n", "method", "n", "lobe", "uniform", "ratio");
  for (double n : ns)
    for (const cosn::Method* m : methods) {
      const double lobe = collector.ns[key(std::string(m->name), n, "lobe", false)];
      const double uni = collector.ns[key(std::string(m->name), n, "uniform", false)];
      std::printf("%-18s %7g %9.2f %9.2f %7.2f\n", std::string(m->name).c_str(), n, lobe, uni, uni / lobe);
    }
  if (!csv.empty()) {
    write_file_atomically(csv, table);
    std::printf("wrote %s\n", csv.c_str());
  }
}

}  // namespace specula::cli::cosn_cli

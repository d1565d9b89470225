// `specula cosn accuracy`: max and mean abs error, where the max occurs, and the certified
// bound, of each method and n against the double reference (cosn::reference), in IEEE mode,
// over 2^20 + 1 uniform x in [0, 1] plus every float in [0.99, 1).
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "apps/cosn_cli.h"

namespace specula::cli::cosn_cli {

std::vector<float> accuracy_inputs() {
  std::vector<float> xs;
  constexpr int kUniform = 1 << 20;
  for (int i = 0; i <= kUniform; ++i) xs.push_back(static_cast<float>(i) / kUniform);
  for (float x = 0.99f; x < 1.0f; x = std::nextafter(x, 2.0f)) xs.push_back(x);
  return xs;
}

void run_accuracy(const std::vector<const cosn::Method*>& methods, const std::vector<double>& ns,
                  const std::string& csv) {
  ScopedFlushDenormals ieee(false);
  std::vector<float> xs = accuracy_inputs();
  const std::size_t count = xs.size();
  while (xs.size() % 8) xs.push_back(1.0f);  // padding, not counted

  std::printf("cos^n accuracy against double std::pow: %zu points (2^20+1 uniform in [0,1] + every "
              "float in [0.99,1)), IEEE mode, %s lanes\n",
              count, kLaneIsa);
  std::printf("%-18s %9s %11s %11s %12s %11s %s\n", "method", "n", "max_abs", "mean_abs", "x_at_max",
              "bound", "");
  std::string table = "method,n,max_abs_error,mean_abs_error,x_at_max,certified_bound\n";
  std::vector<double> ref(xs.size());
  for (double n : ns) {
    for (std::size_t i = 0; i < xs.size(); ++i) ref[i] = cosn::reference(xs[i], n);
    for (const cosn::Method* m : methods) {
      const cosn::Prepared p = cosn::prepare(*m, n);
      double max_err = -1.0, sum = 0.0;
      float at = 0.0f;
      for (std::size_t i = 0; i < xs.size(); i += 8) {
        const F8 y = cosn::eval(p, F8::loadu(&xs[i]));
        for (int l = 0; l < 8 && i + l < count; ++l) {
          const double e = std::abs(static_cast<double>(y[l]) - ref[i + l]);
          sum += e;
          if (e > max_err) max_err = e, at = xs[i + l];
        }
      }
      const double mean = sum / count;
      std::printf("%-18s %9g %11.3e %11.3e %12.9f %11.3e %s\n", std::string(m->name).c_str(), n,
                  max_err, mean, at, p.bound, max_err > p.bound ? "BOUND EXCEEDED" : "");
      table += format("%s,%.9g,%.6e,%.6e,%.9f,%.6e\n", std::string(m->name).c_str(), n, max_err,
                      mean, at, p.bound);
    }
  }
  if (!csv.empty()) {
    write_file_atomically(csv, table);
    std::printf("wrote %s\n", csv.c_str());
  }
}

}  // namespace specula::cli::cosn_cli

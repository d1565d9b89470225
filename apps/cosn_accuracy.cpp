// `specula cosn accuracy`: max and mean abs error, where the max occurs, and the bound with its
// kind (certified or estimated), of each method and n against the double reference
// (cosn::reference), in IEEE mode, over cosn::accuracy_grid() (shading/cosn/accuracy_grid.h).
// The committed table docs/data/cosn_accuracy.csv is this command's --csv output.
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "apps/cosn_cli.h"
#include "shading/cosn/accuracy_grid.h"

namespace specula::cli::cosn_cli {

void run_accuracy(const std::vector<const cosn::Method*>& methods, const std::vector<double>& ns,
                  const std::string& csv) {
  ScopedFlushDenormals ieee(false);
  std::vector<float> xs = cosn::accuracy_grid();
  const std::size_t count = xs.size();
  while (xs.size() % 8) xs.push_back(1.0f);  // padding, not counted

  std::printf("cos^n accuracy against double std::pow: %zu points (2^20+1 uniform in [0,1] + every "
              "float in [0.99,1)), IEEE mode, %s lanes\n",
              count, kLaneIsa);
  std::printf("%-18s %9s %11s %11s %12s %11s %-9s %s\n", "method", "n", "max_abs", "mean_abs",
              "x_at_max", "bound", "kind", "");
  std::string table = "method,n,max_abs_error,mean_abs_error,x_at_max,bound,bound_kind\n";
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
      const std::string kind(cosn::to_string(p.bound_kind()));
      std::printf("%-18s %9g %11.3e %11.3e %12.9f %11.3e %-9s %s\n", std::string(m->name).c_str(),
                  n, max_err, mean, at, p.bound, kind.c_str(),
                  max_err > p.bound ? "BOUND EXCEEDED" : "");
      table += format("%s,%.9g,%.6e,%.6e,%.9f,%.6e,%s\n", std::string(m->name).c_str(), n,
                      max_err, mean, at, p.bound, kind.c_str());
    }
  }
  if (!csv.empty()) {
    write_file_atomically(csv, table);
    std::printf("wrote %s\n", csv.c_str());
  }
}

}  // namespace specula::cli::cosn_cli

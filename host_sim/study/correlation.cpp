// Pearson's r with its t test, and the least-squares line with its standard errors.
#include <gsl/gsl_cdf.h>
#include <gsl/gsl_errno.h>

#include <algorithm>
#include <cmath>

#include "host_sim/study/sample_checks.hpp"
#include "host_sim/study/stats.hpp"

namespace teleop::study {

Correlation pearson(const std::vector<double>& x, const std::vector<double>& y) {
  Correlation c;
  c.error = detail::check_pair(x, y, 3);
  if (!c.ok()) {
    return c;
  }
  gsl_set_error_handler_off();
  const std::size_t n = x.size();
  const double mx = detail::mean(x);
  const double my = detail::mean(y);
  double sxx = 0.0;
  double syy = 0.0;
  double sxy = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    sxx += (x[i] - mx) * (x[i] - mx);
    syy += (y[i] - my) * (y[i] - my);
    sxy += (x[i] - mx) * (y[i] - my);
  }
  if (!(sxx > 0.0) || !(syy > 0.0)) {
    c.error = "a sample is constant";
    return c;
  }
  c.n = n;
  c.r = std::clamp(sxy / std::sqrt(sxx * syy), -1.0, 1.0);
  const double df = static_cast<double>(n - 2);
  const double one_minus_r2 = (1.0 - c.r) * (1.0 + c.r);
  if (one_minus_r2 <= 0.0) {
    c.p = 0.0;
  } else {
    const double t = c.r * std::sqrt(df / one_minus_r2);
    c.p = std::min(1.0, 2.0 * gsl_cdf_tdist_Q(std::abs(t), df));
  }
  c.slope = sxy / sxx;
  c.intercept = my - c.slope * mx;
  const double residual_var = std::max(0.0, syy - c.slope * sxy) / df;
  c.slope_se = std::sqrt(residual_var / sxx);
  double sum_x2 = 0.0;
  for (const double v : x) {
    sum_x2 += v * v;
  }
  c.intercept_se = c.slope_se * std::sqrt(sum_x2 / static_cast<double>(n));
  return c;
}

}  // namespace teleop::study

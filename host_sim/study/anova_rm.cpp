// One-way repeated-measures ANOVA with the Greenhouse-Geisser epsilon.
#include <gsl/gsl_cdf.h>
#include <gsl/gsl_errno.h>

#include <algorithm>
#include <cmath>

#include "host_sim/study/sample_checks.hpp"
#include "host_sim/study/stats.hpp"

namespace teleop::study {

namespace {

std::string check_table(const Table& y) {
  if (y.size() < 2) {
    return "fewer than 2 participants";
  }
  const std::size_t k = y.front().size();
  if (k < 2) {
    return "fewer than 2 conditions";
  }
  for (const auto& row : y) {
    if (row.size() != k) {
      return "participants differ in their number of conditions";
    }
    if (!detail::all_finite(row)) {
      return "a value is not finite";
    }
  }
  return {};
}

// Greenhouse-Geisser: (sum of eigenvalues)^2 / ((k-1) sum of their squares) of the
// double-centred covariance of the conditions, which are its traces.
double gg_epsilon(const Table& y, const std::vector<double>& cond_mean) {
  const std::size_t n = y.size();
  const std::size_t k = cond_mean.size();
  std::vector<double> s(k * k, 0.0);
  for (std::size_t a = 0; a < k; ++a) {
    for (std::size_t b = 0; b < k; ++b) {
      double c = 0.0;
      for (std::size_t i = 0; i < n; ++i) {
        c += (y[i][a] - cond_mean[a]) * (y[i][b] - cond_mean[b]);
      }
      s[a * k + b] = c / static_cast<double>(n - 1);
    }
  }
  std::vector<double> row_mean(k, 0.0);
  double all_mean = 0.0;
  for (std::size_t a = 0; a < k; ++a) {
    for (std::size_t b = 0; b < k; ++b) {
      row_mean[a] += s[a * k + b] / static_cast<double>(k);
    }
    all_mean += row_mean[a] / static_cast<double>(k);
  }
  double trace = 0.0;
  double sum_sq = 0.0;
  for (std::size_t a = 0; a < k; ++a) {
    for (std::size_t b = 0; b < k; ++b) {
      const double d = s[a * k + b] - row_mean[a] - row_mean[b] + all_mean;
      sum_sq += d * d;
      if (a == b) {
        trace += d;
      }
    }
  }
  const double lower = 1.0 / static_cast<double>(k - 1);
  if (sum_sq <= 0.0) {
    return 1.0;
  }
  return std::clamp(trace * trace / (static_cast<double>(k - 1) * sum_sq), lower, 1.0);
}

}  // namespace

AnovaRm anova_rm(const Table& y) {
  AnovaRm r;
  r.error = check_table(y);
  if (!r.ok()) {
    return r;
  }
  gsl_set_error_handler_off();
  const std::size_t n = y.size();
  const std::size_t k = y.front().size();
  r.participants = n;
  r.conditions = k;
  double grand = 0.0;
  std::vector<double> cond_mean(k, 0.0);
  std::vector<double> subj_mean(n, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < k; ++j) {
      cond_mean[j] += y[i][j] / static_cast<double>(n);
      subj_mean[i] += y[i][j] / static_cast<double>(k);
      grand += y[i][j] / static_cast<double>(n * k);
    }
  }
  double ss_total = 0.0;
  for (const auto& row : y) {
    for (const double v : row) {
      ss_total += (v - grand) * (v - grand);
    }
  }
  double ss_cond = 0.0;
  for (const double m : cond_mean) {
    ss_cond += static_cast<double>(n) * (m - grand) * (m - grand);
  }
  double ss_subj = 0.0;
  for (const double m : subj_mean) {
    ss_subj += static_cast<double>(k) * (m - grand) * (m - grand);
  }
  const double ss_err = ss_total - ss_cond - ss_subj;
  r.df_condition = static_cast<double>(k - 1);
  r.df_error = static_cast<double>((n - 1) * (k - 1));
  // Below rounding of the total: the conditions explain every within-participant difference.
  if (!(ss_err > 1e-12 * std::max(ss_total, 1e-300))) {
    r.error = "no residual variance (every participant differs between conditions identically)";
    return r;
  }
  r.f = (ss_cond / r.df_condition) / (ss_err / r.df_error);
  r.p = gsl_cdf_fdist_Q(r.f, r.df_condition, r.df_error);
  r.partial_eta2 = ss_cond / (ss_cond + ss_err);
  r.gg_epsilon = gg_epsilon(y, cond_mean);
  r.p_gg = gsl_cdf_fdist_Q(r.f, r.gg_epsilon * r.df_condition, r.gg_epsilon * r.df_error);
  return r;
}

}  // namespace teleop::study

// Paired t tests and Holm's step-down correction.
#include <gsl/gsl_cdf.h>
#include <gsl/gsl_errno.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "host_sim/study/sample_checks.hpp"
#include "host_sim/study/stats.hpp"

namespace teleop::study {

PairedT paired_t(const std::vector<double>& a, const std::vector<double>& b) {
  PairedT r;
  r.error = detail::check_pair(a, b, 2);
  if (!r.ok()) {
    return r;
  }
  gsl_set_error_handler_off();
  const std::size_t n = a.size();
  std::vector<double> d(n);
  for (std::size_t i = 0; i < n; ++i) {
    d[i] = a[i] - b[i];
  }
  const double m = detail::mean(d);
  double ss = 0.0;
  for (const double v : d) {
    ss += (v - m) * (v - m);
  }
  const double sd = std::sqrt(ss / static_cast<double>(n - 1));
  r.mean_difference = m;
  r.df = static_cast<double>(n - 1);
  if (!(sd > 1e-12 * std::max(std::abs(m), 1e-300))) {
    r.error = "the differences are constant";
    return r;
  }
  r.t = m / (sd / std::sqrt(static_cast<double>(n)));
  r.p = std::min(1.0, 2.0 * gsl_cdf_tdist_Q(std::abs(r.t), r.df));
  r.cohen_dz = m / sd;
  return r;
}

std::vector<double> holm(const std::vector<double>& p) {
  for (const double v : p) {
    if (!(v >= 0.0 && v <= 1.0)) {
      return {};
    }
  }
  const std::size_t m = p.size();
  std::vector<std::size_t> order(m);
  std::iota(order.begin(), order.end(), std::size_t{0});
  // Stable: ties keep their input order, so the result does not depend on the sort.
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t x, std::size_t y) { return p[x] < p[y]; });
  std::vector<double> adj(m, 1.0);
  double running = 0.0;
  for (std::size_t rank = 0; rank < m; ++rank) {
    const double scaled = std::min(1.0, static_cast<double>(m - rank) * p[order[rank]]);
    running = std::max(running, scaled);
    adj[order[rank]] = running;
  }
  return adj;
}

PairwiseResult pairwise_holm(const Table& y) {
  PairwiseResult r;
  if (y.size() < 2 || y.front().size() < 2) {
    r.error = "fewer than 2 participants or 2 conditions";
    return r;
  }
  const std::size_t k = y.front().size();
  for (const auto& row : y) {
    if (row.size() != k) {
      r.error = "participants differ in their number of conditions";
      return r;
    }
  }
  std::vector<double> ps;
  for (std::size_t a = 0; a < k; ++a) {
    for (std::size_t b = a + 1; b < k; ++b) {
      std::vector<double> xa;
      std::vector<double> xb;
      for (const auto& row : y) {
        xa.push_back(row[a]);
        xb.push_back(row[b]);
      }
      Pairwise pw{a, b, paired_t(xa, xb), 1.0};
      if (!pw.test.ok()) {
        r.error = std::string("conditions ")
                      .append(std::to_string(a))
                      .append(" and ")
                      .append(std::to_string(b))
                      .append(": ")
                      .append(pw.test.error);
        return r;
      }
      ps.push_back(pw.test.p);
      r.pairs.push_back(pw);
    }
  }
  const std::vector<double> adj = holm(ps);
  for (std::size_t i = 0; i < r.pairs.size(); ++i) {
    r.pairs[i].p_holm = adj[i];
  }
  return r;
}

}  // namespace teleop::study

// A linear mixed model with a random intercept per group, by REML. For a variance ratio
// gamma = group_var / scale the covariance of a group of n is scale (I + gamma J), whose
// inverse is (I - c J) / scale with c = gamma / (1 + n gamma): the GLS solution and the
// profiled REML likelihood need only per-group sums, and the likelihood is maximised over
// log gamma by a grid (deterministic, global) refined with Brent's method.
#include <gsl/gsl_cdf.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_linalg.h>
#include <gsl/gsl_matrix.h>
#include <gsl/gsl_min.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>

#include "host_sim/study/sample_checks.hpp"
#include "host_sim/study/stats.hpp"

namespace teleop::study {

namespace {

constexpr double kLogGammaLow = -15.0;
constexpr double kLogGammaHigh = 10.0;
constexpr int kGridSteps = 100;
constexpr double kPi = 3.14159265358979323846;

struct MatrixFree {
  void operator()(gsl_matrix* m) const { gsl_matrix_free(m); }
};
using Matrix = std::unique_ptr<gsl_matrix, MatrixFree>;

struct Data {
  std::size_t n_obs = 0;
  std::size_t n_fe = 0;  // intercept + predictors
  std::size_t n_groups = 0;
  std::vector<double> x;  // row-major n_obs x n_fe
  std::vector<double> y;
  std::vector<std::size_t> group;  // dense 0..n_groups-1
  std::vector<double> group_size;
};

// The GLS fit at one variance ratio.
struct Fit {
  bool ok = false;
  std::vector<double> beta;
  Matrix a_inv;    // (X' H^-1 X)^-1
  double q = 0.0;  // r' H^-1 r
  double log_det_a = 0.0;
  double log_det_h = 0.0;
};

Fit gls(const Data& d, double gamma) {
  const std::size_t p = d.n_fe;
  std::vector<double> c(d.n_groups);
  Fit f;
  for (std::size_t g = 0; g < d.n_groups; ++g) {
    c[g] = gamma / (1.0 + d.group_size[g] * gamma);
    f.log_det_h += std::log1p(d.group_size[g] * gamma);
  }
  // Per-group column sums of X and the sum of y.
  std::vector<double> sx(d.n_groups * p, 0.0);
  std::vector<double> sy(d.n_groups, 0.0);
  for (std::size_t o = 0; o < d.n_obs; ++o) {
    for (std::size_t j = 0; j < p; ++j) {
      sx[d.group[o] * p + j] += d.x[o * p + j];
    }
    sy[d.group[o]] += d.y[o];
  }
  Matrix a(gsl_matrix_calloc(p, p));
  std::vector<double> b(p, 0.0);
  for (std::size_t o = 0; o < d.n_obs; ++o) {
    for (std::size_t i = 0; i < p; ++i) {
      b[i] += d.x[o * p + i] * d.y[o];
      for (std::size_t j = 0; j < p; ++j) {
        *gsl_matrix_ptr(a.get(), i, j) += d.x[o * p + i] * d.x[o * p + j];
      }
    }
  }
  for (std::size_t g = 0; g < d.n_groups; ++g) {
    for (std::size_t i = 0; i < p; ++i) {
      b[i] -= c[g] * sx[g * p + i] * sy[g];
      for (std::size_t j = 0; j < p; ++j) {
        *gsl_matrix_ptr(a.get(), i, j) -= c[g] * sx[g * p + i] * sx[g * p + j];
      }
    }
  }
  if (gsl_linalg_cholesky_decomp1(a.get()) != GSL_SUCCESS) {
    return f;
  }
  for (std::size_t i = 0; i < p; ++i) {
    f.log_det_a += 2.0 * std::log(gsl_matrix_get(a.get(), i, i));
  }
  f.beta = b;
  gsl_vector_view bv = gsl_vector_view_array(f.beta.data(), p);
  if (gsl_linalg_cholesky_svx(a.get(), &bv.vector) != GSL_SUCCESS) {
    return f;
  }
  if (gsl_linalg_cholesky_invert(a.get()) != GSL_SUCCESS) {
    return f;
  }
  f.a_inv = std::move(a);
  // Residuals directly, not y'H^-1y - b'beta, which cancels.
  std::vector<double> sr(d.n_groups, 0.0);
  double rr = 0.0;
  for (std::size_t o = 0; o < d.n_obs; ++o) {
    double fitted = 0.0;
    for (std::size_t j = 0; j < p; ++j) {
      fitted += d.x[o * p + j] * f.beta[j];
    }
    const double r = d.y[o] - fitted;
    rr += r * r;
    sr[d.group[o]] += r;
  }
  f.q = rr;
  for (std::size_t g = 0; g < d.n_groups; ++g) {
    f.q -= c[g] * sr[g] * sr[g];
  }
  f.ok = f.q > 0.0;
  return f;
}

// The REML log-likelihood with the residual variance profiled out.
double reml(const Data& d, const Fit& f) {
  const double dof = static_cast<double>(d.n_obs - d.n_fe);
  const double scale = f.q / dof;
  return -0.5 *
         (dof * std::log(2.0 * kPi) + dof * std::log(scale) + f.log_det_h + f.log_det_a + dof);
}

double negative_reml_at_log_gamma(double log_gamma, void* data) {
  const Data& d = *static_cast<const Data*>(data);
  const Fit f = gls(d, std::exp(log_gamma));
  return f.ok ? -reml(d, f) : std::numeric_limits<double>::infinity();
}

std::string load(const std::vector<double>& y, const std::vector<std::vector<double>>& pred,
                 const std::vector<int>& group, Data& d) {
  d.n_obs = y.size();
  d.n_fe = pred.size() + 1;
  if (group.size() != d.n_obs) {
    return "the groups differ in length from the observations";
  }
  for (const auto& c : pred) {
    if (c.size() != d.n_obs) {
      return "a predictor differs in length from the observations";
    }
    if (!detail::all_finite(c)) {
      return "a value is not finite";
    }
  }
  if (!detail::all_finite(y)) {
    return "a value is not finite";
  }
  std::vector<int> ids = group;
  std::sort(ids.begin(), ids.end());
  ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
  d.n_groups = ids.size();
  if (d.n_groups < 2) {
    return "fewer than 2 groups";
  }
  if (d.n_obs < d.n_fe + d.n_groups) {
    return "too few observations for the model";
  }
  d.y = y;
  d.x.assign(d.n_obs * d.n_fe, 1.0);
  d.group.resize(d.n_obs);
  d.group_size.assign(d.n_groups, 0.0);
  for (std::size_t o = 0; o < d.n_obs; ++o) {
    for (std::size_t c = 0; c < pred.size(); ++c) {
      d.x[o * d.n_fe + c + 1] = pred[c][o];
    }
    const auto it = std::lower_bound(ids.begin(), ids.end(), group[o]);
    d.group[o] = static_cast<std::size_t>(it - ids.begin());
    d.group_size[d.group[o]] += 1.0;
  }
  return {};
}

// Brent's method on [lo, hi] around mid, where mid is the lowest of the three.
double refine(Data& d, double lo, double mid, double hi) {
  gsl_function fn{&negative_reml_at_log_gamma, &d};
  gsl_min_fminimizer* m = gsl_min_fminimizer_alloc(gsl_min_fminimizer_brent);
  double best = mid;
  if (gsl_min_fminimizer_set(m, &fn, mid, lo, hi) == GSL_SUCCESS) {
    for (int it = 0; it < 200; ++it) {
      if (gsl_min_fminimizer_iterate(m) != GSL_SUCCESS) {
        break;
      }
      best = gsl_min_fminimizer_x_minimum(m);
      if (gsl_min_test_interval(gsl_min_fminimizer_x_lower(m), gsl_min_fminimizer_x_upper(m), 1e-12,
                                0.0) == GSL_SUCCESS) {
        break;
      }
    }
  }
  gsl_min_fminimizer_free(m);
  return best;
}

}  // namespace

MixedModel mixed_random_intercept(const std::vector<double>& y,
                                  const std::vector<std::vector<double>>& predictors,
                                  const std::vector<int>& group) {
  MixedModel r;
  Data d;
  r.error = load(y, predictors, group, d);
  if (!r.ok()) {
    return r;
  }
  gsl_set_error_handler_off();
  r.observations = d.n_obs;
  r.groups = d.n_groups;
  // gamma = 0 (no group effect) is a candidate of its own: the boundary of the parameter.
  const Fit at_zero = gls(d, 0.0);
  if (!at_zero.ok) {
    r.error = "the predictors are collinear, or one is constant, or the fit is exact";
    return r;
  }
  double best_log_gamma = kLogGammaLow;
  double best_value = std::numeric_limits<double>::infinity();
  std::size_t best_i = 0;
  std::vector<double> grid(kGridSteps + 1);
  for (std::size_t i = 0; i <= kGridSteps; ++i) {
    grid[i] = kLogGammaLow + (kLogGammaHigh - kLogGammaLow) * static_cast<double>(i) / kGridSteps;
    const double v = negative_reml_at_log_gamma(grid[i], &d);
    if (v < best_value) {
      best_value = v;
      best_i = i;
    }
  }
  double gamma = 0.0;
  if (-reml(d, at_zero) > best_value) {
    best_log_gamma = grid[best_i];
    if (best_i > 0 && best_i < kGridSteps) {
      best_log_gamma = refine(d, grid[best_i - 1], grid[best_i], grid[best_i + 1]);
    }
    gamma = std::exp(best_log_gamma);
  }
  const Fit f = gls(d, gamma);
  if (!f.ok) {
    r.error = "the fit is exact (no residual variance)";
    return r;
  }
  const double dof = static_cast<double>(d.n_obs - d.n_fe);
  r.scale = f.q / dof;
  r.group_var = gamma * r.scale;
  r.reml_log_likelihood = reml(d, f);
  r.beta = f.beta;
  for (std::size_t j = 0; j < d.n_fe; ++j) {
    const double se = std::sqrt(r.scale * gsl_matrix_get(f.a_inv.get(), j, j));
    r.se.push_back(se);
    r.z.push_back(f.beta[j] / se);
    r.p.push_back(std::min(1.0, 2.0 * gsl_cdf_ugaussian_Q(std::abs(f.beta[j] / se))));
  }
  return r;
}

}  // namespace teleop::study

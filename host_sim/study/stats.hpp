#pragma once
// The study's statistics, as the paper ran them: a one-way repeated-measures ANOVA across
// tasks, Holm-Bonferroni corrected pairwise comparisons (paired t tests), Pearson
// correlations with their regression line, and a linear mixed model with a random
// intercept per participant. Distributions and minimisation come from GSL; the closed forms
// are the textbook ones, checked against statsmodels and scipy by tests/study. Host code.
// Every function refuses input it cannot answer for (ragged, too short, not finite, no
// variance) with a one-line `error` instead of a NaN that would reach a report.

#include <cstddef>
#include <string>
#include <vector>

namespace teleop::study {

/// y[i][j]: participant i's measure in condition j (every row the same length).
using Table = std::vector<std::vector<double>>;

/// One-way repeated-measures ANOVA (conditions within participants).
struct AnovaRm {
  std::string error;  ///< empty when the test was computed
  std::size_t participants = 0;
  std::size_t conditions = 0;
  double f = 0.0;             ///< F = MS_condition / MS_error
  double df_condition = 0.0;  ///< k - 1
  double df_error = 0.0;      ///< (n - 1)(k - 1)
  double p = 1.0;             ///< upper tail of F(df_condition, df_error)
  double partial_eta2 = 0.0;  ///< SS_condition / (SS_condition + SS_error)
  double gg_epsilon = 1.0;    ///< Greenhouse-Geisser sphericity estimate, in [1/(k-1), 1]
  double p_gg = 1.0;          ///< p with both degrees of freedom scaled by gg_epsilon
  bool ok() const noexcept { return error.empty(); }
};
AnovaRm anova_rm(const Table& y);

/// Paired two-sided t test of a - b.
struct PairedT {
  std::string error;
  double mean_difference = 0.0;  ///< mean of a - b
  double t = 0.0;
  double df = 0.0;        ///< n - 1
  double p = 1.0;         ///< two-sided
  double cohen_dz = 0.0;  ///< mean difference / its standard deviation
  bool ok() const noexcept { return error.empty(); }
};
PairedT paired_t(const std::vector<double>& a, const std::vector<double>& b);

/// Holm's step-down adjustment of p values (the Holm-Bonferroni correction), in the input
/// order; each adjusted value is in [p, 1]. Not finite or outside [0, 1]: empty result.
std::vector<double> holm(const std::vector<double>& p);

/// Every pair of conditions (a < b), paired t, with Holm-adjusted p over all the pairs.
struct Pairwise {
  std::size_t a = 0;
  std::size_t b = 0;
  PairedT test;
  double p_holm = 1.0;
};
struct PairwiseResult {
  std::string error;
  std::vector<Pairwise> pairs;  ///< (0,1), (0,2), ..., (k-2,k-1)
  bool ok() const noexcept { return error.empty(); }
};
PairwiseResult pairwise_holm(const Table& y);

/// Pearson correlation of x and y, with the least-squares line y = intercept + slope x.
struct Correlation {
  std::string error;
  std::size_t n = 0;
  double r = 0.0;
  double p = 1.0;  ///< two-sided, t with n - 2 degrees of freedom
  double slope = 0.0;
  double intercept = 0.0;
  double slope_se = 0.0;
  double intercept_se = 0.0;
  bool ok() const noexcept { return error.empty(); }
};
Correlation pearson(const std::vector<double>& x, const std::vector<double>& y);

/// Linear mixed model y = X beta + u[group] + e, u ~ N(0, group_var), e ~ N(0, scale),
/// fitted by REML (the variance ratio by a bracketed one-dimensional search, then exact
/// GLS). X is an intercept followed by the given predictors. Wald z tests, as statsmodels.
struct MixedModel {
  std::string error;
  std::size_t observations = 0;
  std::size_t groups = 0;
  std::vector<double> beta;  ///< intercept, then one per predictor
  std::vector<double> se;
  std::vector<double> z;
  std::vector<double> p;   ///< two-sided, normal
  double scale = 0.0;      ///< residual variance
  double group_var = 0.0;  ///< random-intercept variance
  double reml_log_likelihood = 0.0;
  bool ok() const noexcept { return error.empty(); }
};
/// predictors[c][o]: predictor c at observation o; group[o]: its participant.
MixedModel mixed_random_intercept(const std::vector<double>& y,
                                  const std::vector<std::vector<double>>& predictors,
                                  const std::vector<int>& group);

}  // namespace teleop::study

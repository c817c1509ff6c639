// tools/study's statistics on data worked by hand, and their defined answers to input they
// cannot judge. The comparison with statsmodels and scipy is stats_reference_test.py.
#include "host_sim/study/stats.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

namespace teleop::study {
namespace {

// Condition means 2, 4, 6 (grand mean 4), participant means 3, 4, 5: SS_condition 24,
// SS_participant 6, SS_total 34, SS_error 4; F(2, 4) = 12 and, for two numerator degrees
// of freedom, p = (1 + 2F/4)^-2 = 1/49.
const Table kHandTable{{1, 3, 5}, {2, 3, 7}, {3, 6, 6}};

TEST(AnovaRm, GivesTheHandWorkedFigures_WhenThreeParticipantsThreeConditions) {
  const AnovaRm a = anova_rm(kHandTable);
  ASSERT_TRUE(a.ok()) << a.error;
  EXPECT_DOUBLE_EQ(a.f, 12.0);
  EXPECT_DOUBLE_EQ(a.df_condition, 2.0);
  EXPECT_DOUBLE_EQ(a.df_error, 4.0);
  EXPECT_NEAR(a.p, 1.0 / 49.0, 1e-14);
  EXPECT_NEAR(a.partial_eta2, 24.0 / 28.0, 1e-14);
  EXPECT_GE(a.gg_epsilon, 0.5);
  EXPECT_LE(a.gg_epsilon, 1.0);
  EXPECT_GE(a.p_gg, a.p);  // fewer degrees of freedom: never more significant
}

TEST(AnovaRm, IsUnchanged_WhenEachParticipantIsShifted) {
  Table shifted = kHandTable;
  for (std::size_t i = 0; i < shifted.size(); ++i) {
    for (double& v : shifted[i]) {
      v += 100.0 * static_cast<double>(i);
    }
  }
  EXPECT_NEAR(anova_rm(shifted).f, 12.0, 1e-9);
}

TEST(AnovaRm, RefusesWithAReason_WhenInputCannotBeJudged) {
  EXPECT_FALSE(anova_rm({{1, 2, 3}}).ok());          // one participant
  EXPECT_FALSE(anova_rm({{1}, {2}}).ok());           // one condition
  EXPECT_FALSE(anova_rm({{1, 2, 3}, {1, 2}}).ok());  // ragged
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const AnovaRm a = anova_rm({{1, 2, 3}, {1, nan, 3}});
  EXPECT_FALSE(a.ok());
  EXPECT_NE(a.error.find("finite"), std::string::npos);
  // Participant + condition exactly: no error term, F would be infinite.
  EXPECT_FALSE(anova_rm({{1, 2, 4}, {11, 12, 14}, {5, 6, 8}}).ok());
}

TEST(PairedT, GivesTheHandWorkedFigures_WhenDifferencesOneToFour) {
  // d = 1, 2, 3, 4: mean 2.5, sd sqrt(5/3), t = 2.5 / (sd / 2) = sqrt(15).
  const PairedT t = paired_t({1, 2, 3, 4}, {0, 0, 0, 0});
  ASSERT_TRUE(t.ok()) << t.error;
  EXPECT_NEAR(t.t, std::sqrt(15.0), 1e-12);
  EXPECT_DOUBLE_EQ(t.df, 3.0);
  EXPECT_NEAR(t.cohen_dz, 2.5 / std::sqrt(5.0 / 3.0), 1e-12);
  const PairedT swapped = paired_t({0, 0, 0, 0}, {1, 2, 3, 4});
  EXPECT_NEAR(swapped.t, -t.t, 1e-12);
  EXPECT_NEAR(swapped.p, t.p, 1e-15);
  EXPECT_GT(t.p, 0.01);
  EXPECT_LT(t.p, 0.05);
}

TEST(PairedT, RefusesWithAReason_WhenDifferencesAreConstantOrSamplesMismatch) {
  EXPECT_FALSE(paired_t({1, 2, 3}, {0, 1, 2}).ok());
  EXPECT_FALSE(paired_t({1, 2, 3}, {0, 1}).ok());
  EXPECT_FALSE(paired_t({1}, {0}).ok());
  EXPECT_FALSE(paired_t({1, std::numeric_limits<double>::infinity()}, {0, 0}).ok());
}

TEST(Holm, StepsDownAndKeepsTheOrder_WhenFourHypotheses) {
  // Sorted: 0.005 x 4 = 0.02, 0.01 x 3 = 0.03, 0.03 x 2 = 0.06, 0.04 x 1 -> max(0.06).
  const std::vector<double> adj = holm({0.01, 0.04, 0.03, 0.005});
  ASSERT_EQ(adj.size(), 4U);
  EXPECT_NEAR(adj[0], 0.03, 1e-15);
  EXPECT_NEAR(adj[1], 0.06, 1e-15);
  EXPECT_NEAR(adj[2], 0.06, 1e-15);
  EXPECT_NEAR(adj[3], 0.02, 1e-15);
}

TEST(Holm, CapsAtOneAndRefusesNonProbabilities) {
  const std::vector<double> adj = holm({0.6, 0.7});
  ASSERT_EQ(adj.size(), 2U);
  EXPECT_EQ(adj[0], 1.0);
  EXPECT_EQ(adj[1], 1.0);
  EXPECT_TRUE(holm({0.1, 1.5}).empty());
  EXPECT_TRUE(holm({std::numeric_limits<double>::quiet_NaN()}).empty());
  EXPECT_TRUE(holm({}).empty());
}

TEST(PairwiseHolm, ComparesEveryPairOnce_WhenFourConditions) {
  Table y;
  std::mt19937 gen(7);
  std::normal_distribution<double> noise(0.0, 1.0);
  for (int i = 0; i < 10; ++i) {
    y.push_back({noise(gen), 1 + noise(gen), 2 + noise(gen), 3 + noise(gen)});
  }
  const PairwiseResult r = pairwise_holm(y);
  ASSERT_TRUE(r.ok()) << r.error;
  ASSERT_EQ(r.pairs.size(), 6U);
  EXPECT_EQ(r.pairs.front().a, 0U);
  EXPECT_EQ(r.pairs.front().b, 1U);
  EXPECT_EQ(r.pairs.back().a, 2U);
  EXPECT_EQ(r.pairs.back().b, 3U);
  for (const Pairwise& p : r.pairs) {
    EXPECT_GE(p.p_holm, p.test.p);
  }
}

TEST(Pearson, GivesAnExactLine_WhenPointsAreCollinear) {
  const Correlation c = pearson({1, 2, 3, 4}, {5, 7, 9, 11});
  ASSERT_TRUE(c.ok()) << c.error;
  EXPECT_NEAR(c.r, 1.0, 1e-15);
  EXPECT_EQ(c.p, 0.0);
  EXPECT_NEAR(c.slope, 2.0, 1e-14);
  EXPECT_NEAR(c.intercept, 3.0, 1e-14);
  EXPECT_NEAR(c.slope_se, 0.0, 1e-7);
}

TEST(Pearson, GivesTheHandWorkedFigures_WhenThreePoints) {
  // x 0 1 2, y 0 2 1: Sxx 2, Syy 2, Sxy 1, r = 0.5; t = 0.5 sqrt(1 / 0.75) with one degree
  // of freedom, whose two-sided p is 1 - (2/pi) atan(t).
  const Correlation c = pearson({0, 1, 2}, {0, 2, 1});
  ASSERT_TRUE(c.ok());
  EXPECT_NEAR(c.r, 0.5, 1e-15);
  const double t = 0.5 * std::sqrt(1.0 / 0.75);
  EXPECT_NEAR(c.p, 1.0 - 2.0 / 3.14159265358979323846 * std::atan(t), 1e-12);
  EXPECT_NEAR(c.slope, 0.5, 1e-15);
}

TEST(Pearson, RefusesWithAReason_WhenASampleIsConstantOrTooShort) {
  EXPECT_FALSE(pearson({1, 1, 1}, {1, 2, 3}).ok());
  EXPECT_FALSE(pearson({1, 2}, {1, 2}).ok());
  EXPECT_FALSE(pearson({1, 2, 3}, {1, 2}).ok());
  EXPECT_FALSE(pearson({1, 2, std::numeric_limits<double>::quiet_NaN()}, {1, 2, 3}).ok());
}

struct MixedData {
  std::vector<double> y;
  std::vector<double> x;
  std::vector<int> g;
};

// 40 participants x 4 tasks: y = 10 - 3 x + u + e, u ~ N(0, 4), e ~ N(0, 1).
MixedData simulated(unsigned seed) {
  MixedData d;
  std::mt19937 gen(seed);
  std::normal_distribution<double> n01(0.0, 1.0);
  for (int p = 0; p < 40; ++p) {
    const double u = 2.0 * n01(gen);
    for (int t = 0; t < 4; ++t) {
      const double x = n01(gen);
      d.x.push_back(x);
      d.y.push_back(10.0 - 3.0 * x + u + n01(gen));
      d.g.push_back(p);
    }
  }
  return d;
}

TEST(MixedRandomIntercept, RecoversTheSlopeAndBothVariances_WhenSimulated) {
  const MixedData d = simulated(11);
  const MixedModel m = mixed_random_intercept(d.y, {d.x}, d.g);
  ASSERT_TRUE(m.ok()) << m.error;
  ASSERT_EQ(m.beta.size(), 2U);
  EXPECT_EQ(m.groups, 40U);
  EXPECT_NEAR(m.beta[1], -3.0, 3.0 * m.se[1]);
  EXPECT_NEAR(m.beta[0], 10.0, 3.0 * m.se[0]);
  EXPECT_LT(m.p[1], 1e-6);
  EXPECT_NEAR(m.scale, 1.0, 0.35);
  EXPECT_NEAR(m.group_var, 4.0, 2.5);
}

TEST(MixedRandomIntercept, DependsOnlyOnWhichObservationsShareAGroup_WhenLabelsChange) {
  const MixedData d = simulated(12);
  std::vector<int> relabelled = d.g;
  for (int& g : relabelled) {
    g = -1000 + 37 * (39 - g);  // negative, sparse, reversed
  }
  const MixedModel a = mixed_random_intercept(d.y, {d.x}, d.g);
  const MixedModel b = mixed_random_intercept(d.y, {d.x}, relabelled);
  ASSERT_TRUE(a.ok() && b.ok());
  // Equal up to rounding: the sums run in another order, and the likelihood is flat at its
  // optimum, so the variance ratio is found to about the square root of the rounding.
  EXPECT_NEAR(a.beta[1], b.beta[1], 1e-9);
  EXPECT_NEAR(a.group_var, b.group_var, 1e-6 * a.group_var);
}

TEST(MixedRandomIntercept, PutsNoVarianceOnTheGroups_WhenTheyShareNothing) {
  // Each group's mean residual is exactly zero: the REML optimum is the boundary.
  std::vector<double> y;
  std::vector<double> x;
  std::vector<int> g;
  for (int p = 0; p < 6; ++p) {
    for (const double e : {-1.0, 1.0, 0.5, -0.5}) {
      x.push_back(static_cast<double>(y.size() % 4));
      y.push_back(2.0 + e);
      g.push_back(p);
    }
  }
  const MixedModel m = mixed_random_intercept(y, {x}, g);
  ASSERT_TRUE(m.ok()) << m.error;
  EXPECT_EQ(m.group_var, 0.0);
}

TEST(MixedRandomIntercept, RefusesWithAReason_WhenTheModelCannotBeFitted) {
  const MixedData d = simulated(13);
  const std::vector<double> constant(d.x.size(), 1.0);
  EXPECT_FALSE(mixed_random_intercept(d.y, {constant}, d.g).ok());  // collinear with 1
  EXPECT_FALSE(mixed_random_intercept(d.y, {d.x}, std::vector<int>(d.y.size(), 3)).ok());
  std::vector<double> bad = d.y;
  bad[5] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(mixed_random_intercept(bad, {d.x}, d.g).ok());
  EXPECT_FALSE(mixed_random_intercept(d.y, {d.x}, {1, 2, 3}).ok());
}

}  // namespace
}  // namespace teleop::study

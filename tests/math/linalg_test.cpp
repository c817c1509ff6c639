#include "firmware/math/linalg.hpp"

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <random>

namespace teleop::math {
namespace {

// Oracle: Eigen's LLT on the same system.
TEST(CholeskySolve, MatchesEigenLlt_OnRandomSpdSystems) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 500; ++trial) {
    Mat<double, 6, 7> j;
    for (int r = 0; r < 6; ++r)
      for (int c = 0; c < 7; ++c) j(r, c) = u(rng);
    Mat<double, 6, 6> a = j * j.transpose() + 1e-3 * Mat<double, 6, 6>::Identity();
    Vec<double, 6> b;
    for (int r = 0; r < 6; ++r) b(r) = u(rng);
    Vec<double, 6> x;
    ASSERT_TRUE((cholesky_solve<double, 6>(a, b, x)));
    const Vec<double, 6> oracle = a.llt().solve(b);
    EXPECT_LT((x - oracle).norm(), 1e-9 * (1.0 + oracle.norm()));
  }
}

TEST(CholeskySolve, RejectsIndefiniteMatrix_AndLeavesOutputUntouched) {
  Mat<double, 2, 2> a;
  a << 1, 2, 2, 1;  // eigenvalues 3 and -1
  Vec<double, 2> b(1, 1);
  Vec<double, 2> x(42, 42);
  EXPECT_FALSE((cholesky_solve<double, 2>(a, b, x)));
  EXPECT_EQ(x(0), 42);
}

}  // namespace
}  // namespace teleop::math

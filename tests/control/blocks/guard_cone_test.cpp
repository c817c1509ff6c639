// GuardCone (firmware/control/guard_cone.hpp) on its own: the projection onto the allowed
// translations is the nearest allowed one (checked against a brute-force search), and the
// shrink only moves components toward zero.

#include "firmware/control/guard_cone.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "tests/control/blocks/block_support.hpp"

namespace teleop::control {
namespace {

using Cone = GuardCone<double>;

Cone cone(Vec2<double> a, Vec2<double> b) {
  Cone c;
  c.kind = Cone::Kind::kCone;
  c.a = a;
  c.b = b;
  return c;
}

double dist(const Vec2<double>& p, const Vec2<double>& q) {
  return std::hypot(p[0] - q[0], p[1] - q[1]);
}

TEST(GuardCone, FreeAllowsEverything_BlockedOnlyStandingStill) {
  const Cone free;
  EXPECT_EQ(free.project({0.2, -0.1}), (Vec2<double>{0.2, -0.1}));
  Cone blocked;
  blocked.kind = Cone::Kind::kBlocked;
  EXPECT_EQ(blocked.project({0.2, -0.1}), (Vec2<double>{0.0, 0.0}));
  EXPECT_EQ(blocked.shrink({0.2, -0.1}), (Vec2<double>{0.0, 0.0}));
  EXPECT_TRUE(blocked.allows({0.0, 0.0}));
}

TEST(GuardCone, WallAhead_ForwardIsRemoved_SidewaysAndBackKept) {
  // GIVEN one close return straight ahead
  const Cone c = cone({0.7, 0.0}, {0.7, 0.0});
  // THEN driving into it stops, a diagonal keeps its sideways part, backing away is free
  EXPECT_EQ(c.project({0.25, 0.0}), (Vec2<double>{0.0, 0.0}));
  const Vec2<double> slide = c.project({0.2, 0.1});
  EXPECT_NEAR(slide[0], 0.0, 1e-15);
  EXPECT_NEAR(slide[1], 0.1, 1e-15);
  EXPECT_EQ(c.project({-0.2, 0.1}), (Vec2<double>{-0.2, 0.1}));
}

TEST(GuardCone, CornerAheadAndLeft_OnlyMovingOutOfItRemains) {
  // GIVEN close returns ahead (+x) and to the left (+y): the corner
  const Cone c = cone({0.7, 0.0}, {0.0, 0.7});
  // THEN into the corner, into either wall: nothing of it toward a wall survives
  EXPECT_EQ(c.project({0.2, 0.2}), (Vec2<double>{0.0, 0.0}));
  const Vec2<double> along = c.project({0.2, -0.1});  // into the front wall, sliding right
  EXPECT_NEAR(along[0], 0.0, 1e-15);
  EXPECT_NEAR(along[1], -0.1, 1e-15);
  EXPECT_EQ(c.project({-0.1, -0.1}), (Vec2<double>{-0.1, -0.1}));
}

TEST(GuardCone, ProjectionIsTheNearestAllowedTwist_AgainstABruteForceSearch) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int k = 0; k < 500; ++k) {
    // A cone narrower than a half turn: b within (0, pi) counter-clockwise of a.
    const double ta = 3.2 * u(rng);
    const double tb = ta + 1.5 * (u(rng) + 1.0);
    const Cone c =
        cone({0.8 * std::cos(ta), 0.8 * std::sin(ta)}, {0.6 * std::cos(tb), 0.6 * std::sin(tb)});
    const Vec2<double> v{0.3 * u(rng), 0.3 * u(rng)};
    const Vec2<double> p = c.project(v);
    ASSERT_TRUE(c.allows(p)) << "case " << k;
    double best = 1e9;
    for (int i = 0; i <= 400; ++i) {  // the answer lies on the cone's boundary or inside
      const double t = 2.0 * M_PI * i / 400.0;
      for (int j = 0; j <= 60; ++j) {
        const Vec2<double> q{0.3 * j / 60.0 * std::cos(t), 0.3 * j / 60.0 * std::sin(t)};
        const bool inside = dot2(q, c.a) <= 0.0 && dot2(q, c.b) <= 0.0;  // no slack
        if (inside) best = std::min(best, dist(q, v));
      }
    }
    ASSERT_LE(dist(p, v), best + 1e-9) << "case " << k;
  }
}

TEST(GuardCone, ShrinkOnlyMovesComponentsTowardZero_AndEndsAllowed) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int k = 0; k < 20000; ++k) {
    const double ta = 3.2 * u(rng);
    const double tb = ta + 1.5 * (u(rng) + 1.0);
    const Cone c = cone({std::cos(ta), std::sin(ta)}, {std::cos(tb), std::sin(tb)});
    const Vec2<double> v{0.3 * u(rng), 0.3 * u(rng)};
    const Vec2<double> s = c.shrink(v);
    ASSERT_TRUE(c.allows(s)) << "case " << k;
    for (std::size_t i = 0; i < 2; ++i) {
      ASSERT_LE(std::abs(s[i]), std::abs(v[i]) + 1e-15) << "case " << k;
      ASSERT_GE(s[i] * v[i], 0.0) << "case " << k;
    }
  }
}

TEST(GuardCone, ShrinkKeepsTheComponentThatDoesNotPointAtTheWall) {
  // A cap let vx through but held vy back: the twist now points partly at the wall ahead-left.
  const Cone c = cone({0.5, 0.5}, {0.5, 0.5});
  const Vec2<double> s = c.shrink({0.2, -0.02});
  EXPECT_NEAR(s[0], 0.02, 1e-15);  // vx reduced to what the sideways part cancels
  EXPECT_NEAR(s[1], -0.02, 1e-15);
}

template <class S>
class GuardConeTyped : public ::testing::Test {};
TYPED_TEST_SUITE(GuardConeTyped, block_testing::Scalars, block_testing::ScalarNames);

TYPED_TEST(GuardConeTyped, SlidingAlongAWallKeepsNoInwardComponent_InEveryScalar) {
  using S = TypeParam;
  using block_testing::c;
  GuardCone<S> g;
  g.kind = GuardCone<S>::Kind::kCone;
  g.a = {c<S>(0.1), c<S>(0.75)};  // a wall on the left, returns slightly ahead and behind
  g.b = {c<S>(-0.1), c<S>(0.75)};
  const Vec2<S> p = g.project({c<S>(0.2), c<S>(0.05)});
  EXPECT_TRUE(g.allows(p));
  EXPECT_LE(static_cast<double>(p[1]), 0.0);
  EXPECT_GT(static_cast<double>(p[0]), 0.0);  // no forward ban: the wall is beside
}

}  // namespace
}  // namespace teleop::control

// The fixed-point fast paths that the Cortex-M3 budget relies on (docs/fixed-point.md,
// "Fast paths"): each must give the same bits as the dense computation it replaces, or the
// trace hash would depend on which path ran. Checked against the dense forms written out
// here: sincos against sin and cos, rotate_columns / rotate_vector about every signed
// coordinate axis against Rodrigues and a 3x3 product, the chain's sparse FK against the
// dense chain of poses, the position-only FK against fk(), and the trivial default
// constructor (value initialisation still zeroes).

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <random>
#include <type_traits>

#include "firmware/kinematics/chain.hpp"
#include "firmware/math/rotation.hpp"
#include "firmware/robots/tiago.hpp"
#include "tests/fixed_point/fixed_test_support.hpp"

namespace teleop::math::fixed_test {
namespace {

bool same_bits(const Mat3<Q>& a, const Mat3<Q>& b) {
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (a(i, j).raw() != b(i, j).raw()) return false;
  return true;
}

bool same_bits(const Vec3<Q>& a, const Vec3<Q>& b) {
  for (int i = 0; i < 3; ++i)
    if (a(i).raw() != b(i).raw()) return false;
  return true;
}

/// A random rotation (rounded to Q16.16, so not exactly orthonormal: the fast paths must
/// not rely on orthonormality either).
Mat3<Q> random_rotation(std::mt19937& rng) {
  std::uniform_real_distribution<double> a(-3.1, 3.1);
  // One draw per declarator: argument evaluation order differs between targets.
  const double r = a(rng), p = a(rng), y = a(rng);
  return rpy_to_matrix(Q(r), Q(p), Q(y));
}

/// The six signed coordinate axes.
std::array<Vec3<Q>, 6> coordinate_axes() {
  return {Vec3<Q>(Q(1), Q(0), Q(0)),  Vec3<Q>(Q(-1), Q(0), Q(0)), Vec3<Q>(Q(0), Q(1), Q(0)),
          Vec3<Q>(Q(0), Q(-1), Q(0)), Vec3<Q>(Q(0), Q(0), Q(1)),  Vec3<Q>(Q(0), Q(0), Q(-1))};
}

TEST(FixedSparsePaths, FixedIsTrivial_ValueInitialisationIsZero) {
  static_assert(std::is_trivially_default_constructible_v<Q>);
  static_assert(std::is_trivially_copyable_v<Q>);
  EXPECT_EQ(Q{}.raw(), 0);
  EXPECT_EQ(Q().raw(), 0);
  const std::array<Q, 3> a{};
  EXPECT_EQ(a[2].raw(), 0);
}

TEST(FixedSparsePaths, SinCos_SameBitsAsSinAndCos) {
  const std::int64_t stride = scaled_stride(4099);
  for (std::int64_t r = -(std::int64_t{1} << 31) + 1; r < (std::int64_t{1} << 31); r += stride) {
    const Q x = Q::from_raw(static_cast<std::int32_t>(r));
    const auto [s, c] = sincos(x);
    ASSERT_EQ(s.raw(), sin(x).raw()) << r;
    ASSERT_EQ(c.raw(), cos(x).raw()) << r;
  }
  const auto [s, c] = sincos(0.7);  // the generic form: std::sin and std::cos
  EXPECT_EQ(s, std::sin(0.7));
  EXPECT_EQ(c, std::cos(0.7));
}

TEST(FixedSparsePaths, CoordinateAxis_OnlyExactSignedUnitVectors) {
  int sign = 0;
  EXPECT_EQ(coordinate_axis(Vec3<Q>(Q(0), Q(-1), Q(0)), sign), 1);
  EXPECT_EQ(sign, -1);
  EXPECT_EQ(coordinate_axis(Vec3<Q>(Q(0), Q(0), Q(1)), sign), 2);
  EXPECT_EQ(sign, 1);
  EXPECT_EQ(coordinate_axis(Vec3<Q>(Q::from_raw(1), Q(0), Q(1)), sign), -1);  // one LSB off
  EXPECT_EQ(coordinate_axis(Vec3<Q>(Q(1), Q(1), Q(0)), sign), -1);
  EXPECT_EQ(coordinate_axis(Vec3<Q>(Q(0), Q(0), Q(0)), sign), -1);
  EXPECT_EQ(coordinate_axis(Vec3<Q>(Q(0.6), Q(0.8), Q(0)), sign), -1);
}

TEST(FixedSparsePaths, RotateColumnsAndVector_SameBitsAsDense) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> angle(-7.0, 7.0);
  std::uniform_real_distribution<double> coord(-2.0, 2.0);
  for (int it = 0; it < scaled(3000); ++it) {
    const Mat3<Q> a = random_rotation(rng);
    const double x = coord(rng), y = coord(rng), z = coord(rng);  // in order on every target
    const Vec3<Q> p(Q{x}, Q{y}, Q{z});
    const Q q(angle(rng));
    for (const Vec3<Q>& k : coordinate_axes()) {
      const Mat3<Q> dense = a * axis_angle_to_matrix(k, q);
      ASSERT_TRUE(same_bits(rotate_columns(a, k, q), dense)) << it;
      ASSERT_TRUE(same_bits(rotate_vector(k, q, p), Vec3<Q>(axis_angle_to_matrix(k, q) * p))) << it;
    }
  }
}

TEST(FixedSparsePaths, RotateColumns_GeneralAxisTakesTheDenseForm) {
  const Vec3<Q> k(Q(0.6), Q(0.8), Q(0));
  const Mat3<Q> a = rpy_to_matrix(Q(0.3), Q(-0.2), Q(1.1));
  EXPECT_TRUE(
      same_bits(rotate_columns(a, k, Q(0.9)), Mat3<Q>(a * axis_angle_to_matrix(k, Q(0.9)))));
}

/// The dense chain: t <- t * origin * Rodrigues(axis, q), then the tool.
Pose<Q> dense_fk(const kinematics::ChainKinematics<Q, 7>& c, const std::array<Q, 7>& q) {
  Pose<Q> t;
  for (std::size_t i = 0; i < 7; ++i) {
    t = t * c.origin(i);
    t.rotation = t.rotation * axis_angle_to_matrix(c.axis(i), q[i]);
  }
  return t * c.tool();
}

TEST(FixedSparsePaths, TiagoFk_SameBitsAsDenseChain_PositionWithinTwoLsb) {
  std::mt19937 rng(17);
  std::int32_t worst = 0;
  for (const robots::ArmSpec& spec : robots::kTiagoSpec.arms) {
    const kinematics::ChainKinematics<Q, 7> chain(spec);
    for (int it = 0; it < scaled(2000); ++it) {
      std::array<Q, 7> q{};
      for (std::size_t j = 0; j < 7; ++j) {
        std::uniform_real_distribution<double> u(spec.joints[j].lower_rad,
                                                 spec.joints[j].upper_rad);
        q[j] = Q(u(rng));
      }
      const Pose<Q> want = dense_fk(chain, q);
      const Pose<Q> got = chain.fk(q);
      ASSERT_TRUE(same_bits(got.rotation, want.rotation)) << it;
      ASSERT_TRUE(same_bits(got.translation, want.translation)) << it;
      // Carried back instead of forward: another rounding order. Each of the 7 joints
      // rounds a rotation (<= 1 LSB a component) in either order: <= 2 x 7 LSB apart.
      const Vec3<Q> p = chain.position(q);
      for (int i = 0; i < 3; ++i) {
        worst = std::max(worst, std::abs(p(i).raw() - want.translation(i).raw()));
      }
    }
  }
  EXPECT_LE(worst, 14);
  // > 0: position() took the carried-back path (falling back to fk() would give 0).
  EXPECT_GT(worst, 0);
}

TEST(FixedSparsePaths, TiagoFkInDouble_PositionIsFkTranslation) {
  const kinematics::ChainKinematics<double, 7> chain(robots::kTiagoSpec.arms[1]);
  const std::array<double, 7> q{0.3, -0.2, 0.9, 1.1, -1.0, 0.4, 0.7};
  const Vec3<double> p = chain.position(q);
  const Vec3<double> t = chain.fk(q).translation;
  EXPECT_EQ(p, t);  // floating point keeps the dense form, bit for bit
}

}  // namespace
}  // namespace teleop::math::fixed_test

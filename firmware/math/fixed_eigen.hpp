#pragma once
// Eigen's view of Fixed: NumTraits, so fixed-size Eigen matrices over Fixed work for what the
// core uses (products, transpose, dot, cross, squaredNorm, norm, block, Identity/Zero,
// Quaternion). Eigen's scalar functions (numext::sqrt, abs, ...) reach teleop::math's Fixed
// overloads through ADL. Included by firmware/math/linalg.hpp right after Eigen itself, before
// any matrix over Fixed is instantiated.

#include <Eigen/Core>

#include "firmware/math/fixed_math.hpp"

namespace Eigen {

/// Fixed is a real, signed, non-integer scalar. Sums are exact inside the range, so product
/// results do not depend on Eigen's summation order (bit-exact across targets); the costs
/// reflect the 64-bit intermediate products.
template <int F, class B, class I>
struct NumTraits<teleop::math::Fixed<F, B, I>> : GenericNumTraits<teleop::math::Fixed<F, B, I>> {
  using T = teleop::math::Fixed<F, B, I>;
  using Real = T;
  using NonInteger = T;
  using Nested = T;
  using Literal = T;
  enum {
    IsComplex = 0,
    IsInteger = 0,
    IsSigned = 1,
    RequireInitialization = 1,
    ReadCost = 1,
    AddCost = 2,
    MulCost = 4
  };
  /// One LSB.
  static constexpr T epsilon() noexcept { return T::from_raw(B(1)); }
  /// The relative precision isApprox() and friends use: 2^-(F/2) (2^-8 in Q16.16).
  static constexpr T dummy_precision() noexcept {
    return T::from_raw(static_cast<B>(B(1) << (F - F / 2)));
  }
  static constexpr T highest() noexcept { return T::from_raw(T::kRawMax); }
  static constexpr T lowest() noexcept { return T::from_raw(T::kRawMin); }
  static constexpr int digits10() noexcept { return std::numeric_limits<T>::digits10; }
  static constexpr int digits() noexcept { return std::numeric_limits<T>::digits; }
};

}  // namespace Eigen

namespace teleop::math {

/// Euclidean norm of a Fixed vector from the exact sum of the raw squares, correctly rounded
/// (0.5 LSB). Eigen's v.norm() squares each component in the format first, and squares of
/// components below 2^-8 (in Q16.16) round to zero, so it cannot see lengths under ~0.004:
/// generic code calls math::norm, which picks this overload for Fixed.
template <int F, class B, class I, int N>
Fixed<F, B, I> norm(const Eigen::Matrix<Fixed<F, B, I>, N, 1>& v) noexcept {
  static_assert(N > 0 && N < 256, "norm: fixed-size vectors of up to 255 components");
  std::uint64_t biggest = 0;
  for (int i = 0; i < N; ++i) {
    const std::int64_t r = v(i).raw();
    const auto m = static_cast<std::uint64_t>(r < 0 ? -r : r);
    biggest = m > biggest ? m : biggest;
  }
  // Drop low bits of very long vectors only, so that N squares always fit in 64 bits.
  int shift = 0;
  while ((biggest >> shift) >= (std::uint64_t{1} << 28)) {
    ++shift;
  }
  std::uint64_t sum = 0;
  for (int i = 0; i < N; ++i) {
    const std::int64_t r = v(i).raw();
    const std::uint64_t m = static_cast<std::uint64_t>(r < 0 ? -r : r) >> shift;
    sum += m * m;
  }
  const std::uint64_t root = fixed_detail::isqrt_rounded(sum) << shift;
  return root > static_cast<std::uint64_t>(Fixed<F, B, I>::kRawMax)
             ? Fixed<F, B, I>::from_raw(Fixed<F, B, I>::kRawMax)
             : Fixed<F, B, I>::from_raw(static_cast<B>(root));
}

}  // namespace teleop::math

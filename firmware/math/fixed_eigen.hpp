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

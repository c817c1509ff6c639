#pragma once
// The pair math::sincos returns (scalar.hpp for float and double, fixed_math.hpp for fixed
// point), in its own header because both of those need it.

namespace teleop::math {

/// sin and cos of one angle.
template <class S>
struct SinCos {
  S s;
  S c;
};

}  // namespace teleop::math

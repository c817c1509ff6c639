#pragma once
// Rotations: elementary rotations, URDF roll-pitch-yaw, axis-angle, quaternion <-> matrix,
// the angle between two rotations and slerp. All written on math:: functions so that they
// serve float, double and fixed point alike.

#include <array>

#include "firmware/math/linalg.hpp"

namespace teleop::math {

template <class S>
Mat3<S> rot_x(S a) noexcept {
  const auto [s, c] = sincos(a);
  Mat3<S> r;
  r << S(1), S(0), S(0), S(0), c, -s, S(0), s, c;
  return r;
}

template <class S>
Mat3<S> rot_y(S a) noexcept {
  const auto [s, c] = sincos(a);
  Mat3<S> r;
  r << c, S(0), s, S(0), S(1), S(0), -s, S(0), c;
  return r;
}

template <class S>
Mat3<S> rot_z(S a) noexcept {
  const auto [s, c] = sincos(a);
  Mat3<S> r;
  r << c, -s, S(0), s, c, S(0), S(0), S(0), S(1);
  return r;
}

/// URDF convention: R = Rz(yaw) * Ry(pitch) * Rx(roll) [rad].
template <class S>
Mat3<S> rpy_to_matrix(S roll, S pitch, S yaw) noexcept {
  return rot_z(yaw) * rot_y(pitch) * rot_x(roll);
}

/// Rodrigues: rotation by `angle` [rad] about the unit `axis`.
template <class S>
Mat3<S> axis_angle_to_matrix(const Vec3<S>& axis, S angle) noexcept {
  const auto [s, c] = sincos(angle);
  const S t = S(1) - c;
  const S x = axis.x();
  const S y = axis.y();
  const S z = axis.z();
  Mat3<S> r;
  r << t * x * x + c, t * x * y - s * z, t * x * z + s * y,  //
      t * x * y + s * z, t * y * y + c, t * y * z - s * x,   //
      t * x * z - s * y, t * y * z + s * x, t * z * z + c;
  return r;
}

/// The index k when `axis` is exactly +e_k or -e_k (`sign` gets +1 or -1), else -1.
template <class S>
int coordinate_axis(const Vec3<S>& axis, int& sign) noexcept {
  int k = -1;
  for (int i = 0; i < 3; ++i) {
    if (axis(i) == S(1) || axis(i) == S(-1)) {
      if (k >= 0) {
        return -1;
      }
      k = i;
      sign = axis(i) == S(1) ? 1 : -1;
    } else if (!(axis(i) == S(0))) {
      return -1;
    }
  }
  return k;
}

/// a * Rot(axis, angle). In fixed point about a coordinate axis (which a TIAGo-like arm's
/// axes are exactly, once rpy multiples of pi/2 round to 0 and +-1) only two columns mix:
/// 12 multiplies instead of Rodrigues' and the 3x3 product's 45, and the same bits (each
/// skipped term is an exact 0 or 1). Floating point keeps the dense form, whose bits the
/// golden traces hold (there Rodrigues' diagonal (1 - c) + c is not exactly 1).
template <class S>
Mat3<S> rotate_columns(const Mat3<S>& a, const Vec3<S>& axis, S angle) noexcept {
  int sign = 1;
  const int k = ScalarTraits<S>::kIsFixedPoint ? coordinate_axis(axis, sign) : -1;
  if (k < 0) {
    return a * axis_angle_to_matrix(axis, angle);
  }
  const auto [s_abs, c] = sincos(angle);
  const S s = sign > 0 ? s_abs : -s_abs;
  const int u = (k + 1) % 3;
  const int v = (k + 2) % 3;
  Mat3<S> r;
  r.col(k) = a.col(k);
  r.col(u) = a.col(u) * c + a.col(v) * s;
  r.col(v) = a.col(v) * c - a.col(u) * s;
  return r;
}

/// Rot(axis, angle) * p, with rotate_columns' fixed-point fast path (4 multiplies; the
/// same bits as the dense product).
template <class S>
Vec3<S> rotate_vector(const Vec3<S>& axis, S angle, const Vec3<S>& p) noexcept {
  int sign = 1;
  const int k = ScalarTraits<S>::kIsFixedPoint ? coordinate_axis(axis, sign) : -1;
  if (k < 0) {
    return axis_angle_to_matrix(axis, angle) * p;
  }
  const auto [s_abs, c] = sincos(angle);
  const S s = sign > 0 ? s_abs : -s_abs;
  const int u = (k + 1) % 3;
  const int v = (k + 2) % 3;
  Vec3<S> r;
  r(k) = p(k);
  r(u) = c * p(u) - s * p(v);
  r(v) = s * p(u) + c * p(v);
  return r;
}

/// Unit quaternion (w, x, y, z) to rotation matrix; pure arithmetic.
template <class S>
Mat3<S> quat_to_matrix(S w, S x, S y, S z) noexcept {
  const S two = S(2);
  Mat3<S> r;
  r << S(1) - two * (y * y + z * z), two * (x * y - w * z), two * (x * z + w * y),  //
      two * (x * y + w * z), S(1) - two * (x * x + z * z), two * (y * z - w * x),   //
      two * (x * z - w * y), two * (y * z + w * x), S(1) - two * (x * x + y * y);
  return r;
}

/// Rotation matrix to unit quaternion (w, x, y, z) with w >= 0 (Shepperd's method: the
/// largest diagonal term picks the branch, so no division by a small number).
template <class S>
std::array<S, 4> matrix_to_quat(const Mat3<S>& r) noexcept {
  const S quarter = from_double<S>(0.25);
  const S tr = r(0, 0) + r(1, 1) + r(2, 2);
  std::array<S, 4> q{};
  if (tr > r(0, 0) && tr > r(1, 1) && tr > r(2, 2)) {
    const S s = safe_sqrt(tr + S(1)) * S(2);  // s = 4w
    q = {quarter * s, (r(2, 1) - r(1, 2)) / s, (r(0, 2) - r(2, 0)) / s, (r(1, 0) - r(0, 1)) / s};
  } else if (r(0, 0) > r(1, 1) && r(0, 0) > r(2, 2)) {
    const S s = safe_sqrt(S(1) + r(0, 0) - r(1, 1) - r(2, 2)) * S(2);  // s = 4x
    q = {(r(2, 1) - r(1, 2)) / s, quarter * s, (r(0, 1) + r(1, 0)) / s, (r(0, 2) + r(2, 0)) / s};
  } else if (r(1, 1) > r(2, 2)) {
    const S s = safe_sqrt(S(1) + r(1, 1) - r(0, 0) - r(2, 2)) * S(2);  // s = 4y
    q = {(r(0, 2) - r(2, 0)) / s, (r(0, 1) + r(1, 0)) / s, quarter * s, (r(1, 2) + r(2, 1)) / s};
  } else {
    const S s = safe_sqrt(S(1) + r(2, 2) - r(0, 0) - r(1, 1)) * S(2);  // s = 4z
    q = {(r(1, 0) - r(0, 1)) / s, (r(0, 2) + r(2, 0)) / s, (r(1, 2) + r(2, 1)) / s, quarter * s};
  }
  if (q[0] < S(0)) {
    for (S& c : q) {
      c = -c;
    }
  }
  return q;
}

/// The angle [rad] of the rotation that takes a to b, in [0, pi]. Uses atan2 of the
/// skew part against the trace so that it stays accurate near 0 (acos does not).
template <class S>
S rotation_angle_between(const Mat3<S>& a, const Mat3<S>& b) noexcept {
  const Mat3<S> d = a.transpose() * b;
  const Vec3<S> v(d(2, 1) - d(1, 2), d(0, 2) - d(2, 0), d(1, 0) - d(0, 1));
  const S sin2 = norm(v);                             // 2 sin(theta)
  const S cos2 = d(0, 0) + d(1, 1) + d(2, 2) - S(1);  // 2 cos(theta)
  return atan2(sin2, cos2);
}

/// Rotation vector (axis * angle) of R [rad]; used by iterative refinement.
template <class S>
Vec3<S> rotation_log(const Mat3<S>& r) noexcept {
  const Vec3<S> v(r(2, 1) - r(1, 2), r(0, 2) - r(2, 0), r(1, 0) - r(0, 1));
  const S sin2 = norm(v);
  const S cos2 = r(0, 0) + r(1, 1) + r(2, 2) - S(1);
  const S angle = atan2(sin2, cos2);
  if (!(cos2 < S(0))) {
    // angle <= pi/2: v = 2 sin(angle) axis is well conditioned (or ~0 at angle ~0).
    const S small = from_double<S>(1e-6);
    return sin2 > small ? Vec3<S>(v * (angle / sin2)) : Vec3<S>(v * from_double<S>(0.5));
  }
  // angle > pi/2: the symmetric part (R + R^T)/2 - cos(angle) I = (1 - cos(angle)) k k^T has no
  // sine term, so the axis stays accurate up to pi; v only gives its sign.
  const S c = cos2 / S(2);
  Mat3<S> b = (r + r.transpose()) / S(2);
  for (int i = 0; i < 3; ++i) {
    b(i, i) -= c;
  }
  int best = 0;
  for (int i = 1; i < 3; ++i) {
    if (b(i, i) > b(best, best)) {
      best = i;
    }
  }
  Vec3<S> axis = b.col(best) / safe_sqrt(b(best, best) * (S(1) - c));
  if (axis.dot(v) < S(0)) {
    axis = -axis;
  }
  return axis * angle;
}

/// True when the quaternion's norm is within `tolerance` of 1.
template <class S>
bool is_unit_quaternion(const std::array<S, 4>& q, S tolerance) noexcept {
  const S n2 = q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3];
  return abs(n2 - S(1)) <= tolerance;
}

/// Returns q / |q|; q must not be zero (callers validate with is_unit_quaternion first).
template <class S>
std::array<S, 4> normalized(const std::array<S, 4>& q) noexcept {
  const S n = sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  return {q[0] / n, q[1] / n, q[2] / n, q[3] / n};
}

/// Hamilton product a * b of (w, x, y, z) quaternions.
template <class S>
std::array<S, 4> quat_multiply(const std::array<S, 4>& a, const std::array<S, 4>& b) noexcept {
  return {a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3],
          a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2],
          a[0] * b[2] - a[1] * b[3] + a[2] * b[0] + a[3] * b[1],
          a[0] * b[3] + a[1] * b[2] - a[2] * b[1] + a[3] * b[0]};
}

/// Spherical linear interpolation from a (t = 0) to b (t = 1) along the shorter arc.
/// Falls back to normalised linear interpolation when the two are nearly equal, where
/// slerp's 1/sin(theta) is ill-conditioned and both agree to working precision.
template <class S>
std::array<S, 4> slerp(const std::array<S, 4>& a, std::array<S, 4> b, S t) noexcept {
  S d = a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3];
  if (d < S(0)) {
    d = -d;
    for (S& c : b) {
      c = -c;
    }
  }
  std::array<S, 4> out{};
  if (d > from_double<S>(0.9995)) {
    for (int i = 0; i < 4; ++i) {
      out[static_cast<std::size_t>(i)] =
          a[static_cast<std::size_t>(i)] +
          t * (b[static_cast<std::size_t>(i)] - a[static_cast<std::size_t>(i)]);
    }
    return normalized(out);
  }
  const S theta = safe_acos(d);
  const S s = sin(theta);
  const S wa = sin((S(1) - t) * theta) / s;
  const S wb = sin(t * theta) / s;
  for (std::size_t i = 0; i < 4; ++i) {
    out[i] = wa * a[i] + wb * b[i];
  }
  return out;
}

}  // namespace teleop::math

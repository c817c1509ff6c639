#pragma once
// A serial chain of revolute joints as compile-time data (URDF origins and axes), and its
// forward kinematics on any scalar. This is the reference formulation every solver's
// answer is checked against (FK(IK(x)) = x); tests check it in turn against a
// product-of-exponentials formulation built from the same data.

#include <array>
#include <cstddef>

#include "firmware/math/pose.hpp"

namespace teleop::kinematics {

/// One revolute joint, as its URDF describes it.
struct JointSpec {
  const char* name;
  math::OriginSpec origin;              ///< joint frame in the parent link frame
  std::array<double, 3> axis{0, 0, 1};  ///< unit rotation axis in the joint frame
  double lower_rad;                     ///< hard limit
  double upper_rad;                     ///< hard limit
  double soft_margin_rad;               ///< soft limits = hard limits moved inward by this
  double max_velocity_radps;

  constexpr double soft_lower_rad() const noexcept { return lower_rad + soft_margin_rad; }
  constexpr double soft_upper_rad() const noexcept { return upper_rad - soft_margin_rad; }
};

/// An arm: its joints from the mount (joint 1's origin is the mount on the torso link)
/// to the last joint, then the fixed tool transform to the grasping point.
template <std::size_t N>
struct ChainSpec {
  std::array<JointSpec, N> joints;
  math::OriginSpec tool;  ///< grasping point in the last joint's link frame
};

namespace chain_detail {

/// A joint whose origin rotation is a signed permutation (column j = sign[j] * e_index[j])
/// and whose axis is axis_sign * e_axis, both exactly: URDF rpy of multiples of pi/2 and
/// coordinate axes, which in fixed point round to exact 0 and +-1.
struct SparseJoint {
  std::array<int, 3> index{};
  std::array<int, 3> sign{};
  int axis = 2;
  int axis_sign = 1;
};

/// True (with `out`) when the joint has the sparse form.
template <class S>
bool sparse_joint(const math::Mat3<S>& r, const math::Vec3<S>& axis, SparseJoint& out) noexcept {
  const S one = S(1);
  const S zero = S(0);
  for (int j = 0; j < 3; ++j) {
    int found = 0;
    for (int i = 0; i < 3; ++i) {
      if (r(i, j) == one || r(i, j) == -one) {
        out.index[static_cast<std::size_t>(j)] = i;
        out.sign[static_cast<std::size_t>(j)] = r(i, j) == one ? 1 : -1;
        ++found;
      } else if (!(r(i, j) == zero)) {
        return false;
      }
    }
    if (found != 1) {
      return false;
    }
  }
  int found = 0;
  for (int k = 0; k < 3; ++k) {
    if (axis(k) == one || axis(k) == -one) {
      out.axis = k;
      out.axis_sign = axis(k) == one ? 1 : -1;
      ++found;
    } else if (!(axis(k) == zero)) {
      return false;
    }
  }
  return found == 1;
}

}  // namespace chain_detail

/// Forward kinematics of a chain on scalar S. Construction converts the spec once; fk()
/// is then N small matrix products.
template <class S, std::size_t N>
class ChainKinematics {
 public:
  using Joints = std::array<S, N>;

  explicit ChainKinematics(const ChainSpec<N>& spec) noexcept {
    for (std::size_t i = 0; i < N; ++i) {
      const JointSpec& j = spec.joints[i];
      origin_[i] = math::pose_from_origin<S>(j.origin);
      axis_[i] = math::Vec3<S>(math::from_double<S>(j.axis[0]), math::from_double<S>(j.axis[1]),
                               math::from_double<S>(j.axis[2]));
      lower_[i] = math::from_double<S>(j.soft_lower_rad());
      upper_[i] = math::from_double<S>(j.soft_upper_rad());
      sparse_[i] = math::ScalarTraits<S>::kIsFixedPoint &&
                   chain_detail::sparse_joint(origin_[i].rotation, axis_[i], sparse_form_[i]);
      all_sparse_ = all_sparse_ && sparse_[i];
    }
    tool_ = math::pose_from_origin<S>(spec.tool);
  }

  /// Tool (grasping point) pose in the chain's base (torso link) frame.
  math::Pose<S> fk(const Joints& q) const noexcept {
    math::Pose<S> t;
    for (std::size_t i = 0; i < N; ++i) {
      advance(t, i, q[i]);
    }
    return t * tool_;
  }

  /// The tool (grasping point) position alone. When every joint is sparse (fixed point, see
  /// advance) the tool point is carried back to the base, 4 multiplies a joint and no
  /// rotation products; otherwise it is fk(q).translation.
  math::Vec3<S> position(const Joints& q) const noexcept {
    if (!all_sparse_) {
      return fk(q).translation;
    }
    math::Vec3<S> v = tool_.translation;
    for (std::size_t i = N; i-- > 0;) {
      const math::Vec3<S> r = math::rotate_vector(axis_[i], q[i], v);
      const chain_detail::SparseJoint& f = sparse_form_[i];
      for (std::size_t j = 0; j < 3; ++j) {
        const S x = r(static_cast<Eigen::Index>(j));
        v(f.index[j]) = f.sign[j] > 0 ? x : -x;
      }
      v += origin_[i].translation;
    }
    return v;
  }

  /// Every joint frame (after its rotation) and the tool frame, in the base frame:
  /// frames[i] for joint i, frames[N] for the tool.
  void frames(const Joints& q, std::array<math::Pose<S>, N + 1>& out) const noexcept {
    math::Pose<S> t;
    for (std::size_t i = 0; i < N; ++i) {
      advance(t, i, q[i]);
      out[i] = t;
    }
    out[N] = t * tool_;
  }

  /// True when every joint is inside its soft limits (the limits every solver honours).
  bool within_limits(const Joints& q) const noexcept {
    for (std::size_t i = 0; i < N; ++i) {
      if (q[i] < lower_[i] || upper_[i] < q[i]) {
        return false;
      }
    }
    return true;
  }

  const math::Pose<S>& origin(std::size_t i) const noexcept { return origin_[i]; }
  const math::Vec3<S>& axis(std::size_t i) const noexcept { return axis_[i]; }
  const math::Pose<S>& tool() const noexcept { return tool_; }
  S lower(std::size_t i) const noexcept { return lower_[i]; }
  S upper(std::size_t i) const noexcept { return upper_[i]; }

 private:
  /// t <- t * origin(i) * Rot(axis(i), qi). A sparse joint (see chain_detail::SparseJoint)
  /// permutes t's columns and mixes two of them: 12 multiplies instead of 63, and the
  /// same bits as the dense product (every product it skips is an exact 0 or +-1 term).
  void advance(math::Pose<S>& t, std::size_t i, S qi) const noexcept {
    if (!sparse_[i]) {
      t = t * origin_[i];
      t.rotation = t.rotation * math::axis_angle_to_matrix(axis_[i], qi);
      return;
    }
    const chain_detail::SparseJoint& f = sparse_form_[i];
    t.translation = t.rotation * origin_[i].translation + t.translation;
    math::Mat3<S> a;
    for (std::size_t j = 0; j < 3; ++j) {
      const auto col = static_cast<Eigen::Index>(j);
      a.col(col) = f.sign[j] > 0 ? math::Vec3<S>(t.rotation.col(f.index[j]))
                                 : math::Vec3<S>(-t.rotation.col(f.index[j]));
    }
    // Rot(+-e_k, q): columns u, v (the two after k, cyclically) mix; column k stays.
    const auto [s_abs, c] = math::sincos(qi);
    const S s = f.axis_sign > 0 ? s_abs : -s_abs;
    const int u = (f.axis + 1) % 3;
    const int v = (f.axis + 2) % 3;
    t.rotation.col(f.axis) = a.col(f.axis);
    t.rotation.col(u) = a.col(u) * c + a.col(v) * s;
    t.rotation.col(v) = a.col(v) * c - a.col(u) * s;
  }

  std::array<math::Pose<S>, N> origin_{};
  std::array<math::Vec3<S>, N> axis_{};
  std::array<S, N> lower_{};
  std::array<S, N> upper_{};
  math::Pose<S> tool_{};
  std::array<bool, N> sparse_{};
  bool all_sparse_ = true;
  std::array<chain_detail::SparseJoint, N> sparse_form_{};
};

}  // namespace teleop::kinematics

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
    }
    tool_ = math::pose_from_origin<S>(spec.tool);
  }

  /// Tool (grasping point) pose in the chain's base (torso link) frame.
  math::Pose<S> fk(const Joints& q) const noexcept {
    math::Pose<S> t;
    for (std::size_t i = 0; i < N; ++i) {
      t = t * origin_[i];
      t.rotation = t.rotation * math::axis_angle_to_matrix(axis_[i], q[i]);
    }
    return t * tool_;
  }

  /// Every joint frame (after its rotation) and the tool frame, in the base frame:
  /// frames[i] for joint i, frames[N] for the tool.
  void frames(const Joints& q, std::array<math::Pose<S>, N + 1>& out) const noexcept {
    math::Pose<S> t;
    for (std::size_t i = 0; i < N; ++i) {
      t = t * origin_[i];
      t.rotation = t.rotation * math::axis_angle_to_matrix(axis_[i], q[i]);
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
  std::array<math::Pose<S>, N> origin_{};
  std::array<math::Vec3<S>, N> axis_{};
  std::array<S, N> lower_{};
  std::array<S, N> upper_{};
  math::Pose<S> tool_{};
};

}  // namespace teleop::kinematics

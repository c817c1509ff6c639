#pragma once
// Rigid transforms: Pose (Eigen, inside computations) and PoseMsg (plain, in messages).

#include <array>

#include "firmware/math/rotation.hpp"

namespace teleop::math {

/// A rigid transform: p_parent = rotation * p_child + translation [m].
template <class S>
struct Pose {
  Mat3<S> rotation = Mat3<S>::Identity();
  Vec3<S> translation = Vec3<S>::Zero();

  static Pose identity() noexcept { return Pose{}; }

  Pose operator*(const Pose& child) const noexcept {
    return Pose{rotation * child.rotation, rotation * child.translation + translation};
  }
  Vec3<S> operator*(const Vec3<S>& p) const noexcept { return rotation * p + translation; }
  Pose inverse() const noexcept {
    const Mat3<S> rt = rotation.transpose();
    return Pose{rt, -(rt * translation)};
  }
};

/// A fixed transform given as URDF origin data: xyz [m] and roll-pitch-yaw [rad].
struct OriginSpec {
  std::array<double, 3> xyz_m{};
  std::array<double, 3> rpy_rad{};
};

template <class S>
Pose<S> pose_from_origin(const OriginSpec& o) noexcept {
  Pose<S> p;
  p.rotation = rpy_to_matrix(from_double<S>(o.rpy_rad[0]), from_double<S>(o.rpy_rad[1]),
                             from_double<S>(o.rpy_rad[2]));
  p.translation =
      Vec3<S>(from_double<S>(o.xyz_m[0]), from_double<S>(o.xyz_m[1]), from_double<S>(o.xyz_m[2]));
  return p;
}

/// A pose as it travels in messages: position [m] and unit quaternion (w, x, y, z).
template <class S>
struct PoseMsg {
  std::array<S, 3> position_m{};
  std::array<S, 4> orientation_wxyz{S(1), S(0), S(0), S(0)};
};

template <class S>
Pose<S> to_pose(const PoseMsg<S>& m) noexcept {
  const auto& q = m.orientation_wxyz;
  return Pose<S>{quat_to_matrix(q[0], q[1], q[2], q[3]),
                 Vec3<S>(m.position_m[0], m.position_m[1], m.position_m[2])};
}

template <class S>
PoseMsg<S> to_msg(const Pose<S>& p) noexcept {
  return PoseMsg<S>{{p.translation.x(), p.translation.y(), p.translation.z()},
                    matrix_to_quat(p.rotation)};
}

}  // namespace teleop::math

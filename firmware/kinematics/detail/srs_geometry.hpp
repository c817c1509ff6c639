#pragma once
// The geometry an S-R-S solver needs, read off a chain at q = 0 in the chain's base (torso)
// frame: the seven joint axes, the shoulder point S (axes 1-3 meet), a point E0 on the elbow
// axis, the wrist centre W0 (axes 5-7 meet) and the tool pose T0. With it the forward
// kinematics is the product of exponentials T(q) = e^[xi1 q1] ... e^[xi7 q7] T0, which is
// what the closed form inverts. For a chain that is not exactly S-R-S (G1) the same
// extraction, with `orthogonalize`, gives its nearest S-R-S model.

#include <array>
#include <cstddef>

#include "firmware/kinematics/chain.hpp"

namespace teleop::kinematics::detail {

/// Zero-configuration geometry of an S-R-S arm, all in the chain base frame.
template <class S>
struct SrsGeometry {
  std::array<math::Vec3<S>, 7> axis{};  ///< unit joint axes at q = 0
  math::Vec3<S> shoulder;               ///< S: axes 1, 2, 3 pass through it [m]
  math::Vec3<S> elbow;                  ///< E0: a point on axis 4 [m]
  math::Vec3<S> wrist;                  ///< W0: axes 5, 6, 7 pass through it [m]
  math::Pose<S> tool;                   ///< tool (grasping point) pose at q = 0
  S residual_m = S(0);  ///< largest distance of an axis 1-3 / 5-7 from its centre [m]
};

/// Distance [m] from point x to the line through p with unit direction h.
template <class S>
S distance_to_line(const math::Vec3<S>& x, const math::Vec3<S>& p,
                   const math::Vec3<S>& h) noexcept {
  const math::Vec3<S> d = x - p;
  return math::norm(math::Vec3<S>(d - h * h.dot(d)));
}

/// The point nearest (least squares) to three lines (p_i, h_i): solves
/// sum (I - h h^T) x = sum (I - h h^T) p. The lines must not all be parallel.
template <class S>
math::Vec3<S> nearest_point_to_lines(const std::array<math::Vec3<S>, 3>& p,
                                     const std::array<math::Vec3<S>, 3>& h) noexcept {
  math::Mat3<S> a = math::Mat3<S>::Zero();
  math::Vec3<S> b = math::Vec3<S>::Zero();
  for (std::size_t i = 0; i < 3; ++i) {
    const math::Mat3<S> m = math::Mat3<S>::Identity() - h[i] * h[i].transpose();
    a += m;
    b += m * p[i];
  }
  math::Vec3<S> x = p[0];
  math::cholesky_solve<S, 3>(a, b, x);
  return x;
}

/// Unit part of v orthogonal to unit n.
template <class S>
math::Vec3<S> orthogonal_part(const math::Vec3<S>& v, const math::Vec3<S>& n) noexcept {
  const math::Vec3<S> r = v - n * n.dot(v);
  return r / math::norm(r);
}

/// Reads the S-R-S geometry off `chain` at q = 0. With `orthogonalize`, axes 1 and 3 are
/// made exactly perpendicular to axis 2, and 5 and 7 to 6 (the closed form needs it); an
/// exact S-R-S chain already satisfies that and is left as it is.
template <class S>
SrsGeometry<S> srs_geometry_from_chain(const ChainKinematics<S, 7>& chain,
                                       bool orthogonalize) noexcept {
  std::array<math::Pose<S>, 8> f{};
  chain.frames(std::array<S, 7>{}, f);
  SrsGeometry<S> g;
  std::array<math::Vec3<S>, 7> point{};
  for (std::size_t i = 0; i < 7; ++i) {
    g.axis[i] = f[i].rotation * chain.axis(i);
    g.axis[i] = g.axis[i] / math::norm(g.axis[i]);
    point[i] = f[i].translation;
  }
  if (orthogonalize) {
    g.axis[0] = orthogonal_part(g.axis[0], g.axis[1]);
    g.axis[2] = orthogonal_part(g.axis[2], g.axis[1]);
    g.axis[4] = orthogonal_part(g.axis[4], g.axis[5]);
    g.axis[6] = orthogonal_part(g.axis[6], g.axis[5]);
  }
  g.shoulder =
      nearest_point_to_lines<S>({point[0], point[1], point[2]}, {g.axis[0], g.axis[1], g.axis[2]});
  g.wrist =
      nearest_point_to_lines<S>({point[4], point[5], point[6]}, {g.axis[4], g.axis[5], g.axis[6]});
  // E0: the point of axis 4 nearest the shoulder, so that |E0 - S| is the upper arm.
  const math::Vec3<S> d = g.shoulder - point[3];
  g.elbow = point[3] + g.axis[3] * g.axis[3].dot(d);
  g.tool = f[7];
  S r = S(0);
  for (std::size_t i = 0; i < 3; ++i) {
    r = math::max(r, distance_to_line(g.shoulder, point[i], g.axis[i]));
    r = math::max(r, distance_to_line(g.wrist, point[4 + i], g.axis[4 + i]));
  }
  g.residual_m = r;
  return g;
}

}  // namespace teleop::kinematics::detail

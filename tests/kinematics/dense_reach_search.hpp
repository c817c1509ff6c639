#pragma once
// An independent answer to "can this arm put its tool point here at all?": the minimum
// tool-point position error over every configuration inside the soft limits, found by a
// dense deterministic multi-start. It uses the chain's forward kinematics alone
// (ChainKinematics<double, 7>::frames), none of the solvers, so it can judge them: a
// solver that answers kOutOfReach for a target this search reaches has made a false claim.
//
// Method: a Halton set of `samples` configurations over the soft-limit box (plus its
// centre) is evaluated by FK; the `starts` best of them, kept apart in joint space, each
// get up to `iterations` steps of projected Levenberg-Marquardt on the 3-D position error
// (a joint at a limit whose step points outward is frozen there and the step re-solved
// with the others; a step that does not lower the error raises the damping). The search
// stops as soon as one start comes within `stop_m`. Host-only code, deterministic.

#include <Eigen/Cholesky>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <vector>

#include "firmware/kinematics/chain.hpp"
#include "firmware/math/pose.hpp"

namespace teleop::kinematics::dense_reach {

using Joints = std::array<double, 7>;
using Chain = ChainKinematics<double, 7>;

struct Options {
  int samples = 4096;     ///< Halton configurations evaluated by FK
  int starts = 24;        ///< the best of them refined
  int iterations = 60;    ///< LM steps per start, at most
  double stop_m = 1e-12;  ///< a start this close ends the search [m]
};

struct Result {
  double min_error_m = 0.0;  ///< least |p(FK(q)) - target| found [m]
  Joints q{};                ///< the configuration that gives it, inside the soft limits
  int starts_run = 0;        ///< refinements run (fewer than Options::starts on an early stop)
};

/// The k-th point (k >= 1) of the radical-inverse sequence in `base`, in [0, 1).
inline double radical_inverse(unsigned k, unsigned base) {
  double f = 1.0;
  double r = 0.0;
  while (k > 0U) {
    f /= static_cast<double>(base);
    r += f * static_cast<double>(k % base);
    k /= base;
  }
  return r;
}

/// Halton point k of the soft-limit box (k = 0 is its centre).
inline Joints halton_joints(const Chain& c, unsigned k) {
  constexpr std::array<unsigned, 7> kPrimes{2U, 3U, 5U, 7U, 11U, 13U, 17U};
  Joints q{};
  for (std::size_t i = 0; i < 7; ++i) {
    const double u = k == 0U ? 0.5 : radical_inverse(k, kPrimes[i]);
    q[i] = c.lower(i) + u * (c.upper(i) - c.lower(i));
  }
  return q;
}

/// Tool-point position and its 3 x 7 Jacobian at q.
inline math::Vec3<double> position_jacobian(const Chain& c, const Joints& q,
                                            Eigen::Matrix<double, 3, 7>& j) {
  std::array<math::Pose<double>, 8> f;
  c.frames(q, f);
  const math::Vec3<double> p = f[7].translation;
  for (std::size_t i = 0; i < 7; ++i) {
    const math::Vec3<double> z = f[i].rotation * c.axis(i);
    j.col(static_cast<Eigen::Index>(i)) = z.cross(math::Vec3<double>(p - f[i].translation));
  }
  return p;
}

/// Projected LM on position from q (inside the limits); returns the final error [m].
inline double refine_position(const Chain& c, const math::Vec3<double>& target, Joints& q,
                              int iterations, double stop_m) {
  Eigen::Matrix<double, 3, 7> j;
  math::Vec3<double> e = target - position_jacobian(c, q, j);
  double err = e.norm();
  double lambda = 1e-3;
  for (int it = 0; it < iterations && err > stop_m; ++it) {
    // Freeze joints at a limit whose unconstrained step points outward, then solve again.
    std::array<bool, 7> frozen{};
    Eigen::Matrix<double, 7, 1> dq;
    for (int pass = 0; pass < 3; ++pass) {
      Eigen::Matrix<double, 3, 7> jf = j;
      for (std::size_t i = 0; i < 7; ++i) {
        if (frozen[i]) {
          jf.col(static_cast<Eigen::Index>(i)).setZero();
        }
      }
      const Eigen::Matrix3d a = jf * jf.transpose() + lambda * lambda * Eigen::Matrix3d::Identity();
      dq = jf.transpose() * a.ldlt().solve(e);
      bool changed = false;
      for (std::size_t i = 0; i < 7; ++i) {
        const double step = dq(static_cast<Eigen::Index>(i));
        if (!frozen[i] &&
            ((q[i] <= c.lower(i) && step < 0.0) || (q[i] >= c.upper(i) && step > 0.0))) {
          frozen[i] = true;
          changed = true;
        }
      }
      if (!changed) {
        break;
      }
    }
    const double largest = dq.cwiseAbs().maxCoeff();
    if (largest > 0.5) {
      dq *= 0.5 / largest;
    }
    Joints next = q;
    for (std::size_t i = 0; i < 7; ++i) {
      next[i] = std::clamp(q[i] + dq(static_cast<Eigen::Index>(i)), c.lower(i), c.upper(i));
    }
    Eigen::Matrix<double, 3, 7> jn;
    const math::Vec3<double> en = target - position_jacobian(c, next, jn);
    const double next_err = en.norm();
    if (next_err < err) {
      q = next;
      e = en;
      j = jn;
      err = next_err;
      lambda = std::max(lambda * 0.3, 1e-9);
    } else {
      lambda *= 10.0;
      if (lambda > 1e3) {
        break;
      }
    }
  }
  return err;
}

/// The minimum position error over in-limit configurations (see the file comment).
inline Result min_position_error(const Chain& c, const math::Vec3<double>& target,
                                 const Options& opt = {}) {
  struct Sample {
    double error_m;
    unsigned k;
  };
  std::vector<Sample> samples;
  samples.reserve(static_cast<std::size_t>(opt.samples) + 1U);
  for (unsigned k = 0; k <= static_cast<unsigned>(opt.samples); ++k) {
    samples.push_back({(c.position(halton_joints(c, k)) - target).norm(), k});
  }
  std::sort(samples.begin(), samples.end(),
            [](const Sample& a, const Sample& b) { return a.error_m < b.error_m; });
  // Starts kept apart: a sample within 0.2 rad (every joint) of a chosen one adds nothing.
  std::vector<Joints> chosen;
  for (const Sample& s : samples) {
    if (static_cast<int>(chosen.size()) >= opt.starts) {
      break;
    }
    const Joints q = halton_joints(c, s.k);
    const bool near = std::any_of(chosen.begin(), chosen.end(), [&](const Joints& o) {
      for (std::size_t i = 0; i < 7; ++i) {
        if (std::abs(o[i] - q[i]) > 0.2) {
          return false;
        }
      }
      return true;
    });
    if (!near) {
      chosen.push_back(q);
    }
  }
  Result best;
  best.min_error_m = samples.front().error_m;
  best.q = halton_joints(c, samples.front().k);
  for (Joints q : chosen) {
    const double err = refine_position(c, target, q, opt.iterations, opt.stop_m);
    ++best.starts_run;
    if (err < best.min_error_m) {
      best.min_error_m = err;
      best.q = q;
    }
    if (best.min_error_m <= opt.stop_m) {
      break;
    }
  }
  return best;
}

/// An upper bound on how far the tool point can be from joint 5's origin (the sum of the
/// constant distances joint 5 -> 6 -> 7 origins -> tool point) [m]. A solver that keeps the
/// target orientation while out of reach places its wrist as near as it can; its tool
/// point is then at most twice this farther from the target than the position-only optimum.
inline double wrist_to_tool_bound_m(const Chain& c) {
  return c.origin(5).translation.norm() + c.origin(6).translation.norm() +
         c.tool().translation.norm();
}

}  // namespace teleop::kinematics::dense_reach

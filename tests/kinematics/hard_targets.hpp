#pragma once
// IK target families on the edges of an arm's workspace, shared by the benchmarks and the
// tests. Every target is the FK pose of a configuration inside the soft limits, so every
// one is reachable by construction; a solver that does not solve one has fallen short.
// Deterministic: fixed seeds, no clocks. The geometry each family needs (the elbow angle
// that straightens the arm, the wrist angle that aligns two wrist axes) is found
// numerically from the chain, so one construction serves every 7-joint arm whose joints 1-3
// are the shoulder, joint 4 the elbow and joints 5-7 the wrist (TIAGo, S-R-S, G1).
// Host-only code: it allocates.

#include <Eigen/LU>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <random>
#include <string_view>
#include <vector>

#include "firmware/kinematics/chain.hpp"
#include "firmware/math/pose.hpp"

namespace teleop::kinematics::hard_targets {

using Joints = std::array<double, 7>;
using Chain = ChainKinematics<double, 7>;

inline constexpr std::size_t kElbow = 3;        ///< the elbow joint (0-based)
inline constexpr std::size_t kWristMiddle = 5;  ///< the wrist joint between the two others
inline constexpr double kPi = 3.14159265358979323846;
/// "Within 1 mm of the reach envelope" [m].
inline constexpr double kEnvelopeBandM = 1e-3;
/// Offsets from exact wrist alignment [rad]: on it and 1e-6 either side.
inline constexpr std::array<double, 3> kWristOffsetsRad{0.0, 1e-6, -1e-6};

/// The families, in the order the benchmarks list them.
enum class Family : std::uint8_t { kBoundary, kSingular, kLimits, kInterior };
inline constexpr std::array<Family, 4> kFamilies{Family::kBoundary, Family::kSingular,
                                                 Family::kLimits, Family::kInterior};

inline const char* family_name(Family f) {
  switch (f) {
    case Family::kBoundary:
      return "boundary";
    case Family::kSingular:
      return "singular";
    case Family::kLimits:
      return "limits";
    case Family::kInterior:
      return "interior";
  }
  return "?";
}

/// A family: the configurations, their FK targets (tool pose in the chain base frame) and
/// which part of the family's construction each came from (an index into part_names).
struct TargetFamily {
  std::vector<Joints> q;
  std::vector<math::Pose<double>> pose;
  std::vector<std::size_t> part;
  std::vector<const char*> part_names;
};

inline Joints lows(const Chain& c) {
  Joints q{};
  for (std::size_t i = 0; i < 7; ++i) {
    q[i] = c.lower(i);
  }
  return q;
}
inline Joints highs(const Chain& c) {
  Joints q{};
  for (std::size_t i = 0; i < 7; ++i) {
    q[i] = c.upper(i);
  }
  return q;
}

/// Uniform in-limit joints.
inline Joints random_joints(const Chain& c, std::mt19937_64& rng) {
  Joints q{};
  for (std::size_t i = 0; i < 7; ++i) {
    q[i] = std::uniform_real_distribution<double>(c.lower(i), c.upper(i))(rng);
  }
  return q;
}

/// Distance [m] from joint 3's origin (on the upper-arm axis) to joint 6's origin (the
/// wrist centre on the forearm axis) with the elbow at q4: it depends on q4 alone, because
/// joints 3 and 5 rotate about axes through these points.
inline double elbow_span_m(const Chain& c, double q4) {
  Joints q{};
  q[kElbow] = q4;
  std::array<math::Pose<double>, 8> f;
  c.frames(q, f);
  return (f[5].translation - f[2].translation).norm();
}

/// Wrist centre (joint 6's origin) in the base frame.
inline math::Vec3<double> wrist_centre(const Chain& c, const Joints& q) {
  std::array<math::Pose<double>, 8> f;
  c.frames(q, f);
  return f[5].translation;
}

/// Golden-section maximum of a unimodal g on [a, b].
template <class G>
double golden_max(G g, double a, double b) {
  const double r = 0.6180339887498949;
  double x1 = b - r * (b - a);
  double x2 = a + r * (b - a);
  double g1 = g(x1);
  double g2 = g(x2);
  for (int k = 0; k < 100; ++k) {
    if (g1 < g2) {
      a = x1;
      x1 = x2;
      g1 = g2;
      x2 = a + r * (b - a);
      g2 = g(x2);
    } else {
      b = x2;
      x2 = x1;
      g2 = g1;
      x1 = b - r * (b - a);
      g1 = g(x1);
    }
  }
  return (a + b) / 2.0;
}

/// The elbow at full stretch: the q4 of maximal elbow_span_m inside the soft limits (the
/// straightening angle when the limits allow it, else the soft limit nearest straight), and
/// the in-limit q4 interval whose span is within kEnvelopeBandM of that maximum.
struct Stretch {
  double q4 = 0.0;           ///< [rad]
  double straight_q4 = 0.0;  ///< the unconstrained straightening angle [rad]
  bool straight_in_limits = false;
  double span_m = 0.0;   ///< elbow_span_m at q4
  double band_lo = 0.0;  ///< [rad] in-limit q4 with span >= span_m - kEnvelopeBandM
  double band_hi = 0.0;
};

inline Stretch elbow_stretch(const Chain& c) {
  const auto span = [&](double x) { return elbow_span_m(c, x); };
  constexpr int kGrid = 3600;
  double best = -kPi;
  for (int k = 0; k <= kGrid; ++k) {
    const double x = -kPi + 2.0 * kPi * k / kGrid;
    if (span(x) > span(best)) {
      best = x;
    }
  }
  Stretch s;
  s.straight_q4 = golden_max(span, best - 2.0 * kPi / kGrid, best + 2.0 * kPi / kGrid);
  const double lo = c.lower(kElbow);
  const double hi = c.upper(kElbow);
  s.straight_in_limits = lo <= s.straight_q4 && s.straight_q4 <= hi;
  s.q4 = s.straight_in_limits ? s.straight_q4 : (span(lo) > span(hi) ? lo : hi);
  s.span_m = span(s.q4);
  // The span falls off monotonically on both sides of the stretch over a band this narrow:
  // bisect each edge of the band, clipped to the limits.
  const auto edge = [&](double inside, double outside) {
    if (span(outside) >= s.span_m - kEnvelopeBandM) {
      return outside;
    }
    for (int k = 0; k < 60; ++k) {
      const double m = (inside + outside) / 2.0;
      (span(m) >= s.span_m - kEnvelopeBandM ? inside : outside) = m;
    }
    return inside;
  };
  s.band_lo = s.q4 <= lo ? lo : edge(s.q4, lo);
  s.band_hi = s.q4 >= hi ? hi : edge(s.q4, hi);
  return s;
}

/// Angle [rad] between the axes of joints 5 and 7 with joint 6 at q6 (other joints 0).
inline double wrist_axis_angle(const Chain& c, double q6) {
  Joints q{};
  q[kWristMiddle] = q6;
  std::array<math::Pose<double>, 8> f;
  c.frames(q, f);
  const math::Vec3<double> a = f[4].rotation * c.axis(4);
  const math::Vec3<double> b = f[6].rotation * c.axis(6);
  return std::atan2(a.cross(b).norm(), std::abs(a.dot(b)));
}

/// The joint-6 angles inside the soft limits at which the axes of joints 5 and 7 are
/// parallel (TIAGo and S-R-S: q6 = 0; G1: wrist pitch +-pi/2). When no such angle lies
/// inside the limits, the soft limit nearest alignment.
inline std::vector<double> wrist_alignments(const Chain& c) {
  const auto angle = [&](double x) { return wrist_axis_angle(c, x); };
  const auto neg = [&](double x) { return -angle(x); };
  constexpr int kGrid = 3600;
  std::vector<double> out;
  const double step = 2.0 * kPi / kGrid;
  for (int k = 0; k < kGrid; ++k) {
    const double x = -kPi + step * k;
    if (angle(x) <= angle(x - step) && angle(x) < angle(x + step)) {
      const double m = golden_max(neg, x - step, x + step);
      if (angle(m) < 1e-9 && c.lower(kWristMiddle) <= m && m <= c.upper(kWristMiddle)) {
        out.push_back(m);
      }
    }
  }
  if (out.empty()) {
    const double lo = c.lower(kWristMiddle);
    const double hi = c.upper(kWristMiddle);
    out.push_back(angle(lo) < angle(hi) ? lo : hi);
  }
  return out;
}

/// Appends q and its target to the part named `part` (added to part_names on first use).
inline void add(TargetFamily& f, const Chain& c, const Joints& q, const char* part) {
  std::size_t i = 0;
  while (i < f.part_names.size() && std::string_view(f.part_names[i]) != part) {
    ++i;
  }
  if (i == f.part_names.size()) {
    f.part_names.push_back(part);
  }
  f.q.push_back(q);
  f.pose.push_back(c.fk(q));
  f.part.push_back(i);
}

/// The direction of the arm's self-motion at q (the 6 x 7 geometric Jacobian's null space,
/// as its generalised cross product: component j = (-1)^j det(J without column j)).
inline Joints self_motion(const Chain& c, const Joints& q) {
  std::array<math::Pose<double>, 8> f;
  c.frames(q, f);
  Eigen::Matrix<double, 6, 7> j;
  for (std::size_t i = 0; i < 7; ++i) {
    const math::Vec3<double> z = f[i].rotation * c.axis(i);
    const auto col = static_cast<Eigen::Index>(i);
    j.block<3, 1>(0, col) = z.cross(f[7].translation - f[i].translation);
    j.block<3, 1>(3, col) = z;
  }
  Joints n{};
  for (std::size_t skip = 0; skip < 7; ++skip) {
    Eigen::Matrix<double, 6, 6> m;
    for (std::size_t i = 0, k = 0; i < 7; ++i) {
      if (i != skip) {
        m.col(static_cast<Eigen::Index>(k++)) = j.col(static_cast<Eigen::Index>(i));
      }
    }
    n[skip] = (skip % 2 == 0 ? 1.0 : -1.0) * m.determinant();
  }
  return n;
}

/// boundary: (a) 2,000 configurations with the elbow within 1 mm of full stretch (a quarter
/// exactly at it, the rest uniform over the band), other joints uniform; (b) far wrist centres
/// at a q1 limit: q1 at each soft limit, the elbow at full stretch, q2 and q3 the point of
/// a 33 x 33 in-limit grid that puts the wrist centre farthest from joint 1's origin (the
/// edge of the q1-limited workspace), 500 wrist orientations each; (c) pinched self-motion:
/// 1,000 configurations with q1 and q3 at soft limits where the self-motion (q1 on TIAGo,
/// the arm angle on S-R-S and G1) would push q1 out of its limit one way and q3 the other,
/// so that locally this is the only feasible q1 / arm angle for the pose.
inline TargetFamily boundary(const Chain& c) {
  TargetFamily f;
  const Stretch s = elbow_stretch(c);
  std::mt19937_64 rng(0xB0DA);
  for (int k = 0; k < 2000; ++k) {
    Joints q = random_joints(c, rng);
    q[kElbow] =
        k % 4 == 0 ? s.q4 : std::uniform_real_distribution<double>(s.band_lo, s.band_hi)(rng);
    add(f, c, q, "stretch_band");
  }
  Joints q0{};
  std::array<math::Pose<double>, 8> frames;
  c.frames(q0, frames);
  const math::Vec3<double> shoulder = frames[0].translation;
  constexpr int kGrid = 33;
  for (const double q1 : {c.lower(0), c.upper(0)}) {
    Joints best{};
    double far = -1.0;
    for (int i = 0; i < kGrid; ++i) {
      for (int j = 0; j < kGrid; ++j) {
        Joints q{};
        q[0] = q1;
        q[1] = c.lower(1) + (c.upper(1) - c.lower(1)) * i / (kGrid - 1);
        q[2] = c.lower(2) + (c.upper(2) - c.lower(2)) * j / (kGrid - 1);
        q[kElbow] = s.q4;
        const double d = (wrist_centre(c, q) - shoulder).norm();
        if (d > far) {
          far = d;
          best = q;
        }
      }
    }
    for (int k = 0; k < 500; ++k) {
      Joints q = random_joints(c, rng);
      for (std::size_t i = 0; i < 4; ++i) {
        q[i] = best[i];
      }
      add(f, c, q, "q1_limit_far");
    }
  }
  int pinched = 0;
  while (pinched < 1000) {
    Joints q = random_joints(c, rng);
    const bool q1_high = std::uniform_int_distribution<int>(0, 1)(rng) == 1;
    const bool q3_high = std::uniform_int_distribution<int>(0, 1)(rng) == 1;
    q[0] = q1_high ? c.upper(0) : c.lower(0);
    q[2] = q3_high ? c.upper(2) : c.lower(2);
    const Joints n = self_motion(c, q);
    double norm = 0.0;
    for (const double x : n) {
      norm = std::max(norm, std::abs(x));
    }
    // Outward components of the self-motion direction at each limit.
    const double out1 = (q1_high ? 1.0 : -1.0) * n[0];
    const double out3 = (q3_high ? 1.0 : -1.0) * n[2];
    if (norm > 0.0 && std::abs(out1) > 1e-3 * norm && std::abs(out3) > 1e-3 * norm &&
        out1 * out3 < 0.0) {
      add(f, c, q, "pinched");
      ++pinched;
    }
  }
  return f;
}

/// singular: (a) joint 6 at each wrist alignment and 1e-6 rad either side of it, with
/// (q5, q7) on a 13 x 13 grid over their soft limits (every split of the aligned rotation
/// the limits allow, and more), for 8 random arm configurations (q1-q4): 4,056 per
/// alignment; (b) the elbow at full stretch, other joints uniform: 1,000.
inline TargetFamily singular(const Chain& c) {
  TargetFamily f;
  std::mt19937_64 rng(0x5106);
  constexpr int kGrid = 13;
  for (const double a : wrist_alignments(c)) {
    for (int arm = 0; arm < 8; ++arm) {
      const Joints base = random_joints(c, rng);
      for (const double off : kWristOffsetsRad) {
        for (int i = 0; i < kGrid; ++i) {
          for (int j = 0; j < kGrid; ++j) {
            Joints q = base;
            q[4] = c.lower(4) + (c.upper(4) - c.lower(4)) * i / (kGrid - 1);
            q[kWristMiddle] = std::clamp(a + off, c.lower(kWristMiddle), c.upper(kWristMiddle));
            q[6] = c.lower(6) + (c.upper(6) - c.lower(6)) * j / (kGrid - 1);
            add(f, c, q, off == 0.0 ? "wrist_aligned" : "wrist_1e-6");
          }
        }
      }
    }
  }
  const Stretch s = elbow_stretch(c);
  for (int k = 0; k < 1000; ++k) {
    Joints q = random_joints(c, rng);
    q[kElbow] = s.q4;
    add(f, c, q, "elbow_straight");
  }
  return f;
}

/// limits: (a) one joint at a soft limit: each joint, each side, 150 configurations with
/// the others uniform (2,100); (b) several at once: 1,000 configurations with a random
/// subset of 2-7 joints at random soft limits; (c) every corner of the soft-limit box (128).
inline TargetFamily limits(const Chain& c) {
  TargetFamily f;
  std::mt19937_64 rng(0x1113);
  const Joints lo = lows(c);
  const Joints hi = highs(c);
  for (std::size_t j = 0; j < 7; ++j) {
    for (int side = 0; side < 2; ++side) {
      for (int k = 0; k < 150; ++k) {
        Joints q = random_joints(c, rng);
        q[j] = side == 0 ? lo[j] : hi[j];
        add(f, c, q, "one");
      }
    }
  }
  for (int k = 0; k < 1000; ++k) {
    Joints q = random_joints(c, rng);
    std::array<std::size_t, 7> order{0, 1, 2, 3, 4, 5, 6};
    std::shuffle(order.begin(), order.end(), rng);
    const int n = std::uniform_int_distribution<int>(2, 7)(rng);
    for (int m = 0; m < n; ++m) {
      const std::size_t j = order[static_cast<std::size_t>(m)];
      q[j] = std::uniform_int_distribution<int>(0, 1)(rng) == 0 ? lo[j] : hi[j];
    }
    add(f, c, q, "several");
  }
  for (unsigned corner = 0; corner < 128U; ++corner) {
    Joints q{};
    for (std::size_t j = 0; j < 7; ++j) {
      q[j] = ((corner >> j) & 1U) != 0U ? hi[j] : lo[j];
    }
    add(f, c, q, "corners");
  }
  return f;
}

/// interior: 10,000 uniform in-limit configurations, the same draws as the cold set of
/// tests/bench/kinematics/bench_targets.hpp (make_targets(arm, false, 101), which draws 7
/// path phases first), so the figures compare with BM_Ik/srs|g1/*/cold.
inline TargetFamily interior(const Chain& c, std::uint64_t seed = 101) {
  TargetFamily f;
  std::mt19937_64 rng(seed);
  for (int i = 0; i < 7; ++i) {
    static_cast<void>(std::uniform_real_distribution<double>(0.0, 2.0 * kPi)(rng));
  }
  for (int k = 0; k < 10000; ++k) {
    add(f, c, random_joints(c, rng), "uniform");
  }
  return f;
}

inline TargetFamily make_family(const Chain& c, Family family) {
  switch (family) {
    case Family::kBoundary:
      return boundary(c);
    case Family::kSingular:
      return singular(c);
    case Family::kLimits:
      return limits(c);
    case Family::kInterior:
      return interior(c);
  }
  return {};
}

/// A hand moving at `speed_mps` sampled at `rate_hz`: the FK poses of a smooth closed
/// joint-space curve inside the soft limits (each joint mid + 0.7 half-range sin of 1-3
/// whole periods), resampled so the tool point moves speed / rate (2 mm at 1 m/s and
/// 500 Hz) between targets; `count` targets at most.
inline TargetFamily hand_path(const Chain& c, double speed_mps = 1.0, double rate_hz = 500.0,
                              int count = 5000) {
  std::mt19937_64 rng(0x9A7B);
  Joints phase{};
  for (double& p : phase) {
    p = std::uniform_real_distribution<double>(0.0, 2.0 * kPi)(rng);
  }
  const auto at = [&](double t) {
    Joints q{};
    for (std::size_t i = 0; i < 7; ++i) {
      const double mid = (c.lower(i) + c.upper(i)) / 2.0;
      const double half = (c.upper(i) - c.lower(i)) / 2.0;
      q[i] = mid + 0.7 * half * std::sin(2.0 * kPi * static_cast<double>(1 + i % 3) * t + phase[i]);
    }
    return q;
  };
  const double step_m = speed_mps / rate_hz;
  TargetFamily f;
  constexpr int kFine = 400000;
  add(f, c, at(0.0), "path");
  math::Vec3<double> last = f.pose.back().translation;
  double travelled = 0.0;
  for (int k = 1; k <= kFine && static_cast<int>(f.q.size()) < count; ++k) {
    const Joints qk = at(static_cast<double>(k) / kFine);
    const math::Vec3<double> p = c.fk(qk).translation;
    travelled += (p - last).norm();
    last = p;
    if (travelled >= step_m) {
      add(f, c, qk, "path");
      travelled = 0.0;
    }
  }
  return f;
}

}  // namespace teleop::kinematics::hard_targets

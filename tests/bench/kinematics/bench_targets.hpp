#pragma once
// The targets every IK benchmark solves, identical for our solvers and KDL: 10,000 random
// in-limit configurations (cold, seed = mid-range joints) and 10,000 points of a smooth
// periodic joint-space path (warm, seed = the previous solution), both as FK targets of the
// exact chain in double. Host-only code: it may allocate and read clocks.

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <random>
#include <vector>

#include "firmware/kinematics/chain.hpp"
#include "firmware/math/rotation.hpp"
#include "firmware/robots/robot_spec.hpp"

namespace teleop::bench {

inline constexpr int kTargets = 10000;
/// A solve counts when both errors are within this (TRAC-IK's own tests use 1e-5).
inline constexpr double kSolveTolerance = 1e-5;

struct TargetSet {
  std::vector<std::array<double, 7>> q;  ///< the configurations the targets come from
  std::vector<math::Pose<double>> pose;  ///< their FK targets
  std::array<double, 7> cold_seed{};     ///< mid-range joints
};

inline TargetSet make_targets(const robots::ArmSpec& arm, bool path, std::uint64_t seed) {
  const kinematics::ChainKinematics<double, 7> c(arm);
  TargetSet t;
  std::mt19937_64 rng(seed);
  std::array<double, 7> phase{};
  std::array<double, 7> freq{};
  for (std::size_t i = 0; i < 7; ++i) {
    t.cold_seed[i] = (c.lower(i) + c.upper(i)) / 2.0;
    phase[i] = std::uniform_real_distribution<double>(0.0, 6.283185307179586)(rng);
    freq[i] = static_cast<double>(1 + static_cast<int>(i % 3));  // whole periods: closes
  }
  for (int k = 0; k < kTargets; ++k) {
    std::array<double, 7> q{};
    for (std::size_t i = 0; i < 7; ++i) {
      const double mid = (c.lower(i) + c.upper(i)) / 2.0;
      const double half = (c.upper(i) - c.lower(i)) / 2.0;
      if (path) {
        // 80% of the range, 1-3 periods over the 10,000 points: steps of a few mrad.
        const double s = 6.283185307179586 * freq[i] * k / kTargets + phase[i];
        q[i] = mid + 0.8 * half * std::sin(s);
      } else {
        q[i] = std::uniform_real_distribution<double>(c.lower(i), c.upper(i))(rng);
      }
    }
    t.q.push_back(q);
    t.pose.push_back(c.fk(q));
  }
  return t;
}

/// Solve-rate and error bookkeeping shared by every benchmark.
struct Tally {
  int solves = 0;
  int solved = 0;
  double max_error_m = 0.0;
  std::vector<double> times_us;

  void add(double position_error_m, double orientation_error_rad) {
    ++solves;
    if (position_error_m <= kSolveTolerance && orientation_error_rad <= kSolveTolerance) {
      ++solved;
    }
    max_error_m = std::max(max_error_m, position_error_m);
  }
  double median_us() {
    if (times_us.empty()) {
      return 0.0;
    }
    std::nth_element(times_us.begin(), times_us.begin() + static_cast<long>(times_us.size() / 2),
                     times_us.end());
    return times_us[times_us.size() / 2];
  }
};

using Clock = std::chrono::steady_clock;
inline double micros(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double, std::micro>(b - a).count();
}

}  // namespace teleop::bench

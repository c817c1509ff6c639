#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "tests/control/control_fixture.hpp"
#include "tests/support/clear_scan.hpp"

namespace teleop::control {
namespace {

using testing::Loop;

/// Random operator input, including invalid values, jumps, frozen sequences and device
/// switches. Fixed seed: the run is the same every time.
class Fuzzer {
 public:
  explicit Fuzzer(unsigned seed) : rng_(seed) {}

  void perturb(io::OperatorInput<double>& in) {
    if (chance(0.98)) ++in.sequence;  // 2% of ticks repeat the sample; runs of them happen
    if (chance(0.001)) freeze_ = static_cast<int>(uniform(0, 120));
    if (freeze_ > 0) {
      --freeze_;
      --in.sequence;
    }
    if (chance(0.001)) {
      in.device = in.device == io::InputDevice::kQuest3 ? io::InputDevice::kViveWand
                                                        : io::InputDevice::kQuest3;
    }
    pose(in.head);
    for (auto& h : in.hands) {
      pose(h.pose);
      if (chance(0.01)) h.grip = chance(0.5) ? 1.0 : uniform(0, 1);
      if (chance(0.01)) h.grip = 0.0;
      if (chance(0.02)) h.trigger = uniform(0, 1);
      if (chance(0.005)) h.menu = !h.menu;
      if (chance(0.02)) h.pad = {uniform(-1, 1), uniform(-1, 1)};
      if (chance(0.02)) h.pad_pressed = !h.pad_pressed;
      if (chance(0.0005)) h.grip = bad();
      if (chance(0.0005)) h.trigger = bad();
      if (chance(0.0005)) h.pad[0] = bad();
      if (chance(0.0005)) h.pad[1] = uniform(-5, 5);
      if (!std::isfinite(h.grip) && chance(0.2)) h.grip = 0.0;
      if (!std::isfinite(h.trigger) && chance(0.2)) h.trigger = 0.0;
      if ((!std::isfinite(h.pad[0]) || std::abs(h.pad[1]) > 1) && chance(0.2)) h.pad = {};
    }
  }

 private:
  bool chance(double p) { return std::uniform_real_distribution<double>(0, 1)(rng_) < p; }
  double uniform(double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng_); }
  double bad() {
    const double v[3] = {std::numeric_limits<double>::quiet_NaN(),
                         std::numeric_limits<double>::infinity(),
                         -std::numeric_limits<double>::infinity()};
    return v[std::uniform_int_distribution<int>(0, 2)(rng_)];
  }
  void pose(io::TrackedPose<double>& t) {
    auto& p = t.pose.position_m;
    auto& q = t.pose.orientation_wxyz;
    for (auto& c : p) c += uniform(-0.002, 0.002);
    // Keep the hands near the body so that the arms do real work.
    p[0] = std::clamp(p[0], -0.6, 0.6);
    p[1] = std::clamp(p[1], 0.6, 1.8);
    p[2] = std::clamp(p[2], -0.8, 0.1);
    for (auto& c : q) c += uniform(-0.01, 0.01);
    const double n = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    for (auto& c : q) c /= n;
    if (chance(0.0005)) p[static_cast<std::size_t>(uniform(0, 2.99))] += uniform(-1, 1);  // jump
    if (chance(0.0005)) p[1] = bad();
    if (chance(0.0005)) q[0] = bad();
    if (chance(0.0005)) q[0] *= 1.5;       // non-unit
    if (!std::isfinite(p[1])) p[1] = 1.2;  // (the bad value lasts one sample)
    if (chance(0.002)) t.tracked = !t.tracked;
    if (!t.tracked && chance(0.01)) t.tracked = true;
  }

  std::mt19937 rng_;
  int freeze_ = 0;
};

/// Random scans: open space, a wall or a corner at random directions and distances around
/// the guard distance, or none at all; each a new scan.
class ScanFuzzer {
 public:
  explicit ScanFuzzer(unsigned seed) : rng_(seed) {}

  void next(io::RangeScan<double>& scan) {
    const std::uint32_t seq = scan.sequence + 1U;
    test_support::fill_clear_scan(scan);
    scan.sequence = seq;
    const int kind = std::uniform_int_distribution<int>(0, 5)(rng_);
    if (kind == 0) {
      scan.count = 0;  // no scan
      return;
    }
    const int walls = kind == 1 ? 0 : (kind < 4 ? 1 : 2);
    const double first = uniform(-3.2, 3.2);
    for (int w = 0; w < walls; ++w) {
      const double normal = first + (w == 0 ? 0.0 : uniform(1.0, 2.2));
      const double dist = uniform(0.3, 0.8);
      for (std::size_t k = 0; k < scan.count; ++k) {
        const double a = scan.angle_min_rad + static_cast<double>(k) * scan.angle_increment_rad;
        const double c = std::cos(a - normal);
        if (c > 1e-3) scan.ranges_m[k] = std::min(scan.ranges_m[k], dist / c);
      }
    }
  }

 private:
  double uniform(double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng_); }
  std::mt19937 rng_;
};

/// Random e-stops: the packet now and then; and, once one is released, sometimes the
/// operator's confirmation (both triggers released, then held for longer than the confirm
/// time), so that the run does not stay stopped for good.
class EstopFuzzer {
 public:
  explicit EstopFuzzer(unsigned seed) : rng_(seed) {}

  void perturb(io::OperatorInput<double>& in, io::EstopState state) {
    if (chance(0.0003)) in.estop = true;
    if (in.estop && chance(0.01)) in.estop = false;
    if (confirm_ == 0 && state == io::EstopState::kReleased && chance(0.002)) confirm_ = 560;
    if (confirm_ > 0) {
      const double v = confirm_ > 540 ? 0.0 : 1.0;
      in.hands[0].trigger = v;
      in.hands[1].trigger = v;
      --confirm_;
    }
  }

 private:
  bool chance(double p) { return std::uniform_real_distribution<double>(0, 1)(rng_) < p; }
  std::mt19937 rng_;
  int confirm_ = 0;
};

/// Runs `ticks` fuzzed ticks of Core<double, Profile> and counts commands outside the limits:
/// the hard caps, the LiDAR guard (no translation toward a mini-map return inside the guard
/// distance, none without a scan) and the e-stop (while stopped: arms, head, torso and
/// grippers hold, the arms are paused, no base axis speeds up).
template <class Profile>
long violations_in(long ticks, unsigned seed) {
  Loop<double, Profile> loop(Profile::kSpec.torso.has_lift ? 0.1 : 0.0);
  Fuzzer fuzz(seed);
  ScanFuzzer scans(seed + 1U);
  EstopFuzzer estops(seed + 2U);
  const double reach =
      Profile::kSpec.base.footprint_radius_m + Profile::kDefaultParams.guard_distance_m;
  std::uint64_t stopped_ticks = 0;
  std::uint64_t guarded_ticks = 0;
  const robots::RobotSpec& spec = Profile::kSpec;
  const auto& p = Profile::kDefaultParams;
  const double dt = 1.0 / p.tick_rate_hz;
  const double eps = 1e-12;
  io::Command<double> prev = loop.tick().command;
  long violations = 0;
  for (long k = 0; k < ticks && violations < 10; ++k) {
    fuzz.perturb(loop.in);
    estops.perturb(loop.in, loop.last.status.estop);
    if (k % 499 == 0) scans.next(loop.state.scan);
    if (k % 997 == 0) {
      loop.state.scan.sequence++;
      loop.state.scan.count = static_cast<std::uint16_t>(k % 361);
      loop.state.scan.ranges_m[static_cast<std::size_t>(k % 360)] =
          (k % 3 == 0) ? std::numeric_limits<double>::quiet_NaN()
                       : 0.05 * static_cast<double>(k % 40);
      loop.state.scan.angle_increment_rad =
          (k % 5 == 0) ? std::numeric_limits<double>::quiet_NaN() : 0.0174;
    }
    --loop.in.sequence;  // Loop::tick adds one
    const Output<double> out = loop.tick();
    const io::Command<double>& c = out.command;
    bool ok = true;
    // The guard: nothing toward a close return; nothing at all without a scan.
    const io::MiniMap<double>& mm = out.status.minimap;
    if (mm.proximity == io::Proximity::kNoScan) {
      ok = ok && c.base.vx_mps == 0.0 && c.base.vy_mps == 0.0;
    }
    for (std::size_t i = 0; i < mm.count; ++i) {
      const auto& ret = mm.points_m[i];
      if (std::hypot(ret[0], ret[1]) < reach) {
        ok = ok && c.base.vx_mps * ret[0] + c.base.vy_mps * ret[1] <= 1e-12;
      }
    }
    guarded_ticks += out.status.guard_active ? 1U : 0U;
    // The e-stop: everything holds, the arms are paused, the base only slows.
    if (out.status.estop != io::EstopState::kClear) {
      ++stopped_ticks;
      ok = ok && c.arm_q_rad == prev.arm_q_rad && c.head_pan_tilt_rad == prev.head_pan_tilt_rad &&
           c.torso_lift_m == prev.torso_lift_m && c.gripper_closed == prev.gripper_closed &&
           !out.status.arms[0].engaged && !out.status.arms[1].engaged &&
           std::abs(c.base.vx_mps) <= std::abs(prev.base.vx_mps) &&
           std::abs(c.base.vy_mps) <= std::abs(prev.base.vy_mps) &&
           std::abs(c.base.wz_radps) <= std::abs(prev.base.wz_radps);
    }
    for (std::size_t i = 0; i < 2; ++i) {
      const auto& chain = loop.core.arm(i).ik().chain();
      for (std::size_t j = 0; j < 7; ++j) {
        const double q = c.arm_q_rad[i][j];
        const double v = spec.arms[i].joints[j].max_velocity_radps *
                         std::max(p.arm_velocity_scale, p.home_velocity_scale);
        ok = ok && std::isfinite(q) && q >= chain.lower(j) && q <= chain.upper(j) &&
             std::abs(q - prev.arm_q_rad[i][j]) <= v * dt + eps;
      }
    }
    const double hs = spec.head.max_velocity_radps * dt + eps;
    ok = ok && std::isfinite(c.head_pan_tilt_rad[0]) && std::isfinite(c.head_pan_tilt_rad[1]) &&
         c.head_pan_tilt_rad[0] >= spec.head.pan_lower_rad &&
         c.head_pan_tilt_rad[0] <= spec.head.pan_upper_rad &&
         c.head_pan_tilt_rad[1] >= spec.head.tilt_lower_rad &&
         c.head_pan_tilt_rad[1] <= spec.head.tilt_upper_rad &&
         std::abs(c.head_pan_tilt_rad[0] - prev.head_pan_tilt_rad[0]) <= hs &&
         std::abs(c.head_pan_tilt_rad[1] - prev.head_pan_tilt_rad[1]) <= hs;
    ok = ok && std::isfinite(c.torso_lift_m) && c.torso_lift_m >= spec.torso.lift_min_m &&
         c.torso_lift_m <= spec.torso.lift_max_m &&
         std::abs(c.torso_lift_m - prev.torso_lift_m) <= spec.torso.max_speed_mps * dt + eps;
    const auto& b = c.base;
    const auto grow = [](double now, double before) {
      return (now * before < 0.0) ? std::abs(now) : std::abs(now) - std::abs(before);
    };
    ok = ok && std::isfinite(b.vx_mps) && std::isfinite(b.vy_mps) && std::isfinite(b.wz_radps) &&
         std::abs(b.vx_mps) <= std::min(p.base_max_linear_mps, spec.base.max_vx_mps) + eps &&
         std::abs(b.vy_mps) <= std::min(p.base_max_linear_mps, spec.base.max_vy_mps) + eps &&
         std::abs(b.wz_radps) <= std::min(p.base_max_yaw_radps, spec.base.max_wz_radps) + eps &&
         grow(b.vx_mps, prev.base.vx_mps) <= spec.base.max_accel_mps2 * dt + eps &&
         grow(b.vy_mps, prev.base.vy_mps) <= spec.base.max_accel_mps2 * dt + eps &&
         grow(b.wz_radps, prev.base.wz_radps) <= spec.base.max_accel_wz_radps2 * dt + eps;
    if (!ok) {
      ++violations;
      ADD_FAILURE() << "tick " << k << " command outside the limits";
    }
    prev = c;
  }
  // The run exercised what it checks.
  EXPECT_GT(stopped_ticks, static_cast<std::uint64_t>(ticks / 100));
  EXPECT_GT(guarded_ticks, static_cast<std::uint64_t>(ticks / 1000));
  EXPECT_LT(stopped_ticks, static_cast<std::uint64_t>(ticks * 9 / 10));
  return violations;
}

TEST(Property, RandomAndInvalidInputNeverGivesACommandOutsideTheLimits) {
  const long ticks = testing::scaled(1000000);
  EXPECT_EQ(violations_in<profiles::TiagoProfile>(ticks, 20251213), 0);
  RecordProperty("ticks", static_cast<int>(ticks));
}

TEST(Property, OtherProfilesStayInsideTheirLimits) {
  const long ticks = testing::scaled(100000);
  EXPECT_EQ(violations_in<profiles::G1Profile>(ticks, 7), 0);
  EXPECT_EQ(violations_in<profiles::SrsProfile>(ticks, 11), 0);
}

}  // namespace
}  // namespace teleop::control

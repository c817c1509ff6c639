#pragma once
// The study's measures, accumulated online from one io::TickRecord per tick: bounded work
// and fixed memory per tick, no log kept. Time is ticks times the fixed period given at
// construction. Definitions: docs/measures.md; the result and its table: measure_table.hpp.

#include <cstddef>
#include <cstdint>

#include "firmware/io/status.hpp"
#include "firmware/io/tick_record.hpp"
#include "firmware/math/scalar.hpp"
#include "firmware/measures/measure_table.hpp"

namespace teleop::measures {

/// Parameters of the measures that are not in the tick record.
struct MeasuresParams {
  /// A tick is near an obstacle when min_obstacle_m is below this [m] (the paper's 0.1 m).
  double near_obstacle_m = 0.1;
};

/// Accumulates Measures from tick records. Feed every tick, in order, with add(); read the
/// figures at any time with result(). Records are counted, not their tick indices, so a
/// gap in TickRecord::tick is not filled in.
template <class S>
class MeasuresAccumulator {
 public:
  /// `period_s`: the fixed tick period [s] (> 0).
  explicit MeasuresAccumulator(S period_s, MeasuresParams params = {}) noexcept
      : period_s_(math::to_double(period_s)),
        near_m_(math::from_double<S>(params.near_obstacle_m)) {}

  /// Forgets every record.
  void reset() noexcept {
    const double period = period_s_;
    const S near = near_m_;
    *this = MeasuresAccumulator(S(0));
    period_s_ = period;
    near_m_ = near;
  }

  /// Adds one tick.
  void add(const io::TickRecord<S>& r) noexcept {
    ++ticks_;
    const std::uint32_t a = r.active;
    const bool head = (a & io::kActiveHead) != 0;
    const bool torso = (a & io::kActiveTorso) != 0;
    const bool left = (a & io::kActiveLeftArm) != 0;
    const bool right = (a & io::kActiveRightArm) != 0;
    const bool arm = left || right;
    const bool base = (a & io::kActiveBase) != 0;
    const bool any = head || torso || arm || base;

    head_ += count_if(head);
    torso_ += count_if(torso);
    left_ += count_if(left);
    right_ += count_if(right);
    any_arm_ += count_if(arm);
    base_ += count_if(base);
    any_ += count_if(any);

    const bool head_arm = head && arm;
    const bool head_base = head && base;
    const bool torso_arm = torso && arm;
    const bool base_arm = base && arm;
    head_arm_ += count_if(head_arm);
    head_base_ += count_if(head_base);
    torso_arm_ += count_if(torso_arm);
    base_arm_ += count_if(base_arm);
    bimanual_ += count_if(left && right);
    coordinated_ += count_if(head_arm || head_base || torso_arm || base_arm);

    if (!any) {
      ++idle_;
      if (idle_run_ == 0) {
        ++idle_episodes_;
      }
      ++idle_run_;
      idle_longest_ = idle_run_ > idle_longest_ ? idle_run_ : idle_longest_;
    } else {
      idle_run_ = 0;
    }

    const bool lost = (r.input_flags & io::kInputLost) != 0;
    input_lost_ += count_if(lost);
    if (!lost) {
      for (std::size_t side = 0; side < 2; ++side) {
        add_speed(r.hand_speed_mps[side], r.engaged[side]);
      }
    }

    // A NaN distance or a negative one (no scan) compares false: not near.
    const bool near = r.min_obstacle_m >= S(0) && r.min_obstacle_m < near_m_;
    if (near) {
      ++near_;
      if (!was_near_) {
        ++near_episodes_;
      }
    }
    was_near_ = near;

    const std::uint32_t l = r.limits_hit;
    const bool left_ext = (l & io::kLimitLeftArmExtension) != 0;
    const bool right_ext = (l & io::kLimitRightArmExtension) != 0;
    left_ext_ += count_if(left_ext);
    right_ext_ += count_if(right_ext);
    any_ext_ += count_if(left_ext || right_ext);
    head_pan_ += count_if((l & io::kLimitHeadPan) != 0);
    head_tilt_ += count_if((l & io::kLimitHeadTilt) != 0);
    damping_ += count_if(r.damping_active);
  }

  /// Every figure so far. Empty run: all zero.
  Measures result() const noexcept {
    Measures m;
    m.ticks = ticks_;
    m.run_s = seconds(ticks_);
    m.head_active_s = seconds(head_);
    m.torso_active_s = seconds(torso_);
    m.left_arm_active_s = seconds(left_);
    m.right_arm_active_s = seconds(right_);
    m.any_arm_active_s = seconds(any_arm_);
    m.base_active_s = seconds(base_);
    m.any_active_s = seconds(any_);
    m.head_arm_s = seconds(head_arm_);
    m.head_base_s = seconds(head_base_);
    m.torso_arm_s = seconds(torso_arm_);
    m.base_arm_s = seconds(base_arm_);
    m.bimanual_s = seconds(bimanual_);
    m.coordinated_s = seconds(coordinated_);
    m.discontinuation_s = seconds(idle_);
    m.discontinuation_episodes = idle_episodes_;
    m.discontinuation_longest_s = seconds(idle_longest_);
    m.input_speed_mean_mps = speed_samples_ > 0 ? speed_sum_ / speed_samples_ : 0.0;
    m.input_speed_max_mps = speed_max_;
    m.input_speed_engaged_mean_mps =
        engaged_samples_ > 0 ? engaged_speed_sum_ / engaged_samples_ : 0.0;
    m.near_obstacle_ticks = near_;
    m.near_obstacle_s = seconds(near_);
    m.near_obstacle_episodes = near_episodes_;
    m.left_arm_length_limit_s = seconds(left_ext_);
    m.right_arm_length_limit_s = seconds(right_ext_);
    m.arm_length_limit_s = seconds(any_ext_);
    m.head_pan_limit_s = seconds(head_pan_);
    m.head_tilt_limit_s = seconds(head_tilt_);
    m.damping_s = seconds(damping_);
    m.input_lost_s = seconds(input_lost_);
    return m;
  }

  /// The tick period [s] this accumulator converts ticks with.
  double period_s() const noexcept { return period_s_; }

 private:
  static constexpr std::uint32_t count_if(bool b) noexcept { return b ? 1U : 0U; }

  double seconds(std::uint32_t ticks) const noexcept {
    return static_cast<double>(ticks) * period_s_;
  }

  // Speeds are summed in double: 10^5..10^7 samples would lose a float's precision and
  // overflow a Q16.16; one double add per hand and tick is cheap even in software.
  void add_speed(S speed_mps, bool engaged) noexcept {
    if (!math::isfinite(speed_mps) || speed_mps < S(0)) {
      return;  // an invalid sample says nothing about the operator
    }
    const double v = math::to_double(speed_mps);
    speed_sum_ += v;
    ++speed_samples_;
    speed_max_ = v > speed_max_ ? v : speed_max_;
    if (engaged) {
      engaged_speed_sum_ += v;
      ++engaged_samples_;
    }
  }

  double period_s_;
  S near_m_;

  std::uint32_t ticks_ = 0;
  std::uint32_t head_ = 0, torso_ = 0, left_ = 0, right_ = 0, any_arm_ = 0, base_ = 0, any_ = 0;
  std::uint32_t head_arm_ = 0, head_base_ = 0, torso_arm_ = 0, base_arm_ = 0, bimanual_ = 0;
  std::uint32_t coordinated_ = 0;
  std::uint32_t idle_ = 0, idle_episodes_ = 0, idle_run_ = 0, idle_longest_ = 0;
  std::uint32_t input_lost_ = 0;
  double speed_sum_ = 0.0, speed_max_ = 0.0, engaged_speed_sum_ = 0.0;
  std::uint32_t speed_samples_ = 0, engaged_samples_ = 0;
  std::uint32_t near_ = 0, near_episodes_ = 0;
  bool was_near_ = false;
  std::uint32_t left_ext_ = 0, right_ext_ = 0, any_ext_ = 0, head_pan_ = 0, head_tilt_ = 0;
  std::uint32_t damping_ = 0;
};

}  // namespace teleop::measures

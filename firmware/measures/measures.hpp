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
#include "firmware/measures/pause_bridge.hpp"

namespace teleop::measures {

/// Parameters of the measures that are not in the tick record.
struct MeasuresParams {
  /// A tick is near an obstacle when min_obstacle_m is below this [m] (the paper's 0.1 m).
  double near_obstacle_m = 0.1;
  /// The shortest pause that is a person's pause [s]: a component inactive for less than
  /// this between two of its active ticks stays active, and flags raised again within it
  /// continue their episode (docs/measures.md). 0: tick by tick.
  double min_pause_s = 0.25;
};

/// The pause bridge's delay capacity [ticks]: min_pause_s up to 1 s at 500 Hz.
inline constexpr std::size_t kMaxPauseTicks = 512;

/// The longest gap [ticks] shorter than `min_pause_s` at `period_s`, within the capacity.
constexpr std::size_t pause_gap_ticks(double min_pause_s, double period_s) noexcept {
  if (!(min_pause_s > 0.0) || !(period_s > 0.0)) {
    return 0;
  }
  std::size_t g = 0;
  while (g < kMaxPauseTicks && static_cast<double>(g + 1) * period_s < min_pause_s) {
    ++g;
  }
  return g;
}

/// Accumulates Measures from tick records. Feed every tick, in order, with add(); read the
/// figures at any time with result(). Records are counted, not their tick indices, so a
/// gap in TickRecord::tick is not filled in.
template <class S>
class MeasuresAccumulator {
 public:
  /// `period_s`: the fixed tick period [s] (> 0).
  explicit MeasuresAccumulator(S period_s, MeasuresParams params = {}) noexcept
      : MeasuresAccumulator(math::to_double(period_s), params, InDouble{}) {}

  /// Forgets every record.
  void reset() noexcept { *this = MeasuresAccumulator(period_s_, params_, InDouble{}); }

  /// Adds one tick.
  void add(const io::TickRecord<S>& r) noexcept {
    ++ticks_;
    bridge_.push(static_cast<std::uint8_t>(r.active & 0x1FU),
                 [this](std::uint8_t bits) { add_activity(bits); });

    const bool lost = (r.input_flags & io::kInputLost) != 0;
    input_lost_ += count_if(lost);
    if (!lost) {
      for (std::size_t side = 0; side < 2; ++side) {
        add_speed(r.hand_speed_mps[side], r.engaged[side]);
      }
    }

    // A NaN distance or a negative one (no scan) compares false: not near.
    const bool near = r.min_obstacle_m >= S(0) && r.min_obstacle_m < near_m_;
    near_ += count_if(near);
    near_episodes_.add(near);

    const std::uint32_t l = r.limits_hit;
    const bool left_ext = (l & io::kLimitLeftArmExtension) != 0;
    const bool right_ext = (l & io::kLimitRightArmExtension) != 0;
    const bool head_pan = (l & io::kLimitHeadPan) != 0;
    left_ext_ += count_if(left_ext);
    right_ext_ += count_if(right_ext);
    any_ext_ += count_if(left_ext || right_ext);
    left_ext_episodes_.add(left_ext);
    right_ext_episodes_.add(right_ext);
    any_ext_episodes_.add(left_ext || right_ext);
    head_pan_ += count_if(head_pan);
    head_pan_episodes_.add(head_pan);
    head_tilt_ += count_if((l & io::kLimitHeadTilt) != 0);
    damping_ += count_if(r.damping_active);
  }

  /// Every figure so far. Empty run: all zero.
  /// The last min_pause_s of activity is still open to gap filling: result() releases it
  /// from a copy, as if the run ended here, and leaves this accumulator running.
  Measures result() const noexcept {
    MeasuresAccumulator done = *this;
    done.bridge_.flush([&done](std::uint8_t bits) { done.add_activity(bits); });
    return done.figures();
  }

  /// The tick period [s] this accumulator converts ticks with.
  double period_s() const noexcept { return period_s_; }

  /// The longest gap [ticks] that activity bridges (min_pause_s at this period).
  std::size_t pause_gap_ticks() const noexcept { return bridge_.max_gap_ticks(); }

 private:
  // The period as the double it is reported in (a Q16.16 one is already rounded).
  struct InDouble {};
  MeasuresAccumulator(double period_s, MeasuresParams params, InDouble /*tag*/) noexcept
      : params_(params),
        period_s_(period_s),
        near_m_(math::from_double<S>(params.near_obstacle_m)),
        bridge_(measures::pause_gap_ticks(params.min_pause_s, period_s)),
        left_ext_episodes_(gap32()),
        right_ext_episodes_(gap32()),
        any_ext_episodes_(gap32()),
        head_pan_episodes_(gap32()),
        near_episodes_(gap32()) {}

  static constexpr std::uint32_t count_if(bool b) noexcept { return b ? 1U : 0U; }

  std::uint32_t gap32() const noexcept {
    return static_cast<std::uint32_t>(measures::pause_gap_ticks(params_.min_pause_s, period_s_));
  }

  // One tick of person-scale activity, released by the bridge in tick order.
  void add_activity(std::uint8_t a) noexcept {
    const bool head = (a & io::kActiveHead) != 0;
    const bool torso = (a & io::kActiveTorso) != 0;
    const bool left = (a & io::kActiveLeftArm) != 0;
    const bool right = (a & io::kActiveRightArm) != 0;
    const bool arm = left || right;
    const bool base = (a & io::kActiveBase) != 0;
    // In control: some component active, or switching between components within the pause.
    const bool any = (a & PauseBridge<kMaxPauseTicks>::kAny) != 0;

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
    any_pair_ += count_if(head_arm || head_base || torso_arm || base_arm);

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
  }

  Measures figures() const noexcept {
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
    // The paper: "we averaged the time spent on head-arm, torso-arm, and base-arm".
    m.coordinated_s = (m.head_arm_s + m.torso_arm_s + m.base_arm_s) / 3.0;
    m.coordinated_any_pair_s = seconds(any_pair_);
    m.discontinuation_s = seconds(idle_);
    m.discontinuation_episodes = idle_episodes_;
    m.discontinuation_longest_s = seconds(idle_longest_);
    m.input_speed_mean_mps = speed_samples_ > 0 ? speed_sum_ / speed_samples_ : 0.0;
    m.input_speed_max_mps = speed_max_;
    m.input_speed_engaged_mean_mps =
        engaged_samples_ > 0 ? engaged_speed_sum_ / engaged_samples_ : 0.0;
    m.near_obstacle_ticks = near_;
    m.near_obstacle_s = seconds(near_);
    m.near_obstacle_episodes = near_episodes_.episodes();
    m.left_arm_length_limit_s = seconds(left_ext_);
    m.right_arm_length_limit_s = seconds(right_ext_);
    m.arm_length_limit_s = seconds(any_ext_);
    m.left_arm_length_limit_episodes = left_ext_episodes_.episodes();
    m.right_arm_length_limit_episodes = right_ext_episodes_.episodes();
    m.arm_length_limit_episodes = any_ext_episodes_.episodes();
    m.arm_length_limit_per_min = m.run_s > 0.0 ? 60.0 * m.arm_length_limit_episodes / m.run_s : 0.0;
    m.head_pan_limit_s = seconds(head_pan_);
    m.head_pan_limit_episodes = head_pan_episodes_.episodes();
    m.head_tilt_limit_s = seconds(head_tilt_);
    m.damping_s = seconds(damping_);
    m.input_lost_s = seconds(input_lost_);
    return m;
  }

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

  MeasuresParams params_;
  double period_s_;
  S near_m_;
  PauseBridge<kMaxPauseTicks> bridge_;

  std::uint32_t ticks_ = 0;
  std::uint32_t head_ = 0, torso_ = 0, left_ = 0, right_ = 0, any_arm_ = 0, base_ = 0, any_ = 0;
  std::uint32_t head_arm_ = 0, head_base_ = 0, torso_arm_ = 0, base_arm_ = 0, bimanual_ = 0;
  std::uint32_t any_pair_ = 0;
  std::uint32_t idle_ = 0, idle_episodes_ = 0, idle_run_ = 0, idle_longest_ = 0;
  std::uint32_t input_lost_ = 0;
  double speed_sum_ = 0.0, speed_max_ = 0.0, engaged_speed_sum_ = 0.0;
  std::uint32_t speed_samples_ = 0, engaged_samples_ = 0;
  std::uint32_t near_ = 0;
  std::uint32_t left_ext_ = 0, right_ext_ = 0, any_ext_ = 0, head_pan_ = 0, head_tilt_ = 0;
  EpisodeCounter left_ext_episodes_, right_ext_episodes_, any_ext_episodes_;
  EpisodeCounter head_pan_episodes_, near_episodes_;
  std::uint32_t damping_ = 0;
};

}  // namespace teleop::measures

#pragma once
// Every parameter of the loop, declared once: name, unit, allowed range and a one-line
// reason, with its accessors (in the style of Crazyflie's PARAM tables and PX4's parameter
// metadata). Validation, the text form (`name = value`, control_param_text.hpp), the
// `--list-params` listing and the parameter table in docs/control-loop.md all come from
// kControlParamTable; a test fails when the doc and the table differ.

#include <array>
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "firmware/control/control_params.hpp"

namespace teleop::control {

enum class ParamType : std::uint8_t { kDouble, kInt, kBool, kEnum };

/// One parameter. Its value is read and written as a double (exact for every int, bool and
/// enum value in range); the range is inclusive.
struct ParamInfo {
  std::string_view name;  ///< as written in a parameters file (dots for groups)
  std::string_view unit;  ///< SI unit, or "-" for a ratio or a count
  ParamType type;
  double min, max;                          ///< allowed range (enums: 0 .. choices - 1)
  std::array<std::string_view, 2> choices;  ///< an enum's value names, by value
  std::string_view reason;                  ///< why it exists, one line
  double (*get)(const ControlParams&) noexcept;
  void (*set)(ControlParams&, double) noexcept;
};

// The entry macros name each field once; #field is its parameter name.
#define TELEOP_PARAM_D(field, unit, lo, hi, why)                                        \
  ParamInfo {                                                                           \
#field, unit, ParamType::kDouble, lo, hi,                                           \
        {}, why,                                                                        \
         [](const ControlParams&                                                        \
                p) noexcept { return p.field; }, [](ControlParams & p,                  \
                                                    double v) noexcept { p.field = v; } \
  }
#define TELEOP_PARAM_I(field, unit, lo, hi, why)                                         \
  ParamInfo {                                                                            \
#field, unit, ParamType::kInt, lo, hi, {}, why,                                        \
        [](const ControlParams& p) noexcept { return static_cast<double>(p.field); },      \
        [](ControlParams& p, double v) noexcept { p.field = static_cast<int>(v); } \
  }
#define TELEOP_PARAM_B(field, why)                                                                   \
  ParamInfo {                                                                                        \
#field, "-", ParamType::kBool, 0.0, 1.0,                                                         \
        {}, why,                                                                                     \
         [](const ControlParams&                                                                     \
                p) noexcept { return p.field ? 1.0 : 0.0; },                                         \
                                                          [](ControlParams & p,                      \
                                                             double                                  \
                                                                 v) noexcept { p.field = v != 0.0; } \
  }
#define TELEOP_PARAM_E(field, type, name0, name1, why)                                   \
  ParamInfo {                                                                            \
#field, "-", ParamType::kEnum, 0.0, 1.0, {name0, name1}, why,                          \
        [](const ControlParams& p) noexcept { return static_cast<double>(p.field); },      \
        [](ControlParams& p, double v) noexcept {                                          \
          p.field = static_cast<type>(static_cast<std::uint8_t>(v));                       \
        } \
  }

inline constexpr std::array kControlParamTable{
    TELEOP_PARAM_D(
        tick_rate_hz, "Hz", 50.0, 2000.0,
        "one 2 ms tick is below perception and fits a Cortex-M; the paper leaves it open"),
    TELEOP_PARAM_D(analog_press_on, "-", 0.05, 0.95,
                   "Quest analog grip/trigger pressed above this; the 0.2 band stops a resting "
                   "finger chattering"),
    TELEOP_PARAM_D(analog_press_off, "-", 0.05, 0.95,
                   "Quest analog grip/trigger released below this (the band's lower edge)"),
    TELEOP_PARAM_D(stick_press_on, "-", 0.05, 0.95,
                   "Quest thumbstick deflection that counts as the Vive pad's click (torso, yaw)"),
    TELEOP_PARAM_D(stick_press_off, "-", 0.05, 0.95,
                   "Quest thumbstick press released below this deflection (hysteresis)"),
    TELEOP_PARAM_D(binary_threshold, "-", 0.01, 0.99,
                   "Vive grip/trigger arrive as 0 or 1: pressed above this"),
    TELEOP_PARAM_B(vive_base_pad_needs_click,
                   "a thumb resting on the Vive pad must not drive the base"),
    TELEOP_PARAM_D(
        input_timeout_s, "s", 0.05, 1.0,
        "no new sample this long: link lost, base stops (MoveIt Servo's 0.1 s command timeout)"),
    TELEOP_PARAM_D(tracking_jump_m, "m", 0.05, 1.0,
                   "a larger move between two samples is a tracking glitch: 5 m/s at 50 Hz "
                   "(released code: 0.15 m)"),
    TELEOP_PARAM_D(quaternion_tolerance, "-", 1e-6, 0.1,
                   "on the squared norm minus 1: runtimes deliver ~1e-7 in float; 1e-3 catches "
                   "corrupted packets"),
    TELEOP_PARAM_D(head_offset_rad, "rad", -1.0, 1.0,
                   "theta_offset: the head looks 30 deg below the operator's gaze (Table I)"),
    TELEOP_PARAM_D(
        head_filter_cutoff_hz, "Hz", 0.1, 50.0,
        "head low-pass: removes jitter above 5 Hz, a ~1 Hz head turn passes with ~40 ms lag"),
    TELEOP_PARAM_E(
        clutch, ClutchMode, "toggle", "hold",
        "toggle: each grip press flips engaged/paused (the paper's system); hold: a dead-man"),
    TELEOP_PARAM_D(arm_motion_scale, "-", 0.1, 4.0,
                   "hand motion = scale x controller motion since engage; the paper maps 1:1"),
    TELEOP_PARAM_D(arm_velocity_scale, "-", 0.05, 1.0,
                   "joint speed cap as a share of the description's joint velocity limit"),
    TELEOP_PARAM_D(
        arm_max_ik_jump_rad, "rad", 0.05, 3.2,
        "an IK answer moving a joint more is a branch switch: held (the released code's pi/3)"),
    TELEOP_PARAM_D(
        arm_catch_up_mps, "m/s", 0.0, 10.0,
        "a lagging arm follows the hand along its Cartesian path at up to this; 0 = off"),
    TELEOP_PARAM_D(home_velocity_scale, "-", 0.05, 1.0,
                   "homing is unsupervised motion: a share of the joint velocity limit"),
    TELEOP_PARAM_E(
        extension_measure, ExtensionMeasure, "euclidean", "forward",
        "arm extension as the paper's text says (euclidean) or its released code (forward)"),
    TELEOP_PARAM_D(
        delta_arm_m, "m", 0.1, 2.0,
        "delta_arm: extension above this warns and damps the base (Table I; the code uses 0.65)"),
    TELEOP_PARAM_D(
        joint_limit_flag_margin_rad, "rad", 0.0, 0.1,
        "a command this close to a soft limit counts as a limit hit for the GUI and measures"),
    TELEOP_PARAM_I(
        arm_ik_period_ticks, "-", 1.0, 8.0,
        "each arm solves on one tick in this many (2: the arms take turns); a power of two"),
    TELEOP_PARAM_I(
        arm_ik_work_per_tick, "-", 0.0, 1000000.0,
        "work units (~ one IK branch each) a solve may spend per IK tick; 0 = unbounded"),
    TELEOP_PARAM_D(torso_step_m, "m", 0.005, 0.2,
                   "Delta z: torso target step per press (Table I; the code uses 5 mm)"),
    TELEOP_PARAM_D(
        torso_repeat_interval_s, "s", 0.0, 5.0,
        "a held press repeats at this interval; 0: one step per press, the paper's edge"),
    TELEOP_PARAM_D(
        delta_torso_m, "m", 0.0, 1.5,
        "delta_torso on the lift joint: above it the base is damped (Table I; see the profiles)"),
    TELEOP_PARAM_D(
        pad_margin, "-", 0.0, 1.0,
        "right pad: the dominant axis must lead by this (a press near the diagonal does nothing)"),
    TELEOP_PARAM_D(pad_dead_zone, "-", 0.0, 0.9,
                   "M_pad: stick rest drift and pad noise stay below this"),
    TELEOP_PARAM_D(pad_saturation, "-", 0.1, 1.0,
                   "M_pad: full speed just inside the pad's rim, which is hard to hit exactly"),
    TELEOP_PARAM_D(
        pad_expo, "-", 0.0, 1.0,
        "M_pad expo s = (1 - e) r + e r^3: fine control near the centre, full range kept"),
    TELEOP_PARAM_D(base_max_linear_mps, "m/s", 0.0, 2.0,
                   "full-pad base speed indoors near furniture (never above the base's own limit)"),
    TELEOP_PARAM_D(base_max_yaw_radps, "rad/s", 0.0, 3.0,
                   "full-pad yaw rate (TIAGo's limit; the released code uses 0.31)"),
    TELEOP_PARAM_D(damping_alpha, "-", 0.0, 1.0,
                   "alpha: base speed factor while an arm is extended or the torso high (Table I)"),
    TELEOP_PARAM_D(
        proximity_red_m, "m", 0.0, 2.0,
        "the mini-map turns red below this distance from the footprint (the paper's GUI)"),
    TELEOP_PARAM_D(proximity_caution_m, "m", 0.0, 5.0,
                   "an amber caution band on the mini-map below this (our choice)"),
    TELEOP_PARAM_D(estop_hold_s, "s", 0.02, 2.0,
                   "both menus (Vive) or both stick clicks (Quest) held this long latch the "
                   "e-stop; no other command holds them together"),
    TELEOP_PARAM_D(estop_confirm_s, "s", 0.2, 5.0,
                   "both triggers held this long, pressed after the stop's release, clear it"),
    TELEOP_PARAM_D(guard_distance_m, "m", 0.0, 2.0,
                   "no base translation toward a return this close to the footprint: the "
                   "mini-map's red line (the paper's 0.5 m blocks every table); 0 = off"),
    TELEOP_PARAM_B(assist.base_yaw_at_head_pan_limit,
                   "assist: the base turns while the head pan is at its limit (off: the paper)"),
    TELEOP_PARAM_D(assist.head_pan_yaw_gain_per_s, "1/s", 0.0, 10.0,
                   "assist: base yaw rate per rad of head pan beyond its limit"),
};

#undef TELEOP_PARAM_D
#undef TELEOP_PARAM_I
#undef TELEOP_PARAM_B
#undef TELEOP_PARAM_E

/// The index of the entry named `name` in kControlParamTable; its size when there is none.
/// (Indices, not pointers, in constant evaluation: a sanitizer build refuses pointer
/// comparisons there.)
constexpr std::size_t param_index(std::string_view name) noexcept {
  for (std::size_t i = 0; i < kControlParamTable.size(); ++i) {
    if (kControlParamTable[i].name == name) {
      return i;
    }
  }
  return kControlParamTable.size();
}

/// The entry named `name`, or nullptr.
constexpr const ParamInfo* find_param(std::string_view name) noexcept {
  const std::size_t i = param_index(name);
  return i < kControlParamTable.size() ? &kControlParamTable[i] : nullptr;
}

enum class ParamStatus : std::uint8_t {
  kOk = 0,
  kUnknownName,    ///< no parameter has this name
  kBadValue,       ///< the text is not a value of the parameter's type
  kOutOfRange,     ///< outside [min, max] (or not finite)
  kNotPowerOfTwo,  ///< arm_ik_period_ticks must be a power of two
  kOrder,          ///< a pair that must be ordered is not (e.g. press off >= press on)
  kSyntax,         ///< a parameters file line is not `name = value`
  kBelowOneTick,   ///< a non-zero interval shorter than one tick (it would round to none)
};

/// The first problem found, naming the parameter (and the other one of an ordered pair).
struct ParamCheck {
  ParamStatus status = ParamStatus::kOk;
  const ParamInfo* param = nullptr;
  const ParamInfo* other = nullptr;  ///< kOrder: must be below param's value
  constexpr bool ok() const noexcept { return status == ParamStatus::kOk; }
};

/// Whether `v` may be param's value: finite, in range, an integer for int/bool/enum types.
constexpr ParamStatus check_value(const ParamInfo& param, double v) noexcept {
  if (!(param.min <= v && v <= param.max)) {
    return ParamStatus::kOutOfRange;  // NaN fails both comparisons
  }
  if (param.type != ParamType::kDouble && static_cast<double>(static_cast<long>(v)) != v) {
    return ParamStatus::kBadValue;
  }
  if (param.name == "arm_ik_period_ticks") {
    const long n = static_cast<long>(v);
    if ((n & (n - 1)) != 0) {
      return ParamStatus::kNotPowerOfTwo;
    }
  }
  return ParamStatus::kOk;
}

namespace param_detail {
/// Pairs (low, high) whose values must satisfy low < high.
inline constexpr std::array<std::array<std::string_view, 2>, 4> kOrdered{{
    {"analog_press_off", "analog_press_on"},
    {"stick_press_off", "stick_press_on"},
    {"pad_dead_zone", "pad_saturation"},
    {"proximity_red_m", "proximity_caution_m"},
}};
constexpr bool ordered_pairs_named() noexcept {
  for (const auto& pair : kOrdered) {
    if (param_index(pair[0]) == kControlParamTable.size() ||
        param_index(pair[1]) == kControlParamTable.size()) {
      return false;
    }
  }
  return true;
}
static_assert(ordered_pairs_named(), "every ordered pair names two parameters of the table");
}  // namespace param_detail

/// Every value in its range, and the ordered pairs ordered. A Core is built only from
/// parameters that pass.
constexpr ParamCheck validate_params(const ControlParams& p) noexcept {
  ParamCheck c;
  for (const ParamInfo& info : kControlParamTable) {
    const ParamStatus s = check_value(info, info.get(p));
    if (s != ParamStatus::kOk) {
      c.status = s;
      c.param = &info;
      return c;
    }
  }
  if (p.torso_repeat_interval_s != 0.0 && p.torso_repeat_interval_s * p.tick_rate_hz < 1.0) {
    c.status = ParamStatus::kBelowOneTick;
    c.param = &kControlParamTable[param_index("torso_repeat_interval_s")];
    return c;
  }
  for (const auto& pair : param_detail::kOrdered) {
    const std::size_t lo = param_index(pair[0]);
    const std::size_t hi = param_index(pair[1]);
    if (lo == kControlParamTable.size() || hi == kControlParamTable.size()) {
      continue;  // cannot happen: ordered_pairs_named() holds
    }
    if (!(kControlParamTable[lo].get(p) < kControlParamTable[hi].get(p))) {
      c.status = ParamStatus::kOrder;
      c.param = &kControlParamTable[lo];
      c.other = &kControlParamTable[hi];
      return c;
    }
  }
  return c;
}

}  // namespace teleop::control

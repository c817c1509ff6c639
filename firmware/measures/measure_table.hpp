#pragma once
// The study's measures as one plain result aggregate, and a static table of every figure
// (name, unit, field) so that writers (host_sim's measures.json, a robot's log) iterate it
// instead of naming fields by hand: the Crazyflie log-table pattern. Definitions of each
// figure and how it maps to the paper: docs/measures.md.
//
// Results are double: they are reported, not controlled with, and they come from tick
// counts times the period, which a float or a Q16.16 would round or overflow over a long run.

#include <array>
#include <cstdint>
#include <string_view>

namespace teleop::measures {

/// Every measure of one run. Times are [s] (ticks in the state times the tick period).
struct Measures {
  std::uint32_t ticks = 0;  ///< tick records accumulated
  double run_s = 0.0;       ///< ticks * period [s]

  // Activation time per component [s] (io::ActiveFlag bits).
  double head_active_s = 0.0;
  double torso_active_s = 0.0;
  double left_arm_active_s = 0.0;
  double right_arm_active_s = 0.0;
  double any_arm_active_s = 0.0;  ///< left or right arm
  double base_active_s = 0.0;
  double any_active_s = 0.0;  ///< at least one component

  // Coordinated time [s]: both members of the pair active in the same tick.
  double head_arm_s = 0.0;   ///< head and (left or right arm)
  double head_base_s = 0.0;  ///< head and base
  double torso_arm_s = 0.0;  ///< torso and (left or right arm)
  double base_arm_s = 0.0;   ///< base and (left or right arm)
  double bimanual_s = 0.0;   ///< left and right arm
  /// The paper's coordinated control: the mean of head-arm, torso-arm and base-arm.
  double coordinated_s = 0.0;
  double coordinated_any_pair_s = 0.0;  ///< in at least one of the four pairs above

  // Control discontinuation: ticks with no component active, at a person's time scale
  // (MeasuresParams::min_pause_s).
  double discontinuation_s = 0.0;
  std::uint32_t discontinuation_episodes = 0;  ///< maximal runs of such ticks
  double discontinuation_longest_s = 0.0;      ///< longest such run [s]

  // Controller input speed [m/s] over both hands, ticks with kInputLost left out.
  double input_speed_mean_mps = 0.0;          ///< mean over (tick, hand) samples
  double input_speed_max_mps = 0.0;           ///< max over (tick, hand) samples
  double input_speed_engaged_mean_mps = 0.0;  ///< mean over samples whose arm is engaged

  // Obstacle proximity: min_obstacle_m below the near distance (0.1 m).
  std::uint32_t near_obstacle_ticks = 0;
  double near_obstacle_s = 0.0;
  std::uint32_t near_obstacle_episodes = 0;  ///< runs of near ticks, gaps < min_pause_s joined

  // Limits [s] (io::LimitFlag bits).
  double left_arm_length_limit_s = 0.0;   ///< kLimitLeftArmExtension
  double right_arm_length_limit_s = 0.0;  ///< kLimitRightArmExtension
  double arm_length_limit_s = 0.0;        ///< either arm
  // How often [count]: raises, a raise within min_pause_s of the last continuing it.
  std::uint32_t left_arm_length_limit_episodes = 0;
  std::uint32_t right_arm_length_limit_episodes = 0;
  std::uint32_t arm_length_limit_episodes = 0;  ///< either arm
  double arm_length_limit_per_min = 0.0;        ///< arm_length_limit_episodes per minute of run
  double head_pan_limit_s = 0.0;                ///< kLimitHeadPan
  std::uint32_t head_pan_limit_episodes = 0;    ///< how often, as the arm-length episodes
  double head_tilt_limit_s = 0.0;               ///< kLimitHeadTilt

  double damping_s = 0.0;     ///< base speed scaled by alpha
  double input_lost_s = 0.0;  ///< kInputLost raised
};

/// How a table entry is stored.
enum class MeasureKind : std::uint8_t {
  kReal = 0,   ///< a double field
  kCount = 1,  ///< a std::uint32_t field
};

/// One figure: its name in reports (snake_case, unit suffix), its unit, and its field.
struct MeasureField {
  std::string_view name;
  std::string_view unit;  ///< "s", "m/s", "ticks", "count" or "1/min"
  MeasureKind kind = MeasureKind::kReal;
  double Measures::*real = nullptr;          ///< set when kind == kReal
  std::uint32_t Measures::*count = nullptr;  ///< set when kind == kCount
};

/// The value of `f` in `m`, as a double (counts are exact below 2^53).
constexpr double measure_value(const Measures& m, const MeasureField& f) noexcept {
  return f.kind == MeasureKind::kReal ? m.*(f.real) : static_cast<double>(m.*(f.count));
}

namespace detail {
constexpr MeasureField real(std::string_view name, std::string_view unit,
                            double Measures::*p) noexcept {
  return MeasureField{name, unit, MeasureKind::kReal, p, nullptr};
}
constexpr MeasureField count(std::string_view name, std::string_view unit,
                             std::uint32_t Measures::*p) noexcept {
  return MeasureField{name, unit, MeasureKind::kCount, nullptr, p};
}
}  // namespace detail

/// Every figure of Measures, in report order. Names are stable: measures.json keys.
inline constexpr std::array kMeasureFields{
    detail::count("ticks", "ticks", &Measures::ticks),
    detail::real("run_s", "s", &Measures::run_s),
    detail::real("head_active_s", "s", &Measures::head_active_s),
    detail::real("torso_active_s", "s", &Measures::torso_active_s),
    detail::real("left_arm_active_s", "s", &Measures::left_arm_active_s),
    detail::real("right_arm_active_s", "s", &Measures::right_arm_active_s),
    detail::real("any_arm_active_s", "s", &Measures::any_arm_active_s),
    detail::real("base_active_s", "s", &Measures::base_active_s),
    detail::real("any_active_s", "s", &Measures::any_active_s),
    detail::real("head_arm_s", "s", &Measures::head_arm_s),
    detail::real("head_base_s", "s", &Measures::head_base_s),
    detail::real("torso_arm_s", "s", &Measures::torso_arm_s),
    detail::real("base_arm_s", "s", &Measures::base_arm_s),
    detail::real("bimanual_s", "s", &Measures::bimanual_s),
    detail::real("coordinated_s", "s", &Measures::coordinated_s),
    detail::real("coordinated_any_pair_s", "s", &Measures::coordinated_any_pair_s),
    detail::real("discontinuation_s", "s", &Measures::discontinuation_s),
    detail::count("discontinuation_episodes", "count", &Measures::discontinuation_episodes),
    detail::real("discontinuation_longest_s", "s", &Measures::discontinuation_longest_s),
    detail::real("input_speed_mean_mps", "m/s", &Measures::input_speed_mean_mps),
    detail::real("input_speed_max_mps", "m/s", &Measures::input_speed_max_mps),
    detail::real("input_speed_engaged_mean_mps", "m/s", &Measures::input_speed_engaged_mean_mps),
    detail::count("near_obstacle_ticks", "ticks", &Measures::near_obstacle_ticks),
    detail::real("near_obstacle_s", "s", &Measures::near_obstacle_s),
    detail::count("near_obstacle_episodes", "count", &Measures::near_obstacle_episodes),
    detail::real("left_arm_length_limit_s", "s", &Measures::left_arm_length_limit_s),
    detail::real("right_arm_length_limit_s", "s", &Measures::right_arm_length_limit_s),
    detail::real("arm_length_limit_s", "s", &Measures::arm_length_limit_s),
    detail::count("left_arm_length_limit_episodes", "count",
                  &Measures::left_arm_length_limit_episodes),
    detail::count("right_arm_length_limit_episodes", "count",
                  &Measures::right_arm_length_limit_episodes),
    detail::count("arm_length_limit_episodes", "count", &Measures::arm_length_limit_episodes),
    detail::real("arm_length_limit_per_min", "1/min", &Measures::arm_length_limit_per_min),
    detail::real("head_pan_limit_s", "s", &Measures::head_pan_limit_s),
    detail::count("head_pan_limit_episodes", "count", &Measures::head_pan_limit_episodes),
    detail::real("head_tilt_limit_s", "s", &Measures::head_tilt_limit_s),
    detail::real("damping_s", "s", &Measures::damping_s),
    detail::real("input_lost_s", "s", &Measures::input_lost_s),
};

/// The entry named `name`, or nullptr. Linear: the table is short and this is for reports.
constexpr const MeasureField* find_measure(std::string_view name) noexcept {
  for (const MeasureField& f : kMeasureFields) {
    if (f.name == name) {
      return &f;
    }
  }
  return nullptr;
}

}  // namespace teleop::measures

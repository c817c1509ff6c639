#pragma once
// The parameters the paper leaves open (and the ones it fixes, Table I), as one plain
// aggregate: a run-time value, each profile giving its defaults. Values are in double and SI
// units; Core converts them once into its scalar at construction. Names, units, ranges and
// reasons are declared once in control_param_table.hpp (a field added here without an entry
// there fails a test).

#include <cstdint>

namespace teleop::control {

/// How the arms' clutch follows the grip button.
enum class ClutchMode : std::uint8_t {
  kToggle = 0,  ///< each grip press toggles engaged/paused (the paper's system)
  kHold = 1,    ///< engaged only while the grip is held (dead-man)
};

/// How arm extension is measured, from the arm_1 mount to the grasping point.
enum class ExtensionMeasure : std::uint8_t {
  kEuclidean = 0,  ///< straight-line distance (the paper's text: "arm extension")
  kForward = 1,    ///< forward (+x of the torso link) component (the paper's released code)
};

/// Options beyond the paper; all off by default so that the paper's behaviour stays the
/// baseline.
struct AssistOptions {
  bool base_yaw_at_head_pan_limit = false;  ///< base turns while head pan is at its limit
  double head_pan_yaw_gain_per_s = 1.0;     ///< yaw rate per rad of pan beyond the limit [1/s]
};

/// Every tunable of the loop. Units in the names; defaults are documented per profile.
struct ControlParams {
  // Loop.
  double tick_rate_hz = 500.0;  ///< fixed tick rate; the period is 1 / rate [Hz]

  // Input devices.
  double analog_press_on = 0.6;           ///< Quest grip/trigger: pressed above this [0, 1]
  double analog_press_off = 0.4;          ///< Quest grip/trigger: released below this [0, 1]
  double stick_press_on = 0.6;            ///< Quest stick: "pressed" above this deflection [0, 1]
  double stick_press_off = 0.4;           ///< Quest stick: released below this deflection [0, 1]
  double binary_threshold = 0.5;          ///< Vive grip/trigger (0 or 1 on the wire) [0, 1]
  bool vive_base_pad_needs_click = true;  ///< Vive left pad drives the base only while clicked

  // Input health.
  double input_timeout_s = 0.1;        ///< no new sample for longer than this: link lost [s]
  double tracking_jump_m = 0.10;       ///< a tracked pose moving more in one sample: lost [m]
  double quaternion_tolerance = 1e-3;  ///< |(|q|^2 - 1)| allowed before a quaternion is invalid

  // Head.
  double head_offset_rad = 0.52359877559829887;  ///< theta_offset = 30 deg downward (Table I)
  double head_filter_cutoff_hz = 4.0;            ///< rotation low-pass cutoff [Hz]

  // Arms.
  ClutchMode clutch = ClutchMode::kToggle;
  double arm_motion_scale = 1.0;                    ///< hand motion = scale * controller motion
  double arm_velocity_scale = 1.0;                  ///< joint speed cap = scale * URDF max velocity
  double arm_max_ik_jump_rad = 1.0471975511965976;  ///< IK answer jumping more: rejected [rad]
  /// Catch-up speed [m/s, 0.1 m per rad of orientation]: a hand farther from the command's
  /// pose than this x one IK period is solved not at once but one waypoint an IK tick along
  /// the line from the command's pose toward it, so a lagging arm follows the hand's
  /// Cartesian path instead of a straight joint-space line (ArmIkSchedule). 0: off.
  double arm_catch_up_mps = 2.0;
  double home_velocity_scale = 0.5;  ///< homing joint speed = scale * max velocity
  ExtensionMeasure extension_measure = ExtensionMeasure::kEuclidean;
  double delta_arm_m = 0.7;                   ///< extension warning and damping threshold (Table I)
  double joint_limit_flag_margin_rad = 1e-3;  ///< within this of a soft limit: limit flag
  /// Each arm solves its IK on one tick in this many (2: the arms take turns) and its
  /// command moves every tick, interpolated toward the latest answer: a microcontroller's
  /// tick then holds one arm's solve (docs/targets.md). 1: both arms every tick. A power of
  /// two keeps the turns regular across the 32-bit tick counter's wrap (99 days at 500 Hz).
  int arm_ik_period_ticks = 1;
  /// Work units (about one IK branch evaluation each) an arm's solve may spend on its IK
  /// tick. A search that needs more ends with the answer it has when it has one that
  /// solves the target (TiagoArmIk::conclude); with none yet, it continues on the arm's
  /// next IK tick exactly where it stopped (ik_status kPending), the arm only closing on
  /// the last accepted answer meanwhile.
  /// 0: every search runs to its end. Only solvers with a sliced form (TiagoArmIk) honour
  /// it.
  int arm_ik_work_per_tick = 0;

  // Torso.
  double torso_step_m = 0.05;            ///< Delta z per press (Table I)
  double torso_repeat_interval_s = 0.0;  ///< > 0: repeat a held press at this interval [s]
  double delta_torso_m = 0.5;            ///< damping threshold on the lift joint [m]

  // Pads.
  double pad_margin = 0.2;       ///< right pad: dominant axis must lead by this [pad units]
  double pad_dead_zone = 0.15;   ///< M_pad: |u| below this gives 0 [pad units]
  double pad_saturation = 0.95;  ///< M_pad: |u| above this gives full speed [pad units]
  double pad_expo = 0.5;         ///< M_pad shaping: s = (1 - e) r + e r^3, e in [0, 1]

  // Base.
  double base_max_linear_mps = 0.25;  ///< operator's full-pad speed (also <= spec limit) [m/s]
  double base_max_yaw_radps = 0.5;    ///< operator's full-pad yaw rate [rad/s]
  double damping_alpha = 0.5;         ///< alpha (Table I)

  // Status.
  double proximity_red_m = 0.1;      ///< red below this distance from the footprint (paper) [m]
  double proximity_caution_m = 0.3;  ///< caution below this [m]

  // Safety governor (docs/safety.md).
  double estop_hold_s = 0.2;      ///< the e-stop gesture held this long latches the stop [s]
  double estop_confirm_s = 1.0;   ///< both triggers held this long clear a released stop [s]
  double guard_distance_m = 0.1;  ///< no translation toward a return this close; 0: off [m]

  AssistOptions assist{};
};

/// Per-run configuration of a Core (not of the robot): the task's time limit.
struct CoreConfig {
  double time_limit_s = 0.0;  ///< countdown shown in the status; 0 = no limit [s]
};

}  // namespace teleop::control

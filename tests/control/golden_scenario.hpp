#pragma once
// The golden scenario: 12 s of scripted operator input on TIAGo that exercises every
// feature of the loop, run through the scripted HAL and the loop driver, in double and in
// float. Each tick becomes one CSV row (%.17g for double, %.9g for float: enough digits that
// the text gives back the value's bits). golden_gen writes the rows to
// tests/control/golden/tiago_trace.csv and tiago_trace_float.csv (only through
// tools/regen-golden); golden_test regenerates them in memory and compares them with the
// files (within the tolerances golden_test.cpp states).
//
// Timeline [s]: 0.5 engage right; 0.5-3 right hand circles, trigger 1.5-2.5; 1.0 engage
// left; 2-5 base forward (left pad), damping while the left arm reaches out 3.5-5.5; 3.0
// pause right, move while paused, 3.6 re-engage; 6.0/6.4/6.8 torso up, 7.2 down; 7.5
// diagonal (nothing); 8-8.5 yaw left; 9.0 left menu (home); 9.5 NaN right pose and a
// non-unit head quaternion; 10-11 Quest 3 device with analog grip and trigger; 10.5 a
// right-hand tracking jump; 11.0-11.3 no new samples (link lost); 11.35-11.9 seven torso
// down presses (clamp at T_min); 9.55 Inf in the left pose, 9.6 NaN on the right pad;
// left trigger 4.0-4.5; time limit 10 s.

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <limits>

#include "hal/loop_driver.hpp"
#include "hal/scripted_hal.hpp"
#include "tests/control/control_fixture.hpp"

namespace teleop::control::golden {

inline constexpr std::uint32_t kTicks = 6000;  // 12 s at 500 Hz
inline constexpr double kPeriod = 0.002;
/// The traces' file names in tests/control/golden.
inline constexpr const char* kDoubleFile = "tiago_trace.csv";
inline constexpr const char* kFloatFile = "tiago_trace_float.csv";

/// The operator's sample at a tick, computed in double (every scalar's run sees it rounded
/// from the same values).
inline io::OperatorInput<double> input_at(std::uint32_t tick) {
  io::OperatorInput<double> in = testing::resting_input<double>();
  const double t = static_cast<double>(tick) * kPeriod;
  const auto within = [t](double a, double b) { return t >= a && t < b; };
  // The rig delivers at 250 Hz; 11.0-11.3 s nothing new arrives.
  const std::uint32_t frozen = static_cast<std::uint32_t>(11.0 / kPeriod);
  const std::uint32_t src = within(11.0, 11.3) ? frozen : tick;
  in.sequence = src / 2U + 1U;
  // Head: slow yaw sweep with a nod; beyond the pan limit around 1.2 s.
  const double yaw = 1.5 * std::sin(2.0 * 3.14159265358979323846 * 0.1 * t);
  const double pitch = 0.2 * std::sin(2.0 * 3.14159265358979323846 * 0.3 * t);
  const double cy = std::cos(yaw / 2), sy = std::sin(yaw / 2);
  const double cp = std::cos(pitch / 2), sp = std::sin(pitch / 2);
  in.head.pose.orientation_wxyz = {cy * cp, cy * sp, sy * cp, -sy * sp};
  if (within(9.5, 9.51)) in.head.pose.orientation_wxyz[0] = 0.5;  // non-unit
  // Right hand: circle in the frontal plane while engaged, moves while paused.
  auto& r = in.hands[1];
  double rx = 0.0, ry = 0.0, rz = 0.0;
  if (t >= 0.6) {
    const double w = 2.0 * 3.14159265358979323846 * 0.5 * (t - 0.6);
    rx = -0.04 * std::sin(w);
    ry = 0.04 * (1.0 - std::cos(w));
  }
  if (t >= 3.0) rz = -0.1 * std::min(1.0, (t - 3.0) / 0.5);  // paused: 10 cm forward
  if (t >= 10.5) rx -= 0.2;                                  // tracking jump
  r.pose.pose.position_m[0] += rx;
  r.pose.pose.position_m[1] += ry;
  r.pose.pose.position_m[2] += rz;
  const bool right_grip =
      within(0.5, 0.52) || within(3.0, 3.02) || within(3.6, 3.62) || within(10.2, 10.4);
  r.grip = right_grip ? 1.0 : 0.0;
  r.trigger = within(1.5, 2.5) ? 1.0 : 0.0;
  if (within(9.5, 9.52)) r.pose.pose.position_m[1] = std::numeric_limits<double>::quiet_NaN();
  // Left hand: engaged at 1.0 s, reaches forward (extension > 0.7 m) then back.
  auto& l = in.hands[0];
  l.grip = within(1.0, 1.02) ? 1.0 : 0.0;
  double lz = 0.0;
  if (t >= 3.5) lz = -0.3 * std::min(1.0, (t - 3.5) / 1.0);
  if (t >= 5.0) lz = -0.3 * std::max(0.0, 1.0 - (t - 5.0) / 1.0);
  l.pose.pose.position_m[2] += lz;
  l.menu = within(9.0, 9.02);
  l.trigger = within(4.0, 4.5) ? 1.0 : 0.0;
  if (within(9.55, 9.56)) l.pose.pose.orientation_wxyz[2] = std::numeric_limits<double>::infinity();
  if (within(2.0, 5.0)) {
    l.pad = {-0.3, 0.9};
    l.pad_pressed = true;
  } else if (within(5.0, 5.5)) {
    l.pad = {0.1, 0.1};  // inside the dead zone
    l.pad_pressed = true;
  }
  // Right pad: torso presses, a diagonal, yaw.
  const double presses[4][2] = {{6.0, 1.0}, {6.4, 1.0}, {6.8, 1.0}, {7.2, -1.0}};
  for (const auto& p : presses) {
    if (within(p[0], p[0] + 0.1)) {
      r.pad = {0.05, 0.9 * p[1]};
      r.pad_pressed = true;
    }
  }
  if (within(7.5, 7.7)) {
    r.pad = {0.6, 0.65};
    r.pad_pressed = true;
  }
  if (within(8.0, 8.5)) {
    r.pad = {-0.8, 0.1};
    r.pad_pressed = true;
  }
  if (within(9.6, 9.61)) r.pad[0] = std::numeric_limits<double>::quiet_NaN();
  // Seven torso down presses after the link returns: the last ones clamp at T_min.
  for (int k = 0; k < 7; ++k) {
    const double t0 = 11.35 + 0.08 * k;
    if (within(t0, t0 + 0.04)) {
      r.pad = {0.0, -0.9};
      r.pad_pressed = true;
    }
  }
  // Quest 3 from 10 s: analog grip (hysteresis) and thumbstick torso press.
  if (within(10.0, 11.0)) {
    in.device = io::InputDevice::kQuest3;
    l.grip = 0.5 + 0.3 * std::sin(2.0 * 3.14159265358979323846 * 2.0 * (t - 10.0));
    r.trigger = 0.5 + 0.4 * std::sin(2.0 * 3.14159265358979323846 * 1.5 * (t - 10.0));
    r.grip = within(10.2, 10.4) ? 0.8 : 0.1;
    l.pad = {0.0, 0.5 * std::sin(2.0 * 3.14159265358979323846 * (t - 10.0))};
    if (within(10.6, 10.8)) r.pad = {0.0, 0.8};
  }
  return in;
}

template <class S, std::size_t N>
std::array<S, N> from_doubles(const std::array<double, N>& a) {
  std::array<S, N> out{};
  for (std::size_t i = 0; i < N; ++i) out[i] = math::from_double<S>(a[i]);
  return out;
}

template <class S>
io::TrackedPose<S> from_doubles(const io::TrackedPose<double>& p) {
  io::TrackedPose<S> out;
  out.pose.position_m = from_doubles<S>(p.pose.position_m);
  out.pose.orientation_wxyz = from_doubles<S>(p.pose.orientation_wxyz);
  out.tracked = p.tracked;
  return out;
}

/// The sample in S, each value rounded from its double.
template <class S>
io::OperatorInput<S> from_doubles(const io::OperatorInput<double>& d) {
  io::OperatorInput<S> in;
  in.sequence = d.sequence;
  in.device = d.device;
  in.head = from_doubles<S>(d.head);
  for (std::size_t i = 0; i < 2; ++i) {
    const io::ControllerInput<double>& h = d.hands[i];
    io::ControllerInput<S>& o = in.hands[i];
    o.pose = from_doubles<S>(h.pose);
    o.grip = math::from_double<S>(h.grip);
    o.trigger = math::from_double<S>(h.trigger);
    o.menu = h.menu;
    o.pad = from_doubles<S>(h.pad);
    o.pad_pressed = h.pad_pressed;
  }
  return in;
}

template <class S>
struct Script {
  void operator()(std::uint32_t tick, io::OperatorInput<S>& in) const {
    in = from_doubles<S>(input_at(tick));
  }
};

/// The scan the scripted robot sees: a wall 1.2 m ahead, a table leg 0.5 m to the left
/// (computed in double, rounded to S).
template <class S>
io::RobotState<S> initial_state() {
  io::RobotState<S> st = testing::initial_state<S, profiles::TiagoProfile>(0.1);
  const double angle_min = -3.14159265358979323846;
  const double increment = 2.0 * 3.14159265358979323846 / 360.0;
  st.scan.count = 360;
  st.scan.angle_min_rad = math::from_double<S>(angle_min);
  st.scan.angle_increment_rad = math::from_double<S>(increment);
  st.scan.range_max_m = math::from_double<S>(10.0);
  st.scan.sequence = 1;
  for (std::size_t i = 0; i < 360; ++i) {
    const double c = std::cos(angle_min + static_cast<double>(i) * increment);
    st.scan.ranges_m[i] = math::from_double<S>(c > 0.3 ? 1.2 / c : 20.0);
  }
  st.scan.ranges_m[270] = math::from_double<S>(0.5);
  return st;
}

/// The CSV header: one column per logged quantity.
inline const char* header() {
  return "tick,pan,tilt,l0,l1,l2,l3,l4,l5,l6,r0,r1,r2,r3,r4,r5,r6,grip_l,grip_r,lift,vx,vy,"
         "wz,active,eng_l,eng_r,home_l,home_r,ext_l,ext_r,speed_l,speed_r,damping,"
         "min_obstacle,proximity,remaining,limits,input_flags";
}

/// Appends one CSV field to a row being formatted.
class RowWriter {
 public:
  RowWriter(char* buf, std::size_t n) : buf_(buf), n_(n) { buf_[0] = '\0'; }
  void integer(long long v) { put("%s%lld", v); }
  /// A real in the fewest digits that always give its bits back (17 for double, 9 for float).
  template <class S>
  void real(S v) {
    put(sizeof(S) == sizeof(float) ? "%s%.9g" : "%s%.17g", static_cast<double>(v));
  }

 private:
  template <class T>
  void put(const char* format, T v) {
    if (k_ >= n_) return;
    const int w = std::snprintf(buf_ + k_, n_ - k_, format, k_ == 0 ? "" : ",", v);
    k_ += w > 0 ? static_cast<std::size_t>(w) : 0U;
  }
  char* buf_;
  std::size_t n_;
  std::size_t k_ = 0;
};

/// Formats one tick as a CSV row into buf (no newline), in the order of header().
template <class S>
void format_row(char* buf, std::size_t n, const io::Command<S>& c, const io::Status<S>& s,
                const io::TickRecord<S>& r) {
  RowWriter w(buf, n);
  w.integer(r.tick);
  w.real(c.head_pan_tilt_rad[0]);
  w.real(c.head_pan_tilt_rad[1]);
  for (const auto& arm : c.arm_q_rad) {
    for (const S q : arm) w.real(q);
  }
  w.integer(c.gripper_closed[0]);
  w.integer(c.gripper_closed[1]);
  w.real(c.torso_lift_m);
  w.real(c.base.vx_mps);
  w.real(c.base.vy_mps);
  w.real(c.base.wz_radps);
  w.integer(r.active);
  w.integer(r.engaged[0]);
  w.integer(r.engaged[1]);
  w.integer(s.arms[0].homing);
  w.integer(s.arms[1].homing);
  w.real(r.extension_m[0]);
  w.real(r.extension_m[1]);
  w.real(r.hand_speed_mps[0]);
  w.real(r.hand_speed_mps[1]);
  w.integer(r.damping_active);
  w.real(r.min_obstacle_m);
  w.integer(static_cast<int>(s.minimap.proximity));
  w.real(s.remaining_s);
  w.integer(r.limits_hit);
  w.integer(r.input_flags);
}

/// Runs the scenario in S, calling on_row(const char*) once per tick.
template <class S, class OnRow>
void run(OnRow on_row) {
  struct Sink {
    OnRow* on_row;
    void operator()(const io::Command<S>& c, const io::Status<S>& s,
                    const io::TickRecord<S>& r) const {
      char buf[2048];
      format_row(buf, sizeof buf, c, s, r);
      (*on_row)(static_cast<const char*>(buf));
    }
  };
  Core<S, profiles::TiagoProfile> core(profiles::kTiagoParams, CoreConfig{10.0});
  hal::ScriptedHal<S, Script<S>, Sink> hal(Script<S>{}, initial_state<S>(), kPeriod, Sink{&on_row});
  hal::run_ticks(core, hal, kTicks);
}

}  // namespace teleop::control::golden

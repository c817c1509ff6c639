// The actions of a scripted operator and the targets they aim at: each one closed-loop on
// what a person watching would see, each one producing only what a VR rig produces.
#include <algorithm>
#include <cmath>

#include "host_sim/operator_context.hpp"

namespace teleop::host_sim {

namespace {
using Mat3 = math::Mat3<double>;

// A button press as a person makes it: held for a few rig frames, then released.
constexpr double kPressS = 0.04;
constexpr double kReleaseS = 0.05;

Vec3 clamp_norm(const Vec3& v, double max_norm) {
  const double n = v.norm();
  return n > max_norm ? Vec3(v * (max_norm / n)) : v;
}
}  // namespace

namespace {

/// Moves the controller so that the hand approaches `target_world` at `speed`; returns the
/// remaining world distance of the actual hand [m]. The person knows the mapping (the hand
/// moves as the controller moves, in the robot's frame) and corrects slowly for what the
/// IK could not follow.
double track_hand(OperatorContext& ctx, std::size_t side, const Vec3& target_world,
                  double speed_mps) {
  const Pose3 torso_inv = ctx.plant().torso_pose().inverse();
  const Vec3 actual_world = ctx.plant().gripper_pose(side).translation;
  const Vec3 target_t = torso_inv * target_world;
  const Vec3 actual_t = torso_inv * actual_world;
  HandTrack& tr = ctx.tracks[side];
  HandRig& h = ctx.hands[side];
  const Vec3 cmd_est = tr.hand_at_engage_torso +
                       (stage_to_robot() * h.position_stage - tr.controller_at_engage_base);
  const Vec3 d = target_t + tr.bias_m - cmd_est;
  h.position_stage += stage_to_robot().transpose() * clamp_norm(d, speed_mps * ctx.dt_s);
  // Correct only once the controller is where it meant to be and the arm has stopped, as a
  // person nudges the hand after seeing where it ended up (never while it is still moving).
  if (d.norm() < 0.003 && ctx.plant().gripper_speed(side) < 0.01) {
    tr.bias_m = clamp_norm(tr.bias_m + (target_t - actual_t) * (0.8 * ctx.dt_s), 0.08);
  }
  return (target_world - actual_world).norm();
}

/// Sets the person's head so that the robot's head turns to look at `target`.
void look_toward(OperatorContext& ctx, const Vec3& target_world) {
  const RobotPlant& p = ctx.plant();
  const robots::HeadSpec& hs = p.spec().head;
  const Pose3 cam = p.torso_pose() * math::pose_from_origin<double>(hs.pan_origin);
  const Vec3 d = p.base_pose().rotation.transpose() * (target_world - cam.translation);
  const double pan =
      std::clamp(std::atan2(d.y(), d.x()), hs.pan_lower_rad + 0.02, hs.pan_upper_rad - 0.02);
  const double tilt = std::clamp(std::atan2(-d.z(), std::hypot(d.x(), d.y())),
                                 hs.tilt_lower_rad + 0.02, hs.tilt_upper_rad - 0.02);
  const std::array<double, 2>& meas = p.head_pan_tilt();
  // Closed loop on what the robot's head does: the person does not know the offset.
  const double k = 3.0 * ctx.dt_s;
  const double max_step = 1.5 * ctx.dt_s;  // a person turns the head at ~1.5 rad/s
  ctx.head_yaw_rad += std::clamp(k * (pan - meas[0]), -max_step, max_step);
  ctx.head_pitch_rad += std::clamp(k * (tilt - meas[1]), -max_step, max_step);
  ctx.head_yaw_rad = std::clamp(ctx.head_yaw_rad, -1.6, 1.6);
  ctx.head_pitch_rad = std::clamp(ctx.head_pitch_rad, -1.2, 1.2);
}

bool head_on_target(OperatorContext& ctx, const Vec3& target_world) {
  const RobotPlant& p = ctx.plant();
  const robots::HeadSpec& hs = p.spec().head;
  const Pose3 cam = p.torso_pose() * math::pose_from_origin<double>(hs.pan_origin);
  const Vec3 d = p.base_pose().rotation.transpose() * (target_world - cam.translation);
  const double pan =
      std::clamp(std::atan2(d.y(), d.x()), hs.pan_lower_rad + 0.02, hs.pan_upper_rad - 0.02);
  const double tilt = std::clamp(std::atan2(-d.z(), std::hypot(d.x(), d.y())),
                                 hs.tilt_lower_rad + 0.02, hs.tilt_upper_rad - 0.02);
  const std::array<double, 2>& m = p.head_pan_tilt();
  return std::abs(pan - m[0]) < 0.05 && std::abs(tilt - m[1]) < 0.05;
}

/// Press-and-release of a button, timed in ticks.
class Press {
 public:
  /// Returns whether the button is down this tick; done() after the release time.
  bool step(double dt_s) {
    t_ += dt_s;
    return t_ <= kPressS;
  }
  bool done() const { return t_ > kPressS + kReleaseS; }
  void restart() { t_ = 0.0; }

 private:
  double t_ = 0.0;
};

/// Engages or pauses an arm by pressing its grip until the GUI shows the wanted state.
class ClutchAction final : public Action {
 public:
  ClutchAction(std::size_t side, bool engaged) : side_(side), want_(engaged) {}
  bool step(OperatorContext& ctx) override {
    if (!pressing_) {
      if (ctx.status().arms[side_].engaged == want_) {
        return true;
      }
      pressing_ = true;
      press_.restart();
    }
    ctx.hands[side_].grip = press_.step(ctx.dt_s);
    if (press_.done()) {
      pressing_ = false;
    }
    return false;
  }
  std::string describe() const override {
    return std::string(want_ ? "engage " : "pause ") + (side_ == 0 ? "left" : "right");
  }

 private:
  std::size_t side_;
  bool want_;
  bool pressing_ = false;
  Press press_;
};

/// A person's fix for an arm that stopped following (the core holds it when the IK cannot
/// reach the target): let go of the clutch and take it again, which re-anchors the control
/// origin at where the hand really is. Returns true while it is busy doing so.
class StallRecovery {
 public:
  explicit StallRecovery(std::size_t side)
      : side_(side), pause_(side, false), engage_(side, true) {}
  bool step(OperatorContext& ctx) {
    if (state_ == 0) {
      const bool stuck =
          ctx.status().arms[side_].ik_status != 0 && ctx.plant().gripper_speed(side_) < 0.01;
      stuck_s_ = stuck ? stuck_s_ + ctx.dt_s : 0.0;
      if (stuck_s_ > 1.0 && count_ < 6) {
        state_ = 1;
        ++count_;
        stuck_s_ = 0.0;
      }
      return false;
    }
    if (state_ == 1 && pause_.step(ctx)) {
      state_ = 2;
    } else if (state_ == 2 && engage_.step(ctx)) {
      state_ = 0;
      pause_ = ClutchAction(side_, false);
      engage_ = ClutchAction(side_, true);
    }
    return true;
  }

 private:
  std::size_t side_;
  ClutchAction pause_;
  ClutchAction engage_;
  int state_ = 0;
  int count_ = 0;
  double stuck_s_ = 0.0;
};

class ReachAction final : public Action {
 public:
  ReachAction(std::size_t side, TargetFn target, bool fine)
      : side_(side),
        target_(std::move(target)),
        fine_(fine),
        clutch_(side, true),
        recovery_(side) {}
  bool step(OperatorContext& ctx) override {
    if (recovery_.step(ctx)) {
      return false;
    }
    if (!ctx.status().arms[side_].engaged || !ctx.tracks[side_].engaged) {
      clutch_.step(ctx);
      return false;
    }
    const double speed = fine_ ? ctx.style.fine_speed_mps : ctx.style.hand_speed_mps;
    const Vec3 target = target_(ctx.obs);
    if (!aimed_) {
      // A person's free reach overshoots and comes back (at most 5 cm: the cost of it, not
      // a collision course); a fine reach near an object does not.
      aimed_ = true;
      if (!fine_ && ctx.style.overshoot > 0.0) {
        past_ = clamp_norm(
            ctx.style.overshoot * (target - ctx.plant().gripper_pose(side_).translation), 0.05);
      }
    }
    if (past_.squaredNorm() > 0.0) {
      if (track_hand(ctx, side_, target + past_, speed) < 2.0 * ctx.style.reach_tolerance_m) {
        past_ = Vec3::Zero();  // there, past the target: now back to it
      }
      return false;
    }
    const double err = track_hand(ctx, side_, target, speed);
    return err < ctx.style.reach_tolerance_m && ctx.plant().gripper_speed(side_) < 0.03;
  }
  std::string describe() const override {
    return std::string("move ") + (side_ == 0 ? "left" : "right") + " hand";
  }

 private:
  std::size_t side_;
  TargetFn target_;
  bool fine_;
  ClutchAction clutch_;
  StallRecovery recovery_;
  bool aimed_ = false;
  Vec3 past_ = Vec3::Zero();  // the overshoot still to make [m, world]
};

class RotateAction final : public Action {
 public:
  RotateAction(std::size_t side, const Vec3& axis, double angle, double rate, TargetFn hold,
               std::function<bool(const Observation&)> until)
      : side_(side),
        axis_(axis.normalized()),
        angle_(angle),
        rate_(rate),
        hold_(std::move(hold)),
        until_(std::move(until)),
        clutch_(side, true),
        recovery_(side) {}
  bool step(OperatorContext& ctx) override {
    if (recovery_.step(ctx)) {
      return false;
    }
    if (!ctx.status().arms[side_].engaged || !ctx.tracks[side_].engaged) {
      clutch_.step(ctx);
      return false;
    }
    if (until_ && until_(ctx.obs)) {
      return true;
    }
    const double err =
        hold_ ? track_hand(ctx, side_, hold_(ctx.obs), ctx.style.fine_speed_mps) : 0.0;
    const double step = std::min(std::abs(angle_) - turned_, rate_ * ctx.dt_s);
    if (step > 0.0) {
      const double signed_step = angle_ < 0.0 ? -step : step;
      const Mat3 r = math::axis_angle_to_matrix(axis_, signed_step);
      const Mat3& c = stage_to_robot();
      ctx.hands[side_].rotation_stage = c.transpose() * r * c * ctx.hands[side_].rotation_stage;
      turned_ += step;
    }
    // Done when turned all the way; the hold is best effort (the IK may not reach both).
    // With an `until`, the hand then stays turned and waits for it (checked above).
    (void)err;
    return !until_ && turned_ >= std::abs(angle_) - 1e-9;
  }
  std::string describe() const override {
    return std::string("turn ") + (side_ == 0 ? "left" : "right") + " hand " +
           std::to_string(turned_);
  }

 private:
  std::size_t side_;
  Vec3 axis_;
  double angle_, rate_;
  TargetFn hold_;
  std::function<bool(const Observation&)> until_;
  ClutchAction clutch_;
  StallRecovery recovery_;
  double turned_ = 0.0;
};

class GripAction final : public Action {
 public:
  GripAction(std::size_t side, bool closed) : side_(side), closed_(closed), clutch_(side, true) {}
  bool step(OperatorContext& ctx) override {
    if (!ctx.status().arms[side_].engaged) {
      clutch_.step(ctx);
      return false;
    }
    ctx.hands[side_].trigger = closed_;
    t_ += ctx.dt_s;
    const double opening = ctx.plant().gripper_opening_m(side_);
    const double max_open = ctx.plant().spec().gripper.max_opening_m;
    const bool settled = closed_ ? (t_ > 0.3) : opening > max_open - 1e-3;
    return ctx.status().arms[side_].gripper_closed == closed_ && (settled || t_ > 1.2);
  }
  std::string describe() const override {
    return std::string(closed_ ? "close " : "open ") + (side_ == 0 ? "left" : "right") + " gripper";
  }

 private:
  std::size_t side_;
  bool closed_;
  ClutchAction clutch_;
  double t_ = 0.0;
};

class DriveAction final : public Action {
 public:
  DriveAction(double x, double y, double yaw) : x_(x), y_(y), yaw_(yaw) {}
  bool step(OperatorContext& ctx) override {
    const PlanarState b = ctx.plant().world().base();
    const double c = std::cos(b.yaw_rad);
    const double s = std::sin(b.yaw_rad);
    const double ex = c * (x_ - b.x_m) + s * (y_ - b.y_m);
    const double ey = -s * (x_ - b.x_m) + c * (y_ - b.y_m);
    const double n = std::hypot(ex, ey);
    const double eyaw = std::remainder(yaw_ - b.yaw_rad, 2.0 * M_PI);
    const bool pos_ok = n < ctx.style.drive_tolerance_m;
    const bool yaw_ok = std::abs(eyaw) < ctx.style.drive_tolerance_rad;
    // One component at a time when sequential: translate first, then turn.
    const bool translate = !pos_ok;
    const bool turn = !yaw_ok && (ctx.strategy == Strategy::kCoordinated || pos_ok);
    HandRig& left = ctx.hands[robots::kLeft];
    if (translate) {
      const double m = std::clamp(0.4 + 2.0 * n, 0.0, 1.0);
      left.pad = {-(ey / n) * m, (ex / n) * m};
      left.pad_pressed = true;
    }
    if (turn && !ctx.right_pad_claimed) {
      ctx.right_pad_claimed = true;
      HandRig& right = ctx.hands[robots::kRight];
      const double m = std::clamp(0.45 + 1.2 * std::abs(eyaw), 0.0, 1.0);
      right.pad = {eyaw > 0.0 ? -m : m, 0.0};
      right.pad_pressed = true;
    }
    const bool still = std::hypot(b.vx_mps, b.vy_mps) < 0.02 && std::abs(b.wz_radps) < 0.03;
    return pos_ok && yaw_ok && still;
  }
  std::string describe() const override { return "drive the base"; }

 private:
  double x_, y_, yaw_;
};

class TorsoAction final : public Action {
 public:
  explicit TorsoAction(double lift) : goal_(lift) {}
  bool step(OperatorContext& ctx) override {
    const RobotPlant& p = ctx.plant();
    if (!started_) {
      started_ = true;
      const double lo = p.spec().torso.lift_min_m;
      const double hi = p.spec().torso.lift_max_m;
      const double from = ctx.status().torso_lift_m;
      presses_ = static_cast<int>(std::lround((std::clamp(goal_, lo, hi) - from) / 0.05));
      final_ = std::clamp(from + 0.05 * presses_, lo, hi);
      press_.restart();
    }
    if (presses_ != 0) {
      if (ctx.right_pad_claimed) {
        return false;
      }
      ctx.right_pad_claimed = true;
      HandRig& right = ctx.hands[robots::kRight];
      if (press_.step(ctx.dt_s)) {
        right.pad = {0.0, presses_ > 0 ? 1.0 : -1.0};
        right.pad_pressed = true;
      }
      if (press_.done()) {
        presses_ += presses_ > 0 ? -1 : 1;
        press_.restart();
      }
      return false;
    }
    return std::abs(p.torso_lift_m() - final_) < 0.002;
  }
  std::string describe() const override { return "move the torso"; }

 private:
  double goal_;
  double final_ = 0.0;
  bool started_ = false;
  int presses_ = 0;
  Press press_;
};

class LookAction final : public Action {
 public:
  explicit LookAction(TargetFn target) : target_(std::move(target)) {}
  bool step(OperatorContext& ctx) override {
    ctx.gaze = target_;
    const Vec3 t = target_(ctx.obs);
    look_toward(ctx, t);
    t_ += ctx.dt_s;
    return head_on_target(ctx, t) || t_ > 4.0;
  }
  std::string describe() const override { return "look"; }

 private:
  TargetFn target_;
  double t_ = 0.0;
};

class WaitAction final : public Action {
 public:
  WaitAction(double min_s, double max_s) : min_s_(min_s), max_s_(max_s) {}
  bool step(OperatorContext& ctx) override {
    if (duration_ < 0.0) {
      std::uniform_real_distribution<double> d(min_s_, max_s_);
      duration_ = max_s_ > min_s_ ? d(ctx.rng) : min_s_;
    }
    t_ += ctx.dt_s;
    return t_ >= duration_;
  }
  std::string describe() const override { return max_s_ > min_s_ ? "talk" : "wait"; }

 private:
  double min_s_, max_s_;
  double duration_ = -1.0;
  double t_ = 0.0;
};

class HomeAction final : public Action {
 public:
  explicit HomeAction(std::size_t side) : side_(side) {}
  bool step(OperatorContext& ctx) override {
    t_ += ctx.dt_s;
    ctx.hands[side_].menu = press_.step(ctx.dt_s);
    if (ctx.status().arms[side_].homing) {
      seen_homing_ = true;
    }
    return press_.done() && (seen_homing_ || t_ > 0.5) && !ctx.status().arms[side_].homing;
  }
  std::string describe() const override { return "home arm"; }

 private:
  std::size_t side_;
  Press press_;
  bool seen_homing_ = false;
  double t_ = 0.0;
};

}  // namespace

void look_toward_target(OperatorContext& ctx, const Vec3& target_world) {
  look_toward(ctx, target_world);
}

ActionPtr engage(std::size_t side) {
  return std::make_unique<ClutchAction>(side, true);
}
ActionPtr pause_arm(std::size_t side) {
  return std::make_unique<ClutchAction>(side, false);
}
ActionPtr reach(std::size_t side, TargetFn target, bool fine) {
  return std::make_unique<ReachAction>(side, std::move(target), fine);
}
ActionPtr rotate_hand(std::size_t side, const Vec3& axis_base, double angle_rad, double rate_radps,
                      TargetFn hold, std::function<bool(const Observation&)> until) {
  return std::make_unique<RotateAction>(side, axis_base, angle_rad, rate_radps, std::move(hold),
                                        std::move(until));
}
ActionPtr grip(std::size_t side, bool closed) {
  return std::make_unique<GripAction>(side, closed);
}
ActionPtr drive(double x_m, double y_m, double yaw_rad) {
  return std::make_unique<DriveAction>(x_m, y_m, yaw_rad);
}
ActionPtr torso(double lift_m) {
  return std::make_unique<TorsoAction>(lift_m);
}
ActionPtr look_at(TargetFn target) {
  return std::make_unique<LookAction>(std::move(target));
}
ActionPtr wait(double seconds) {
  return std::make_unique<WaitAction>(seconds, seconds);
}
ActionPtr converse(double min_s, double max_s) {
  return std::make_unique<WaitAction>(min_s, max_s);
}
ActionPtr home_arm(std::size_t side) {
  return std::make_unique<HomeAction>(side);
}

TargetFn point(const Vec3& world) {
  return [world](const Observation&) { return world; };
}

TargetFn object_point(std::string name, const Vec3& offset, std::size_t handle) {
  return [name = std::move(name), offset, handle](const Observation& obs) {
    const ObjectState* o = obs.objects->find(name);
    if (o == nullptr) {
      return offset;
    }
    Vec3 p = o->position;
    if (handle < o->spec.handles_m.size()) {
      const Vec2d& h = o->spec.handles_m[handle];
      p += o->rotation * Vec3(h.x, h.y, o->spec.handle_z_m);
    }
    return Vec3(p + offset);
  };
}

}  // namespace teleop::host_sim

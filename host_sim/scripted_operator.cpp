#include "host_sim/scripted_operator.hpp"

#include <algorithm>
#include <cmath>

#include "host_sim/operator_context.hpp"

namespace teleop::host_sim {

namespace {
using Mat3 = math::Mat3<double>;
}  // namespace

ScriptedOperator::ScriptedOperator(Plan plan, Strategy strategy, std::uint32_t seed,
                                   OperatorStyle style)
    : ctx_(std::make_unique<OperatorContext>()), plan_(std::move(plan)), strategy_(strategy) {
  ctx_->style = style;
  ctx_->strategy = strategy;
  ctx_->rng.seed(seed);
  // Controllers held in front of the chest, as a person starts.
  ctx_->hands[robots::kLeft].position_stage = Vec3(-0.2, 1.1, -0.35);
  ctx_->hands[robots::kRight].position_stage = Vec3(0.2, 1.1, -0.35);
}

ScriptedOperator::~ScriptedOperator() = default;

bool ScriptedOperator::finished() const {
  return phase_ >= plan_.size();
}

int ScriptedOperator::timeouts() const {
  return ctx_->timeouts;
}

std::string ScriptedOperator::current() const {
  if (finished()) {
    return "done";
  }
  for (std::size_t i = 0; i < plan_[phase_].size(); ++i) {
    if (i >= done_.size() || !done_[i]) {
      return plan_[phase_][i]->describe();
    }
  }
  return "";
}

void ScriptedOperator::sample(const Observation& obs, io::OperatorInput<double>& in) {
  OperatorContext& ctx = *ctx_;
  const double prev_t = ctx.obs.t_s;
  ctx.obs = obs;
  if (obs.t_s > prev_t) {
    ctx.dt_s = obs.t_s - prev_t;
  }
  for (HandRig& h : ctx.hands) {
    h.grip = false;
    h.menu = false;
    h.pad = {0.0, 0.0};
    h.pad_pressed = false;
  }
  ctx.right_pad_claimed = false;

  // The control origin the core stores on engaging, as the person remembers it.
  for (std::size_t s = 0; s < 2; ++s) {
    const bool eng = obs.status->arms[s].engaged;
    HandTrack& tr = ctx.tracks[s];
    if (eng && !tr.engaged) {
      tr.controller_at_engage_base = stage_to_robot() * ctx.hands[s].position_stage;
      tr.hand_at_engage_torso =
          obs.plant->torso_pose().inverse() * obs.plant->gripper_pose(s).translation;
      tr.bias_m = Vec3::Zero();
    }
    tr.engaged = eng;
  }

  if (phase_ < plan_.size()) {
    Phase& phase = plan_[phase_];
    if (done_.size() != phase.size()) {
      done_.assign(phase.size(), false);
      started_s_.assign(phase.size(), -1.0);
    }
    for (std::size_t i = 0; i < phase.size(); ++i) {
      if (done_[i]) {
        continue;
      }
      if (started_s_[i] < 0.0) {
        started_s_[i] = obs.t_s;
      }
      done_[i] = phase[i]->step(ctx);
      if (!done_[i] && obs.t_s - started_s_[i] > ctx.style.action_timeout_s) {
        done_[i] = true;
        ++ctx.timeouts;
      }
      if (strategy_ == Strategy::kSequential) {
        break;  // one thing at a time
      }
    }
    if (std::all_of(done_.begin(), done_.end(), [](bool d) { return d; })) {
      ++phase_;
      done_.clear();
    }
  }
  // A coordinating operator keeps watching what it last looked at.
  if (strategy_ == Strategy::kCoordinated && ctx.gaze) {
    look_toward_target(ctx, ctx.gaze(obs));
  }

  // The rig delivers a new sample at its own frame rate; between frames the core sees the
  // previous sample again (same sequence).
  const auto frame = static_cast<std::uint32_t>(std::floor(obs.t_s * ctx.style.rig_rate_hz + 1e-9));
  if (in.sequence != 0 && frame == last_frame_) {
    return;
  }
  last_frame_ = frame;
  ++in.sequence;
  in.device = io::InputDevice::kViveWand;
  const Mat3& c = stage_to_robot();
  const Mat3 head_robot = math::rot_z(ctx.head_yaw_rad) * math::rot_y(ctx.head_pitch_rad);
  in.head.pose = math::to_msg(Pose3{c.transpose() * head_robot * c, ctx.head_position_stage});
  in.head.tracked = true;
  for (std::size_t s = 0; s < 2; ++s) {
    const HandRig& h = ctx.hands[s];
    io::ControllerInput<double>& ci = in.hands[s];
    ci.pose.pose = math::to_msg(Pose3{h.rotation_stage, h.position_stage});
    ci.pose.tracked = true;
    ci.grip = h.grip ? 1.0 : 0.0;
    ci.trigger = h.trigger ? 1.0 : 0.0;
    ci.menu = h.menu;
    ci.pad = h.pad;
    ci.pad_pressed = h.pad_pressed;
  }
}

}  // namespace teleop::host_sim

#include "host_sim/scripted_operator.hpp"

#include <algorithm>
#include <cmath>

#include "host_sim/operator_context.hpp"

namespace teleop::host_sim {

namespace {
using Mat3 = math::Mat3<double>;
constexpr double kTwoPi = 6.283185307179586;
}  // namespace

double uniform(std::mt19937& rng) {
  // From the generator's raw 32 bits (fully specified), not a std:: distribution, whose
  // algorithm differs between standard libraries: a person is the same person everywhere.
  return (static_cast<double>(rng()) + 0.5) / 4294967296.0;
}

Vec3 ScriptedOperator::tremor(std::size_t side, double t_s) const {
  const OperatorStyle& st = ctx_->style;
  if (st.tremor_m <= 0.0) {
    return Vec3::Zero();
  }
  // Each axis a sine at the tremor frequency with its own phase, and a slower beat, so the
  // hand traces a small wandering ellipse rather than a line.
  const std::array<double, 3>& ph = tremor_phase_[side];
  const double w = kTwoPi * st.tremor_hz * t_s;
  return st.tremor_m *
         Vec3(std::sin(w + ph[0]), std::sin(1.07 * w + ph[1]), std::sin(0.93 * w + ph[2]));
}

ScriptedOperator::ScriptedOperator(Plan plan, Strategy strategy, std::uint32_t seed,
                                   OperatorStyle style)
    : ctx_(std::make_unique<OperatorContext>()), plan_(std::move(plan)), strategy_(strategy) {
  ctx_->style = style;
  ctx_->strategy = strategy;
  ctx_->rng.seed(seed);
  if (style.tremor_m > 0.0) {
    for (auto& hand : tremor_phase_) {
      for (double& p : hand) {
        p = kTwoPi * uniform(ctx_->rng);
      }
    }
  }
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

  const OperatorStyle& st = ctx.style;
  // A distraction: the person stops (hands still, nothing pressed) for a while. Drawn only
  // for a person who has them, so the fixed operators' random stream is unchanged.
  if (st.distraction_per_min > 0.0 && obs.t_s >= distracted_until_s_ &&
      uniform(ctx.rng) < st.distraction_per_min / 60.0 * ctx.dt_s) {
    distracted_until_s_ = obs.t_s + st.distraction_s * (0.5 + uniform(ctx.rng));
  }
  const bool distracted = obs.t_s < distracted_until_s_;
  if (phase_ < plan_.size() && !distracted) {
    Phase& phase = plan_[phase_];
    if (done_.size() != phase.size()) {
      done_.assign(phase.size(), false);
      started_s_.assign(phase.size(), -1.0);
      phase_drawn_ = false;
    }
    if (!phase_drawn_) {
      phase_coordinated_ =
          st.overlap < 0.0 ? strategy_ == Strategy::kCoordinated : uniform(ctx.rng) < st.overlap;
      phase_drawn_ = true;
    }
    for (std::size_t i = 0; i < phase.size(); ++i) {
      if (done_[i]) {
        continue;
      }
      if (started_s_[i] < 0.0) {
        started_s_[i] = obs.t_s;
      }
      // A person takes a moment to start each step (the reaction time).
      if (obs.t_s - started_s_[i] >= st.reaction_s) {
        done_[i] = phase[i]->step(ctx);
      }
      if (!done_[i] && obs.t_s - started_s_[i] > st.action_timeout_s) {
        done_[i] = true;
        ++ctx.timeouts;
      }
      if (!phase_coordinated_) {
        break;  // one thing at a time
      }
    }
    if (std::all_of(done_.begin(), done_.end(), [](bool d) { return d; })) {
      ++phase_;
      done_.clear();
    }
  }
  // A coordinating operator keeps watching what it last looked at.
  if (phase_coordinated_ && ctx.gaze && !distracted) {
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
    ci.pose.pose = math::to_msg(Pose3{h.rotation_stage, h.position_stage + tremor(s, obs.t_s)});
    ci.pose.tracked = true;
    ci.grip = h.grip ? 1.0 : 0.0;
    ci.trigger = h.trigger ? 1.0 : 0.0;
    ci.menu = h.menu;
    ci.pad = h.pad;
    ci.pad_pressed = h.pad_pressed;
  }
}

}  // namespace teleop::host_sim

#pragma once
// Scripted IK solvers for the unit tests of ArmIkSchedule: they satisfy control::ArmIk (and
// control::SlicedIk) but answer whatever the test scripted, so that the schedule's accept /
// reject rules and its glide are tested exactly. Their chain is a real ChainKinematics; the
// point arm below makes its FK trivial. Then the tests' helpers: joints, answers, a schedule
// and a hand target that counts its calls.

#include <array>
#include <cstddef>

#include "firmware/control/arm_ik_concept.hpp"
#include "firmware/control/arm_ik_schedule.hpp"
#include "firmware/kinematics/chain.hpp"
#include "firmware/kinematics/ik_result.hpp"
#include "tests/control/blocks/block_support.hpp"

namespace teleop::control::block_testing {

inline constexpr std::size_t kJoints = kinematics::kArmJoints;

/// Seven joints at the torso link's origin, all turning about z, soft limits [-1, 1] rad, the
/// tool at the origin: FK(q) = (Rz(sum q), 0). From q = 0 the command's error to a target at
/// translation t with identity rotation is exactly |t| m and 0 rad.
inline constexpr kinematics::ArmSpec kPointArm = [] {
  kinematics::ArmSpec a{};
  for (auto& j : a.joints) {
    j = kinematics::JointSpec{"j", {}, {0, 0, 1}, -1.0, 1.0, 0.0, 1.0};
  }
  return a;
}();

/// What the scripted solvers answer, and what they saw. One per scalar; each test resets it.
template <class S>
struct IkScript {
  kinematics::IkResult<S, kJoints> answer{};     ///< the answer of solve() / a finished job
  kinematics::IkResult<S, kJoints> concluded{};  ///< the answer of conclude()
  int steps = 1;                                 ///< sliced: resume() calls a job needs to finish
  int answer_after = -1;  ///< sliced: has_answer() once this many resumes ran (-1: never)
  int solves = 0;         ///< solve() or start() calls
  int resumes = 0;
  int concludes = 0;
  int last_budget = -1;
  std::array<S, kJoints> last_seed{};
  math::Pose<S> last_target{};  ///< the target of the latest solve() / start()
};

template <class S>
IkScript<S>& ik_script() {
  static IkScript<S> s;
  return s;
}

/// A one-call solver: solve() returns the script's answer.
template <class S>
class ScriptedIk {
 public:
  using Joints = std::array<S, kJoints>;

  explicit ScriptedIk(const kinematics::ArmSpec& spec) noexcept : chain_(spec) {}

  kinematics::IkResult<S, kJoints> solve(const math::Pose<S>& target,
                                         const Joints& q_prev) const noexcept {
    IkScript<S>& s = ik_script<S>();
    ++s.solves;
    s.last_seed = q_prev;
    s.last_target = target;
    return s.answer;
  }

  const kinematics::ChainKinematics<S, kJoints>& chain() const noexcept { return chain_; }

 private:
  kinematics::ChainKinematics<S, kJoints> chain_;
};

/// A solver with a sliced search: a job needs `steps` resumes (one per call, whatever the
/// budget), has an answer in hand after `answer_after` of them, and conclude() answers
/// `concluded`.
template <class S>
class SlicedScriptedIk : public ScriptedIk<S> {
 public:
  using Joints = std::array<S, kJoints>;
  struct Job {
    int left = 0;
    int done = 0;
    kinematics::IkResult<S, kJoints> r{};
    const kinematics::IkResult<S, kJoints>& result() const noexcept { return r; }
  };

  using ScriptedIk<S>::ScriptedIk;

  void start(const math::Pose<S>& target, const Joints& q_prev, Job& job) const noexcept {
    IkScript<S>& s = ik_script<S>();
    ++s.solves;
    s.last_seed = q_prev;
    s.last_target = target;
    job.left = s.steps;
    job.done = 0;
    job.r = s.answer;
  }
  bool resume(Job& job, int budget) const noexcept {
    IkScript<S>& s = ik_script<S>();
    ++s.resumes;
    s.last_budget = budget;
    --job.left;
    ++job.done;
    return job.left <= 0;
  }
  bool has_answer(const Job& job) const noexcept {
    const IkScript<S>& s = ik_script<S>();
    return s.answer_after >= 0 && job.done >= s.answer_after;
  }
  void conclude(Job& job) const noexcept {
    IkScript<S>& s = ik_script<S>();
    ++s.concludes;
    job.r = s.concluded;
    job.left = 0;
  }
};

// ---- helpers for the schedule's tests ---------------------------------------------------

template <class S>
using Joints = std::array<S, kJoints>;

/// Joints with q[j] = v, the others 0.
template <class S = double>
Joints<S> one(std::size_t j, double v) {
  Joints<S> q{};
  q[j] = c<S>(v);
  return q;
}

template <class S = double>
kinematics::IkResult<S, kJoints> answer(const Joints<S>& q,
                                        kinematics::IkStatus st = kinematics::IkStatus::kSolved,
                                        double pos_err = 0.0, double rot_err = 0.0) {
  return {q, st, c<S>(pos_err), c<S>(rot_err)};
}

/// Max step 0.125 rad per tick on every joint, ik_jump 0.5 rad, catch-up off unless given
/// (its step [m + 0.1 m/rad] per IK tick).
template <class S = double, class Ik = ScriptedIk<S>>
ArmIkSchedule<S, Ik> schedule(int period = 1, int work = 0, double max_step = 0.125,
                              const kinematics::ArmSpec& spec = kPointArm,
                              double catch_up_step = 0.0) {
  Joints<S> steps{};
  steps.fill(c<S>(max_step));
  ik_script<S>() = {};
  return ArmIkSchedule<S, Ik>(spec, steps, c<S>(0.5), period, work, c<S>(catch_up_step));
}

/// The hand target: 0.25 m from the point arm's tool, identity rotation; counts its calls.
template <class S>
struct Target {
  int* calls;
  math::Pose<S> operator()() const {
    ++*calls;
    math::Pose<S> p;
    p.translation = math::Vec3<S>(c<S>(0.25), S(0), S(0));
    return p;
  }
};

/// Calls of the latest target() functor.
inline int g_target_calls = 0;
/// A fresh hand target (resets the call count).
template <class S = double>
Target<S> target() {
  g_target_calls = 0;
  return Target<S>{&g_target_calls};
}

static_assert(ArmIk<ScriptedIk<double>, double>);
static_assert(!SlicedIk<ScriptedIk<double>, double>);
static_assert(SlicedIk<SlicedScriptedIk<double>, double>);

}  // namespace teleop::control::block_testing

// BM_KdlNrJl/<tiago|srs|g1>[/warm]: KDL's ChainIkSolverPos_NR_JL (Newton-Raphson with joint
// limits, KDL's defaults: 100 iterations; eps 1e-5 as in TRAC-IK's tests) on the same chains
// (built from the same robots::ArmSpec data, soft limits) and the same targets as BM_Ik.
// Host-only: KDL allocates.

#include <benchmark/benchmark.h>

#include <kdl/chain.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainiksolverpos_nr_jl.hpp>
#include <kdl/chainiksolvervel_pinv.hpp>

#include "firmware/robots/g1.hpp"
#include "firmware/robots/srs_reference.hpp"
#include "firmware/robots/tiago.hpp"
#include "tests/bench/kinematics/bench_targets.hpp"

namespace teleop::bench {
namespace {

KDL::Frame to_kdl(const math::OriginSpec& o) {
  return KDL::Frame(KDL::Rotation::RPY(o.rpy_rad[0], o.rpy_rad[1], o.rpy_rad[2]),
                    KDL::Vector(o.xyz_m[0], o.xyz_m[1], o.xyz_m[2]));
}

// As kdl_parser builds a chain from a URDF: joint i sits at its origin, its axis in the
// parent frame, and the segment ends at that origin (KDL folds pose(0)^-1 in).
KDL::Chain to_kdl(const robots::ArmSpec& arm) {
  KDL::Chain chain;
  for (const kinematics::JointSpec& j : arm.joints) {
    const KDL::Frame f = to_kdl(j.origin);
    const KDL::Vector axis = f.M * KDL::Vector(j.axis[0], j.axis[1], j.axis[2]);
    chain.addSegment(KDL::Segment(j.name, KDL::Joint(j.name, f.p, axis, KDL::Joint::RotAxis), f));
  }
  chain.addSegment(KDL::Segment("tool", KDL::Joint(KDL::Joint::None), to_kdl(arm.tool)));
  return chain;
}

void run(benchmark::State& state, const robots::ArmSpec& arm, bool warm) {
  const TargetSet t = make_targets(arm, warm, warm ? 202 : 101);
  const KDL::Chain chain = to_kdl(arm);
  KDL::JntArray lo(7);
  KDL::JntArray hi(7);
  for (unsigned i = 0; i < 7; ++i) {
    lo(i) = arm.joints[i].soft_lower_rad();
    hi(i) = arm.joints[i].soft_upper_rad();
  }
  KDL::ChainFkSolverPos_recursive fk(chain);
  KDL::ChainIkSolverVel_pinv vel(chain);
  KDL::ChainIkSolverPos_NR_JL ik(chain, lo, hi, fk, vel, 100, kSolveTolerance);
  const kinematics::ChainKinematics<double, 7> exact(arm);
  Tally tally;
  tally.times_us.reserve(kTargets);
  KDL::JntArray q_prev(7);
  KDL::JntArray cold(7);
  for (unsigned i = 0; i < 7; ++i) {
    q_prev(i) = t.q[0][i];
    cold(i) = t.cold_seed[i];
  }
  KDL::JntArray q_out(7);
  std::size_t k = 0;
  for (auto _ : state) {
    const math::Pose<double>& p = t.pose[k];
    const KDL::Frame target(KDL::Rotation(p.rotation(0, 0), p.rotation(0, 1), p.rotation(0, 2),
                                          p.rotation(1, 0), p.rotation(1, 1), p.rotation(1, 2),
                                          p.rotation(2, 0), p.rotation(2, 1), p.rotation(2, 2)),
                            KDL::Vector(p.translation.x(), p.translation.y(), p.translation.z()));
    const Clock::time_point a = Clock::now();
    const int rc = ik.CartToJnt(warm ? q_prev : cold, target, q_out);
    const Clock::time_point b = Clock::now();
    benchmark::DoNotOptimize(rc);
    tally.times_us.push_back(micros(a, b));
    std::array<double, 7> q{};
    for (unsigned i = 0; i < 7; ++i) {
      q[i] = q_out(i);
    }
    const math::Pose<double> x = exact.fk(q);
    tally.add((x.translation - p.translation).norm(),
              math::rotation_angle_between(x.rotation, p.rotation));
    if (warm) {
      q_prev = q_out;
    }
    k = (k + 1) % t.pose.size();
  }
  state.counters["solve_rate"] = static_cast<double>(tally.solved) / tally.solves;
  state.counters["max_error_m"] = tally.max_error_m;
  state.counters["median_us"] = tally.median_us();
}

void tiago_cold(benchmark::State& s) {
  run(s, robots::kTiagoSpec.arms[robots::kRight], false);
}
void tiago_warm(benchmark::State& s) {
  run(s, robots::kTiagoSpec.arms[robots::kRight], true);
}
void srs_cold(benchmark::State& s) {
  run(s, robots::kSrsSpec.arms[robots::kRight], false);
}
void srs_warm(benchmark::State& s) {
  run(s, robots::kSrsSpec.arms[robots::kRight], true);
}
void g1_cold(benchmark::State& s) {
  run(s, robots::kG1Spec.arms[robots::kRight], false);
}
void g1_warm(benchmark::State& s) {
  run(s, robots::kG1Spec.arms[robots::kRight], true);
}

BENCHMARK(tiago_cold)
    ->Name("BM_KdlNrJl/tiago")
    ->Iterations(kTargets)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(tiago_warm)
    ->Name("BM_KdlNrJl/tiago/warm")
    ->Iterations(kTargets)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(srs_cold)->Name("BM_KdlNrJl/srs")->Iterations(kTargets)->Unit(benchmark::kMicrosecond);
BENCHMARK(srs_warm)
    ->Name("BM_KdlNrJl/srs/warm")
    ->Iterations(kTargets)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(g1_cold)->Name("BM_KdlNrJl/g1")->Iterations(kTargets)->Unit(benchmark::kMicrosecond);
BENCHMARK(g1_warm)->Name("BM_KdlNrJl/g1/warm")->Iterations(kTargets)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace teleop::bench

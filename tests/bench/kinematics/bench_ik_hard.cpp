// BM_IkHard/<profile>/<family>[/float]: today's solvers (right arm; tiago_left: TIAGo's left) on
// the target families of tests/kinematics/hard_targets.hpp (boundary, singular, limits, interior),
// every target the FK pose of an in-limit configuration, so reachable by construction. Cold: seed =
// mid-range joints, as BM_Ik/*/cold. One pass over the family per run (Iterations(1)), each solve
// timed. BM_IkWarmPath/<profile>[/float]: a hand at 1 m/s sampled at 500 Hz (2 mm tool steps along
// a smooth path), seed = the previous answer.
// Counters: solve_rate (position and orientation error both <= 1e-5 on the exact chain in
// double, joints inside the solver's own soft limits: a float answer at a limit is the
// float-rounded limit), max_error_m (worst position error over all
// targets), max_error_solved_m (over the solved ones), p50_us, p99_us, max_us, targets,
// status_solved_rate (the share the solver itself calls kSolved, at its own tolerance: 1e-9
// in double, 1e-4 in float), out_of_reach and orientation_unreachable (statuses returned for
// these reachable targets),
// and per part of the family's construction rate.<part> and oor.<part> (kOutOfReach count).

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstddef>
#include <string>
#include <vector>

#include "firmware/kinematics/g1_ik.hpp"
#include "firmware/kinematics/srs_ik.hpp"
#include "firmware/kinematics/tiago_ik.hpp"
#include "firmware/robots/g1.hpp"
#include "firmware/robots/srs_reference.hpp"
#include "firmware/robots/tiago.hpp"
#include "tests/bench/kinematics/bench_targets.hpp"
#include "tests/kinematics/hard_targets.hpp"

namespace teleop::bench {
namespace {

namespace ht = kinematics::hard_targets;

template <class S, class From, std::size_t N>
std::array<S, N> cast(const std::array<From, N>& q) {
  std::array<S, N> out{};
  for (std::size_t i = 0; i < N; ++i) {
    out[i] = static_cast<S>(q[i]);
  }
  return out;
}

/// Runs `ik` over `family` (warm: seed = previous answer, starting at the first truth) and
/// sets the counters.
template <class S, class Ik>
void run(benchmark::State& state, const robots::ArmSpec& arm, const ht::TargetFamily& family,
         bool warm) {
  const Ik ik(arm);
  const kinematics::ChainKinematics<double, 7> exact(arm);
  std::vector<math::Pose<S>> targets;
  targets.reserve(family.pose.size());
  for (const auto& p : family.pose) {
    targets.push_back(
        math::Pose<S>{p.rotation.template cast<S>(), p.translation.template cast<S>()});
  }
  std::array<S, 7> mid{};
  for (std::size_t i = 0; i < 7; ++i) {
    mid[i] = static_cast<S>((exact.lower(i) + exact.upper(i)) / 2.0);
  }
  std::vector<double> us;
  std::vector<int> part_solved(family.part_names.size());
  std::vector<int> part_oor(family.part_names.size());
  std::vector<int> part_count(family.part_names.size());
  int solved = 0;
  int status_solved = 0;
  int out_of_reach = 0;
  int orientation_unreachable = 0;
  double max_err = 0.0;
  double max_err_solved = 0.0;
  for (auto _ : state) {
    us.clear();
    solved = status_solved = out_of_reach = orientation_unreachable = 0;
    max_err = max_err_solved = 0.0;
    std::fill(part_solved.begin(), part_solved.end(), 0);
    std::fill(part_oor.begin(), part_oor.end(), 0);
    std::fill(part_count.begin(), part_count.end(), 0);
    std::array<S, 7> seed = warm ? cast<S>(family.q.front()) : mid;
    for (std::size_t k = 0; k < targets.size(); ++k) {
      const Clock::time_point a = Clock::now();
      const kinematics::IkResult<S, 7> r = ik.solve(targets[k], seed);
      const Clock::time_point b = Clock::now();
      benchmark::DoNotOptimize(r);
      us.push_back(micros(a, b));
      const std::array<double, 7> q = cast<double>(r.q);
      const math::Pose<double> x = exact.fk(q);
      const double pe = (x.translation - family.pose[k].translation).norm();
      const double oe = math::rotation_angle_between(x.rotation, family.pose[k].rotation);
      max_err = std::max(max_err, pe);
      const std::size_t part = family.part[k];
      ++part_count[part];
      if (pe <= kSolveTolerance && oe <= kSolveTolerance && ik.chain().within_limits(r.q)) {
        ++solved;
        ++part_solved[part];
        max_err_solved = std::max(max_err_solved, pe);
      }
      status_solved += r.status == kinematics::IkStatus::kSolved ? 1 : 0;
      const int oor = r.status == kinematics::IkStatus::kOutOfReach ? 1 : 0;
      out_of_reach += oor;
      part_oor[part] += oor;
      orientation_unreachable += r.status == kinematics::IkStatus::kOrientationUnreachable ? 1 : 0;
      if (warm) {
        seed = r.q;
      }
    }
  }
  std::sort(us.begin(), us.end());
  const auto pct = [&](double f) {
    return us[static_cast<std::size_t>(f * static_cast<double>(us.size() - 1))];
  };
  const auto n = static_cast<double>(targets.size());
  state.counters["targets"] = n;
  state.counters["solve_rate"] = static_cast<double>(solved) / n;
  state.counters["max_error_m"] = max_err;
  state.counters["max_error_solved_m"] = max_err_solved;
  state.counters["p50_us"] = pct(0.5);
  state.counters["p99_us"] = pct(0.99);
  state.counters["max_us"] = us.back();
  state.counters["status_solved_rate"] = static_cast<double>(status_solved) / n;
  state.counters["out_of_reach"] = out_of_reach;
  state.counters["orientation_unreachable"] = orientation_unreachable;
  if (family.part_names.size() > 1) {
    for (std::size_t i = 0; i < family.part_names.size(); ++i) {
      std::string rate = "rate.";
      std::string oor = "oor.";
      state.counters[rate.append(family.part_names[i])] =
          static_cast<double>(part_solved[i]) / static_cast<double>(part_count[i]);
      state.counters[oor.append(family.part_names[i])] = part_oor[i];
    }
  }
}

struct Profile {
  const char* name;
  const robots::ArmSpec* arm;
};

template <class S>
void solve_with(const char* profile, benchmark::State& state, const robots::ArmSpec& arm,
                const ht::TargetFamily& family, bool warm) {
  const std::string p(profile);
  if (p == "tiago" || p == "tiago_left") {
    run<S, kinematics::TiagoArmIk<S>>(state, arm, family, warm);
  } else if (p == "srs") {
    run<S, kinematics::SrsArmIk<S>>(state, arm, family, warm);
  } else {
    run<S, kinematics::G1ArmIk<S>>(state, arm, family, warm);
  }
}

template <class S>
void register_profile(const Profile& profile, const char* suffix) {
  const kinematics::ChainKinematics<double, 7> chain(*profile.arm);
  for (const ht::Family f : ht::kFamilies) {
    std::string name = "BM_IkHard/";
    name.append(profile.name).append("/").append(ht::family_name(f)).append(suffix);
    benchmark::RegisterBenchmark(name.c_str(),
                                 [profile, f](benchmark::State& s) {
                                   const kinematics::ChainKinematics<double, 7> c(*profile.arm);
                                   solve_with<S>(profile.name, s, *profile.arm,
                                                 ht::make_family(c, f), false);
                                 })
        ->Iterations(1)
        ->Unit(benchmark::kMicrosecond);
  }
  std::string name = "BM_IkWarmPath/";
  name.append(profile.name).append(suffix);
  benchmark::RegisterBenchmark(name.c_str(),
                               [profile](benchmark::State& s) {
                                 const kinematics::ChainKinematics<double, 7> c(*profile.arm);
                                 solve_with<S>(profile.name, s, *profile.arm, ht::hand_path(c),
                                               true);
                               })
      ->Iterations(1)
      ->Unit(benchmark::kMicrosecond);
}

const bool kRegistered = [] {
  const std::array<Profile, 4> profiles{{{"tiago", &robots::kTiagoSpec.arms[robots::kRight]},
                                         {"srs", &robots::kSrsSpec.arms[robots::kRight]},
                                         {"g1", &robots::kG1Spec.arms[robots::kRight]},
                                         {"tiago_left", &robots::kTiagoSpec.arms[robots::kLeft]}}};
  for (const Profile& p : profiles) {
    register_profile<double>(p, "");
  }
  for (const Profile& p : profiles) {
    register_profile<float>(p, "/float");
  }
  return true;
}();

}  // namespace
}  // namespace teleop::bench

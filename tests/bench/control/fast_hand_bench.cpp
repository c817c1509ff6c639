// BM_TickFastHand/<profile>/<scalar>/<catch_up|off>: one full Core tick while the right
// hand swings 20 cm sideways and back at 3 m/s (faster than the joints), the left hand
// still: the ticks the catch-up waypoints cost (docs/control-loop.md, "Catch-up"). `off`
// is the same loop with arm_catch_up_mps = 0 (the hand itself solved every IK tick).
#include <benchmark/benchmark.h>

#include <cmath>

#include "firmware/control/core.hpp"
#include "firmware/math/fixed_point.hpp"
#include "firmware/profiles/profiles.hpp"
#include "tests/support/clear_scan.hpp"

namespace {

using namespace teleop;

template <class S, class Profile>
void BM_TickFastHand(benchmark::State& bs, double catch_up_mps) {
  control::ControlParams p = Profile::kDefaultParams;
  p.arm_catch_up_mps = catch_up_mps;
  control::Core<S, Profile> core(p);
  io::OperatorInput<S> in{};
  io::RobotState<S> st{};
  for (std::size_t i = 0; i < 2; ++i) {
    for (std::size_t j = 0; j < 7; ++j) {
      st.arm_q_rad[i][j] = math::from_double<S>(Profile::kSpec.home_q_rad[i][j]);
    }
  }
  test_support::fill_clear_scan(st.scan);
  in.head.tracked = true;
  in.head.pose.position_m = {S(0), math::from_double<S>(1.6), S(0)};
  const double side_x[2] = {-0.2, 0.2};
  for (std::size_t i = 0; i < 2; ++i) {
    in.hands[i].pose.tracked = true;
    in.hands[i].pose.pose.position_m = {math::from_double<S>(side_x[i]), math::from_double<S>(1.1),
                                        math::from_double<S>(-0.3)};
  }
  std::uint32_t seq = 1;
  for (int k = 0; k < 4; ++k) {  // engage both arms (press, release)
    in.sequence = ++seq;
    const S g = (k == 1) ? S(1) : S(0);
    in.hands[0].grip = g;
    in.hands[1].grip = g;
    st.arm_q_rad = core.step(in, st).command.arm_q_rad;
  }
  const double dt = 1.0 / p.tick_rate_hz;
  const double period_s = 2.0 * 0.2 / 3.0 + 0.6;  // out and back at 3 m/s, then 0.6 s still
  std::uint32_t k = 0;
  for (auto _ : bs) {
    const double t = std::fmod(static_cast<double>(k) * dt, period_s);
    const double x = t < 0.2 / 3.0 ? 3.0 * t : (t < 0.4 / 3.0 ? 0.4 - 3.0 * t : 0.0);
    in.hands[1].pose.pose.position_m[0] = math::from_double<S>(0.2 + x);  // OpenXR +x: out
    in.sequence = ++seq;
    const auto out = core.step(in, st);
    st.arm_q_rad = out.command.arm_q_rad;
    benchmark::DoNotOptimize(out);
    ++k;
  }
}

/// One benchmark per profile, scalar and catch-up setting.
template <class S, class Profile, bool kCatchUp>
void BM_Case(benchmark::State& bs) {
  BM_TickFastHand<S, Profile>(bs, kCatchUp ? 2.0 : 0.0);
}

BENCHMARK(BM_Case<double, profiles::TiagoProfile, true>)
    ->Name("BM_TickFastHand/tiago/double/catch_up");
BENCHMARK(BM_Case<double, profiles::TiagoProfile, false>)->Name("BM_TickFastHand/tiago/double/off");
BENCHMARK(BM_Case<math::Q16_16, profiles::TiagoMcuProfile, true>)
    ->Name("BM_TickFastHand/tiago_mcu/q16/catch_up");
BENCHMARK(BM_Case<math::Q16_16, profiles::TiagoMcuProfile, false>)
    ->Name("BM_TickFastHand/tiago_mcu/q16/off");
BENCHMARK(BM_Case<double, profiles::G1Profile, true>)->Name("BM_TickFastHand/g1/double/catch_up");
BENCHMARK(BM_Case<double, profiles::G1Profile, false>)->Name("BM_TickFastHand/g1/double/off");

}  // namespace

// BM_Tick/<profile>/<scalar>: one full Core tick with both arms engaged and moving, the
// base driven and the head turning (the scan is static, as between two LiDAR frames).
// tiago_mcu is profiles::TiagoMcuProfile (each tick solves one arm's IK).
#include <benchmark/benchmark.h>

#include <cmath>

#include "firmware/control/core.hpp"
#include "firmware/math/fixed_point.hpp"
#include "firmware/profiles/profiles.hpp"
#include "tests/support/clear_scan.hpp"

namespace {

using namespace teleop;

template <class S, class Profile>
void BM_Tick(benchmark::State& bs) {
  control::Core<S, Profile> core;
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
  // Engage both arms (press, release).
  for (int k = 0; k < 4; ++k) {
    in.sequence = ++seq;
    const S g = (k == 1) ? S(1) : S(0);
    in.hands[0].grip = g;
    in.hands[1].grip = g;
    const auto out = core.step(in, st);
    st.arm_q_rad = out.command.arm_q_rad;
  }
  in.hands[0].pad = {S(0), math::from_double<S>(0.8)};
  in.hands[0].pad_pressed = true;
  std::uint32_t k = 0;
  double engaged_ticks = 0.0;
  for (auto _ : bs) {
    // A slow circle (2 mm per tick at most) for each hand, a slow head yaw.
    const double w = 0.004 * static_cast<double>(k % 100000U);
    for (std::size_t i = 0; i < 2; ++i) {
      in.hands[i].pose.pose.position_m[1] = math::from_double<S>(1.1 + 0.05 * std::sin(w));
      in.hands[i].pose.pose.position_m[2] = math::from_double<S>(-0.3 + 0.05 * std::cos(w));
    }
    const double yaw = 0.3 * std::sin(0.5 * w);
    in.head.pose.orientation_wxyz = {math::from_double<S>(std::cos(yaw / 2)), S(0),
                                     math::from_double<S>(std::sin(yaw / 2)), S(0)};
    in.sequence = ++seq;
    const auto out = core.step(in, st);
    st.arm_q_rad = out.command.arm_q_rad;
    benchmark::DoNotOptimize(out);
    engaged_ticks += (out.status.arms[0].engaged && out.status.arms[1].engaged) ? 1.0 : 0.0;
    ++k;
  }
  bs.counters["sizeof_Core_B"] = static_cast<double>(sizeof(core));
  // Sanity: the fraction of ticks with both arms engaged (1 = the intended workload).
  bs.counters["both_engaged"] = k > 0U ? engaged_ticks / static_cast<double>(k) : 0.0;
}

BENCHMARK(BM_Tick<double, profiles::TiagoProfile>)->Name("BM_Tick/tiago/double");
BENCHMARK(BM_Tick<float, profiles::TiagoProfile>)->Name("BM_Tick/tiago/float");
BENCHMARK(BM_Tick<math::Q16_16, profiles::TiagoProfile>)->Name("BM_Tick/tiago/q16");
// The microcontroller schedule (arms taking turns, 4 work units per IK tick) on the host.
BENCHMARK(BM_Tick<math::Q16_16, profiles::TiagoMcuProfile>)->Name("BM_Tick/tiago_mcu/q16");
BENCHMARK(BM_Tick<double, profiles::TiagoMcuProfile>)->Name("BM_Tick/tiago_mcu/double");
BENCHMARK(BM_Tick<double, profiles::G1Profile>)->Name("BM_Tick/g1/double");
BENCHMARK(BM_Tick<float, profiles::G1Profile>)->Name("BM_Tick/g1/float");
BENCHMARK(BM_Tick<double, profiles::SrsProfile>)->Name("BM_Tick/srs/double");
BENCHMARK(BM_Tick<float, profiles::SrsProfile>)->Name("BM_Tick/srs/float");

}  // namespace

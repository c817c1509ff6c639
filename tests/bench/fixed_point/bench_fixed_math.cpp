// ns/op of sin, cos, atan2, sqrt, acos: ours in Q16.16 (integer only), std:: in float and
// double, and libfixmath's fix16_* (Q16.16, the peer the issue names). Each benchmark also
// reports its function's max error against double in Q16.16 LSB (2^-16) as user counters:
// max_lsb_pi over [-pi, pi] (sin/cos) or the natural domain, max_lsb_all over the whole Q16.16
// range where the function accepts it. Errors of float are measured the same way (in LSB of
// 2^-16) for scale.

#include <benchmark/benchmark.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <random>

#include "firmware/math/scalar.hpp"

#if defined(TELEOP_HAVE_LIBFIXMATH)
#include <libfixmath/fix16.h>
#endif

namespace {

using teleop::math::Q16_16;
constexpr double kLsb = 1.0 / 65536.0;
constexpr std::size_t kBatch = 1024;
constexpr benchmark::IterationCount kBatchItems = 1024;

/// Raw Q16.16 inputs: uniform in [lo, hi] (deterministic).
std::array<std::int32_t, kBatch> raw_inputs(double lo, double hi, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(lo, hi);
  std::array<std::int32_t, kBatch> out{};
  for (auto& r : out) r = Q16_16(u(rng)).raw();
  return out;
}

// Uniform adapters: each takes and returns raw Q16.16 bits (the float/double ones convert,
// which is the cost a caller with Q16.16 data would pay; their timing loops below use native
// values instead).
struct Ours {
  static std::int32_t sin(std::int32_t x) { return teleop::math::sin(Q16_16::from_raw(x)).raw(); }
  static std::int32_t cos(std::int32_t x) { return teleop::math::cos(Q16_16::from_raw(x)).raw(); }
  static std::int32_t sqrt(std::int32_t x) { return teleop::math::sqrt(Q16_16::from_raw(x)).raw(); }
  static std::int32_t acos(std::int32_t x) { return teleop::math::acos(Q16_16::from_raw(x)).raw(); }
  static std::int32_t atan2(std::int32_t y, std::int32_t x) {
    return teleop::math::atan2(Q16_16::from_raw(y), Q16_16::from_raw(x)).raw();
  }
};

struct Float {
  static float f(std::int32_t x) { return static_cast<float>(x) * static_cast<float>(kLsb); }
  static std::int32_t q(float v) { return Q16_16(v).raw(); }
  static std::int32_t sin(std::int32_t x) { return q(std::sin(f(x))); }
  static std::int32_t cos(std::int32_t x) { return q(std::cos(f(x))); }
  static std::int32_t sqrt(std::int32_t x) { return q(std::sqrt(f(x))); }
  static std::int32_t acos(std::int32_t x) { return q(std::acos(f(x))); }
  static std::int32_t atan2(std::int32_t y, std::int32_t x) { return q(std::atan2(f(y), f(x))); }
};

#if defined(TELEOP_HAVE_LIBFIXMATH)
struct LibFixMath {
  static std::int32_t sin(std::int32_t x) { return fix16_sin(x); }
  static std::int32_t cos(std::int32_t x) { return fix16_cos(x); }
  static std::int32_t sqrt(std::int32_t x) { return fix16_sqrt(x); }
  static std::int32_t acos(std::int32_t x) { return fix16_acos(x); }
  static std::int32_t atan2(std::int32_t y, std::int32_t x) { return fix16_atan2(y, x); }
};
#endif

/// Max |f(x) - g(x)| in LSB over raw x in [lo, hi] with the given stride.
template <class F, class G>
double max_lsb(F f, G g, std::int64_t lo, std::int64_t hi, std::int64_t stride) {
  double worst = 0.0;
  for (std::int64_t r = lo; r <= hi; r += stride) {
    const auto x = static_cast<std::int32_t>(r);
    const double e = std::fabs(static_cast<double>(f(x)) * kLsb - g(static_cast<double>(x) * kLsb));
    worst = e > worst ? e : worst;
  }
  return worst / kLsb;
}

constexpr std::int64_t kPiRaw = 205887;
constexpr std::int64_t kAllLo = -2147483647;
constexpr std::int64_t kAllHi = 2147483647;

/// Max atan2 error over circles of radius 2^-8 .. 2^14 and a grid of small raw values.
template <class Impl>
double atan2_max_lsb() {
  double worst = 0.0;
  const auto probe = [&worst](std::int32_t y, std::int32_t x) {
    const double e = std::fabs(static_cast<double>(Impl::atan2(y, x)) * kLsb -
                               std::atan2(static_cast<double>(y), static_cast<double>(x)));
    worst = e > worst ? e : worst;
  };
  for (int k = -8; k <= 14; ++k) {
    for (int i = 0; i < 20000; ++i) {
      const double a = -3.14159265358979 + 6.28318530717958 * (i + 0.5) / 20000.0;
      probe(Q16_16(std::ldexp(std::sin(a), k)).raw(), Q16_16(std::ldexp(std::cos(a), k)).raw());
    }
  }
  for (std::int32_t y = -200; y <= 200; y += 3)
    for (std::int32_t x = -200; x <= 200; x += 3) probe(y, x);
  return worst / kLsb;
}

/// The accuracy counters of one function for one implementation.
template <class Impl>
void accuracy(benchmark::State& state, const char* fn) {
  const std::string f(fn);
  const auto dsin = [](double v) { return std::sin(v); };
  const auto dcos = [](double v) { return std::cos(v); };
  if (f == "sin") {
    state.counters["max_lsb_pi"] = max_lsb(Impl::sin, dsin, -kPiRaw, kPiRaw, 1);
    state.counters["max_lsb_all"] = max_lsb(Impl::sin, dsin, kAllLo, kAllHi, 4093);
  } else if (f == "cos") {
    state.counters["max_lsb_pi"] = max_lsb(Impl::cos, dcos, -kPiRaw, kPiRaw, 1);
    state.counters["max_lsb_all"] = max_lsb(Impl::cos, dcos, kAllLo, kAllHi, 4093);
  } else if (f == "sqrt") {
    state.counters["max_lsb_all"] = max_lsb(
        Impl::sqrt, [](double v) { return std::sqrt(v); }, 0, kAllHi, 509);
  } else if (f == "acos") {
    state.counters["max_lsb_all"] = max_lsb(
        Impl::acos, [](double v) { return std::acos(v); }, -65536, 65536, 1);
  } else {
    state.counters["max_lsb_all"] = atan2_max_lsb<Impl>();
  }
}

// ---- timing loops: each op on a batch of 1024 precomputed inputs, results kept alive ----

template <class Impl>
void unary_fixed(benchmark::State& state, const char* fn, std::int32_t (*op)(std::int32_t),
                 double lo, double hi) {
  const auto in = raw_inputs(lo, hi, 7);
  for (auto _ : state) {
    for (const std::int32_t x : in) benchmark::DoNotOptimize(op(x));
  }
  state.SetItemsProcessed(state.iterations() * kBatchItems);
  state.counters["ns_per_op"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * kBatch,
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  accuracy<Impl>(state, fn);
}

template <class Impl>
void atan2_fixed(benchmark::State& state) {
  const auto ys = raw_inputs(-2.0, 2.0, 8);
  const auto xs = raw_inputs(-2.0, 2.0, 9);
  for (auto _ : state) {
    for (std::size_t i = 0; i < kBatch; ++i) benchmark::DoNotOptimize(Impl::atan2(ys[i], xs[i]));
  }
  state.SetItemsProcessed(state.iterations() * kBatchItems);
  state.counters["ns_per_op"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * kBatch,
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  accuracy<Impl>(state, "atan2");
}

template <class T, class Op>
void native(benchmark::State& state, Op op, double lo, double hi, bool binary) {
  std::array<T, kBatch> a{};
  std::array<T, kBatch> b{};
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(lo, hi);
  for (std::size_t i = 0; i < kBatch; ++i) {
    a[i] = static_cast<T>(u(rng));
    b[i] = static_cast<T>(u(rng));
  }
  for (auto _ : state) {
    for (std::size_t i = 0; i < kBatch; ++i) {
      if (binary) {
        benchmark::DoNotOptimize(op(a[i], b[i]));
      } else {
        benchmark::DoNotOptimize(op(a[i], a[i]));
      }
    }
  }
  state.SetItemsProcessed(state.iterations() * kBatchItems);
  state.counters["ns_per_op"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * kBatch,
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

constexpr double kPi = 3.14159265358979323846;

// clang-format off
void BM_Q16_Sin(benchmark::State& s)   { unary_fixed<Ours>(s, "sin", Ours::sin, -kPi, kPi); }
void BM_Q16_Cos(benchmark::State& s)   { unary_fixed<Ours>(s, "cos", Ours::cos, -kPi, kPi); }
void BM_Q16_Sqrt(benchmark::State& s)  { unary_fixed<Ours>(s, "sqrt", Ours::sqrt, 0.0, 4.0); }
void BM_Q16_Acos(benchmark::State& s)  { unary_fixed<Ours>(s, "acos", Ours::acos, -1.0, 1.0); }
void BM_Q16_Atan2(benchmark::State& s) { atan2_fixed<Ours>(s); }
#if defined(TELEOP_HAVE_LIBFIXMATH)
void BM_LibFixMath_Sin(benchmark::State& s)   { unary_fixed<LibFixMath>(s, "sin", LibFixMath::sin, -kPi, kPi); }
void BM_LibFixMath_Cos(benchmark::State& s)   { unary_fixed<LibFixMath>(s, "cos", LibFixMath::cos, -kPi, kPi); }
void BM_LibFixMath_Sqrt(benchmark::State& s)  { unary_fixed<LibFixMath>(s, "sqrt", LibFixMath::sqrt, 0.0, 4.0); }
void BM_LibFixMath_Acos(benchmark::State& s)  { unary_fixed<LibFixMath>(s, "acos", LibFixMath::acos, -1.0, 1.0); }
void BM_LibFixMath_Atan2(benchmark::State& s) { atan2_fixed<LibFixMath>(s); }
#endif
void BM_Float_Sin(benchmark::State& s)   { native<float>(s, [](float x, float) { return std::sin(x); }, -kPi, kPi, false); accuracy<Float>(s, "sin"); }
void BM_Float_Cos(benchmark::State& s)   { native<float>(s, [](float x, float) { return std::cos(x); }, -kPi, kPi, false); accuracy<Float>(s, "cos"); }
void BM_Float_Sqrt(benchmark::State& s)  { native<float>(s, [](float x, float) { return std::sqrt(x); }, 0.0, 4.0, false); accuracy<Float>(s, "sqrt"); }
void BM_Float_Acos(benchmark::State& s)  { native<float>(s, [](float x, float) { return std::acos(x); }, -1.0, 1.0, false); accuracy<Float>(s, "acos"); }
void BM_Float_Atan2(benchmark::State& s) { native<float>(s, [](float y, float x) { return std::atan2(y, x); }, -2.0, 2.0, true); accuracy<Float>(s, "atan2"); }
void BM_Double_Sin(benchmark::State& s)   { native<double>(s, [](double x, double) { return std::sin(x); }, -kPi, kPi, false); }
void BM_Double_Cos(benchmark::State& s)   { native<double>(s, [](double x, double) { return std::cos(x); }, -kPi, kPi, false); }
void BM_Double_Sqrt(benchmark::State& s)  { native<double>(s, [](double x, double) { return std::sqrt(x); }, 0.0, 4.0, false); }
void BM_Double_Acos(benchmark::State& s)  { native<double>(s, [](double x, double) { return std::acos(x); }, -1.0, 1.0, false); }
void BM_Double_Atan2(benchmark::State& s) { native<double>(s, [](double y, double x) { return std::atan2(y, x); }, -2.0, 2.0, true); }
// clang-format on

BENCHMARK(BM_Q16_Sin);
BENCHMARK(BM_Q16_Cos);
BENCHMARK(BM_Q16_Atan2);
BENCHMARK(BM_Q16_Sqrt);
BENCHMARK(BM_Q16_Acos);
#if defined(TELEOP_HAVE_LIBFIXMATH)
BENCHMARK(BM_LibFixMath_Sin);
BENCHMARK(BM_LibFixMath_Cos);
BENCHMARK(BM_LibFixMath_Atan2);
BENCHMARK(BM_LibFixMath_Sqrt);
BENCHMARK(BM_LibFixMath_Acos);
#endif
BENCHMARK(BM_Float_Sin);
BENCHMARK(BM_Float_Cos);
BENCHMARK(BM_Float_Atan2);
BENCHMARK(BM_Float_Sqrt);
BENCHMARK(BM_Float_Acos);
BENCHMARK(BM_Double_Sin);
BENCHMARK(BM_Double_Cos);
BENCHMARK(BM_Double_Atan2);
BENCHMARK(BM_Double_Sqrt);
BENCHMARK(BM_Double_Acos);

}  // namespace

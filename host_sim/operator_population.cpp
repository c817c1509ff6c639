#include "host_sim/operator_population.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

namespace teleop::host_sim {

namespace {

constexpr double kTwoPi = 6.283185307179586;

double uniform_in(std::mt19937& rng, double lo, double hi) {
  return lo + (hi - lo) * uniform(rng);
}

// Box-Muller on the raw uniform draws.
double standard_normal(std::mt19937& rng) {
  const double u1 = uniform(rng);
  const double u2 = uniform(rng);
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(kTwoPi * u2);
}

// Log-normal with the given median and log-standard deviation, clamped to [lo, hi].
double log_normal(std::mt19937& rng, double median, double sigma, double lo, double hi) {
  return std::clamp(median * std::exp(sigma * standard_normal(rng)), lo, hi);
}

}  // namespace

OperatorStyle participant_style(std::uint32_t n) {
  // A fixed salt: participant 0 is not the generator's default stream.
  std::mt19937 rng(0x5EED0000U ^ (n * 2654435761U));
  OperatorStyle s;
  s.hand_speed_mps = log_normal(rng, 0.25, 0.25, 0.12, 0.45);
  s.fine_speed_mps = s.hand_speed_mps * uniform_in(rng, 0.25, 0.40);
  s.tremor_m = log_normal(rng, 0.0001, 0.5, 0.00002, 0.0003);
  s.tremor_hz = uniform_in(rng, 8.0, 12.0);
  s.overshoot = uniform_in(rng, 0.0, 0.15);
  s.reaction_s = log_normal(rng, 0.30, 0.30, 0.15, 0.90);
  // Triangular on [0, 1] with its mode at 0.5: most people overlap some components.
  s.overlap = 0.5 * (uniform(rng) + uniform(rng));
  s.distraction_per_min = uniform_in(rng, 0.0, 1.5);
  s.distraction_s = uniform_in(rng, 1.0, 3.0);
  return s;
}

std::string participant_json(const OperatorStyle& s) {
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "    \"hand_speed_mps\": %.6f,\n    \"fine_speed_mps\": %.6f,\n"
                "    \"tremor_m\": %.6f,\n    \"tremor_hz\": %.6f,\n    \"overshoot\": %.6f,\n"
                "    \"reaction_s\": %.6f,\n    \"overlap\": %.6f,\n"
                "    \"distraction_per_min\": %.6f,\n    \"distraction_s\": %.6f\n",
                s.hand_speed_mps, s.fine_speed_mps, s.tremor_m, s.tremor_hz, s.overshoot,
                s.reaction_s, s.overlap, s.distraction_per_min, s.distraction_s);
  return buf;
}

}  // namespace teleop::host_sim

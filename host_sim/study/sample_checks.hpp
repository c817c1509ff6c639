#pragma once
// Input checks shared by the study's statistics: each returns one line naming the problem,
// or an empty string.

#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

namespace teleop::study::detail {

inline bool all_finite(const std::vector<double>& v) {
  for (const double x : v) {
    if (!std::isfinite(x)) {
      return false;
    }
  }
  return true;
}

inline std::string check_pair(const std::vector<double>& a, const std::vector<double>& b,
                              std::size_t min_n) {
  if (a.size() != b.size()) {
    return "the two samples differ in length";
  }
  if (a.size() < min_n) {
    return std::string("fewer than ").append(std::to_string(min_n)).append(" observations");
  }
  if (!all_finite(a) || !all_finite(b)) {
    return "a value is not finite";
  }
  return {};
}

inline double mean(const std::vector<double>& v) {
  double s = 0.0;
  for (const double x : v) {
    s += x;
  }
  return s / static_cast<double>(v.size());
}

}  // namespace teleop::study::detail

#pragma once
// The operator page server's counters as the onboard program reports them: the "page"
// object of measures.json and one line of the exit summary, from one table.

#include <array>
#include <cstdint>
#include <string>
#include <utility>

#include "hal/linux/onboard/operator_page_server.hpp"

namespace teleop::onboard {

inline std::array<std::pair<const char*, std::uint32_t>, 8> page_counter_list(
    const PageServerCounters& c) {
  return {{{"connections", c.connections},
           {"refused", c.refused},
           {"displaced", c.displaced},
           {"bad_upgrade", c.bad_upgrade},
           {"ring_full", c.ring_full},
           {"notices", c.notices},
           {"statuses", c.statuses},
           {"frames", c.frames}}};
}

/// The "page" member of measures.json (two-space indented, no trailing comma).
inline std::string page_json(const PageServerCounters& c) {
  const auto list = page_counter_list(c);
  std::string j = "  \"page\": {\n";
  for (std::size_t i = 0; i < list.size(); ++i) {
    j.append("    \"").append(list[i].first).append("\": ").append(std::to_string(list[i].second));
    j.append(i + 1 < list.size() ? ",\n" : "\n");
  }
  return j.append("  }");
}

/// "  page           3 connections; refused 1, statuses 812": the counters that are not zero.
inline std::string page_summary(const PageServerCounters& c) {
  std::string s = "  page           ";
  s.append(std::to_string(c.connections)).append(" connections");
  const auto list = page_counter_list(c);
  std::string rest;
  for (std::size_t i = 1; i < list.size(); ++i) {
    if (list[i].second != 0) {
      rest.append(rest.empty() ? "" : ", ").append(list[i].first).append(" ");
      rest.append(std::to_string(list[i].second));
    }
  }
  if (!rest.empty()) {
    s.append("; ").append(rest);
  }
  return s.append("\n");
}

}  // namespace teleop::onboard

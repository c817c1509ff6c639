#pragma once
// The link's counters as the onboard program reports them: the "link" object of
// measures.json and the lines of the exit summary. One table of (name, value) pairs, so the
// two cannot disagree and each check's counter keeps the name the protocol doc gives it.

#include <array>
#include <cstdint>
#include <string>
#include <utility>

#include "firmware/protocol/guard_verdict.hpp"
#include "hal/linux/operator_link.hpp"

namespace teleop::onboard {

using CounterList = std::array<std::pair<const char*, std::uint32_t>, 24>;

inline CounterList link_counter_list(const hal::LinkCounters& l, const protocol::GuardCounters& g) {
  return {{{"datagrams", l.datagrams},
           {"accepted", g.accepted},
           {"too_short", g.too_short},
           {"bad_magic", g.bad_magic},
           {"bad_length", g.bad_length},
           {"bad_version", g.bad_version},
           {"rate_limited", g.rate_limited},
           {"bad_tag", g.bad_tag},
           {"unbound", g.unbound},
           {"old_session", g.old_session},
           {"session_table_full", g.session_table_full},
           {"replayed", g.replayed},
           {"late", g.late},
           {"stale", g.stale},
           {"bad_value", g.bad_value},
           {"oversize", l.oversize},
           {"sessions_started", g.sessions_started},
           {"nonce_rotations", g.nonce_rotations},
           {"status_sent", l.status_sent},
           {"unbound_replies", l.unbound_replies},
           {"receive_errors", l.receive_errors},
           {"encode_errors", l.encode_errors},
           {"send_errors", l.send_errors},
           {"page_messages", l.page_messages}}};
}

/// The "link" member of measures.json (two-space indented, no trailing comma).
inline std::string link_json(const hal::LinkCounters& l, const protocol::GuardCounters& g) {
  const CounterList list = link_counter_list(l, g);
  std::string j = "  \"link\": {\n";
  for (std::size_t i = 0; i < list.size(); ++i) {
    j.append("    \"").append(list[i].first).append("\": ").append(std::to_string(list[i].second));
    j.append(i + 1 < list.size() ? ",\n" : "\n");
  }
  return j.append("  }");
}

/// The summary lines: what arrived, what was used, and every counter that is not zero.
inline std::string link_summary(const hal::LinkCounters& l, const protocol::GuardCounters& g) {
  std::string s = "  link           ";
  s.append(std::to_string(l.datagrams)).append(" datagrams, ");
  s.append(std::to_string(g.accepted)).append(" accepted");
  const CounterList list = link_counter_list(l, g);
  std::string refused;
  for (std::size_t i = 2; i < list.size(); ++i) {
    if (list[i].second != 0) {
      refused.append(refused.empty() ? "" : ", ").append(list[i].first).append(" ");
      refused.append(std::to_string(list[i].second));
    }
  }
  if (!refused.empty()) {
    s.append("; ").append(refused);
  }
  return s.append("\n");
}

}  // namespace teleop::onboard

#pragma once
// What a finished run reports: measures.json (the paper's measures by name, from the
// measures table, plus task time, errors and success) and the summary printed at the end.

#include <string>

#include "host_sim/scripted_operator.hpp"
#include "host_sim/simulation.hpp"

namespace teleop::host_sim {

/// Identifies a run in its report.
struct RunInfo {
  std::string scene;
  std::string op;
  std::string profile;
  std::uint32_t seed = 1;
  std::int64_t participant = -1;      ///< the population's person, or -1 (a fixed operator)
  OperatorStyle participant_style{};  ///< that person (when participant >= 0)
};

/// measures.json as a string (stable key order, fixed precision).
std::string measures_json(const Simulation& sim, const RunInfo& info);

/// The "measures" and "units" members of measures.json (each line indented, the last one
/// without a trailing comma): the core's measures, for a report without a simulation.
std::string measures_members_json(const measures::Measures& m);

/// `report` (a JSON object) with `members` (JSON members, "\"name\": value, ...") added
/// before its closing brace; `report` unchanged when `members` is empty.
std::string with_json_members(std::string report, const std::string& members);

/// The human summary: success, task time, errors, the main measures.
std::string summary_text(const Simulation& sim, const RunInfo& info);

}  // namespace teleop::host_sim

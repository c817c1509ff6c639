#pragma once
// A population of simulated operators: `--participant N` draws one person, seeded by N, from
// documented distributions of what people vary in (docs/host_sim.md, "A population of
// operators"): hand speed, precision (tremor, overshoot), reaction time, how much they
// overlap the robot's components (sequential ... coordinated as a continuum) and how often
// they are distracted. The same N is the same person on every machine (the draws use the
// generator's raw bits, not a standard library's distributions).

#include <cstdint>
#include <string>

#include "host_sim/scripted_operator.hpp"

namespace teleop::host_sim {

/// Participant `n`'s style (the plan and the scene are the task's; this is the person).
OperatorStyle participant_style(std::uint32_t n);

/// The style's person-level figures as JSON members ("\"name\": value" lines, indented by
/// four spaces, comma-separated), for measures.json's "participant" object.
std::string participant_json(const OperatorStyle& s);

}  // namespace teleop::host_sim

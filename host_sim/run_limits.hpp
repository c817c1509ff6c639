#pragma once
// The longest run host_sim accepts, shared by --seconds and the operator CSV's `t`, so that
// neither can set a run whose log fills a disk.

namespace teleop::host_sim {

/// Longest simulated run [s]: a day (log.csv grows ~0.14 MB per simulated second).
inline constexpr double kMaxRunSeconds = 86400.0;

}  // namespace teleop::host_sim

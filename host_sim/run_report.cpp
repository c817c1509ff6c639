#include "host_sim/run_report.hpp"

#include <cstdio>

#include "firmware/control/control_param_text.hpp"
#include "firmware/measures/measure_table.hpp"
#include "host_sim/operator_population.hpp"

namespace teleop::host_sim {

namespace {
std::string num(double v) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.6f", v);
  return buf;
}

std::string quoted(const std::string& s) {
  std::string q = "\"";
  for (const char c : s) {
    if (c == '"' || c == '\\') {
      q.push_back('\\');
    }
    q.push_back(c);
  }
  return q + "\"";
}
}  // namespace

std::string measures_json(const Simulation& sim, const RunInfo& info) {
  const measures::Measures m = sim.measures();
  const TaskErrors e = sim.errors();
  std::string j = "{\n";
  j += "  \"scene\": " + quoted(info.scene) + ",\n";
  j += "  \"operator\": " + quoted(info.op) + ",\n";
  j += "  \"profile\": " + quoted(info.profile) + ",\n";
  j += "  \"seed\": " + std::to_string(info.seed) + ",\n";
  if (info.participant >= 0) {
    j += "  \"participant\": " + std::to_string(info.participant) + ",\n";
    j += "  \"person\": {\n" + participant_json(info.participant_style) + "  },\n";
  }
  j += "  \"params\": {\n";
  const control::ControlParams& params = sim.controller().params();
  for (std::size_t i = 0; i < control::kControlParamTable.size(); ++i) {
    const control::ParamInfo& p = control::kControlParamTable[i];
    char buf[48];
    const std::size_t n = control::format_param_value(p, params, buf);
    const std::string v(buf, n);
    j += "    " + quoted(std::string(p.name)) + ": ";
    j += p.type == control::ParamType::kEnum ? quoted(v) : v;
    j += i + 1 < control::kControlParamTable.size() ? ",\n" : "\n";
  }
  j += "  },\n";
  j += std::string("  \"success\": ") + (sim.success() ? "true" : "false") + ",\n";
  j += "  \"task_time_s\": " + num(sim.task_time_s()) + ",\n";
  j += "  \"time_limit_s\": " + num(sim.scene().time_limit_s) + ",\n";
  j += "  \"simulated_s\": " + num(sim.t_s()) + ",\n";
  j += "  \"errors\": {\n";
  j += "    \"total\": " + std::to_string(e.total()) + ",\n";
  j += "    \"collisions\": " + std::to_string(e.collisions) + ",\n";
  j += "    \"knocked_over\": " + std::to_string(e.knocked_over) + ",\n";
  j += "    \"spills\": " + std::to_string(e.spills) + ",\n";
  j += "    \"failed_grasps\": " + std::to_string(e.failed_grasps) + ",\n";
  j += "    \"failed_releases\": " + std::to_string(e.failed_releases) + "\n";
  j += "  },\n";
  j += measures_members_json(m);
  j += "}\n";
  return j;
}

std::string with_json_members(std::string report, const std::string& members) {
  const std::size_t close = report.rfind('}');
  if (members.empty() || close == std::string::npos || close == 0) {
    return report;
  }
  const std::size_t last = report.find_last_not_of(" \n", close - 1);
  report.insert(last + 1, std::string(",\n").append(members));
  return report;
}

std::string measures_members_json(const measures::Measures& m) {
  std::string j;
  j += "  \"measures\": {\n";
  for (std::size_t i = 0; i < measures::kMeasureFields.size(); ++i) {
    const measures::MeasureField& f = measures::kMeasureFields[i];
    const double v = measures::measure_value(m, f);
    j += "    " + quoted(std::string(f.name)) + ": ";
    j += f.kind == measures::MeasureKind::kCount ? std::to_string(static_cast<long long>(v))
                                                 : num(v);
    j += i + 1 < measures::kMeasureFields.size() ? ",\n" : "\n";
  }
  j += "  },\n";
  j += "  \"units\": {\n";
  for (std::size_t i = 0; i < measures::kMeasureFields.size(); ++i) {
    const measures::MeasureField& f = measures::kMeasureFields[i];
    j += "    " + quoted(std::string(f.name)) + ": " + quoted(std::string(f.unit));
    j += i + 1 < measures::kMeasureFields.size() ? ",\n" : "\n";
  }
  j += "  }\n";
  return j;
}

std::string summary_text(const Simulation& sim, const RunInfo& info) {
  const measures::Measures m = sim.measures();
  const TaskErrors e = sim.errors();
  char buf[1024];
  const double run = m.run_s > 0.0 ? m.run_s : 1.0;
  std::snprintf(
      buf, sizeof buf,
      "scene %s, operator %s, profile %s, seed %u\n"
      "  success        %s\n"
      "  task time      %.1f s%s\n"
      "  errors         %d (collisions %d, knocked over %d, spills %d, failed grasps "
      "%d, failed releases %d)\n"
      "  active         head %.1f s, torso %.1f s, left arm %.1f s, right arm %.1f s, "
      "base %.1f s\n"
      "  coordinated    %.1f s (%.0f%%, the mean of head-arm %.1f, torso-arm %.1f, base-arm "
      "%.1f s); head-base %.1f s; in any pair %.1f s\n"
      "  discontinued   %.1f s (%.0f%%) in %u pauses\n"
      "  input speed    mean %.3f m/s, max %.3f m/s\n"
      "  near obstacle  %.1f s; arm length limit %.1f s (%u times); head pan limit %.1f s\n",
      info.scene.c_str(), info.op.c_str(), info.profile.c_str(), info.seed,
      sim.success() ? "yes" : "no", sim.task_time_s(),
      sim.scene().time_limit_s > 0.0 && sim.success()
          ? (sim.task_time_s() <= sim.scene().time_limit_s ? " (within the limit)"
                                                           : " (over the limit)")
          : "",
      e.total(), e.collisions, e.knocked_over, e.spills, e.failed_grasps, e.failed_releases,
      m.head_active_s, m.torso_active_s, m.left_arm_active_s, m.right_arm_active_s, m.base_active_s,
      m.coordinated_s, 100.0 * m.coordinated_s / run, m.head_arm_s, m.torso_arm_s, m.base_arm_s,
      m.head_base_s, m.coordinated_any_pair_s, m.discontinuation_s,
      100.0 * m.discontinuation_s / run, m.discontinuation_episodes, m.input_speed_mean_mps,
      m.input_speed_max_mps, m.near_obstacle_s, m.arm_length_limit_s, m.arm_length_limit_episodes,
      m.head_pan_limit_s);
  return buf;
}

}  // namespace teleop::host_sim

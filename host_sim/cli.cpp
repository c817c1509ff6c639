#include "host_sim/cli.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "firmware/control/control_param_text.hpp"
#include "firmware/profiles/profiles.hpp"
#include "hal/dds/dds_domain.hpp"
#include "host_sim/controller.hpp"
#include "host_sim/run_limits.hpp"
#include "host_sim/scene.hpp"

namespace teleop::host_sim {

namespace {
bool parse_double(const std::string& s, double& out) {
  const char* end = s.data() + s.size();
  const auto r = std::from_chars(s.data(), end, out);
  return r.ec == std::errc() && r.ptr == end && std::isfinite(out);
}

bool parse_seed(const std::string& s, std::uint32_t& out) {
  const char* end = s.data() + s.size();
  const auto r = std::from_chars(s.data(), end, out);
  return !s.empty() && s[0] != '-' && r.ec == std::errc() && r.ptr == end;
}

template <class C>
bool contains(const C& c, const std::string& v) {
  for (const auto& x : c) {
    if (x == v) {
      return true;
    }
  }
  return false;
}

/// A number as the table and the messages print it (shortest form that reads back).
std::string num_text(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

std::string range_text(const control::ParamInfo& p) {
  if (p.type == control::ParamType::kBool) {
    return "true or false";
  }
  if (p.type == control::ParamType::kEnum) {
    return std::string(p.choices[0]) + " or " + std::string(p.choices[1]);
  }
  std::string r = p.type == control::ParamType::kInt ? "an integer in [" : "a number in [";
  r.append(num_text(p.min)).append(", ").append(num_text(p.max)).append("]");
  if (p.unit != "-") {
    r.append(" ").append(p.unit);
  }
  return r;
}

std::string type_text(control::ParamType t) {
  switch (t) {
    case control::ParamType::kDouble:
      return "number";
    case control::ParamType::kInt:
      return "integer";
    case control::ParamType::kBool:
      return "bool";
    case control::ParamType::kEnum:
      return "choice";
  }
  return "?";
}

std::string value_text(const control::ParamInfo& p, const control::ControlParams& params) {
  char buf[48];
  const std::size_t n = control::format_param_value(p, params, buf);
  return std::string(buf, n);
}

/// One line for a failed check of `name = value` (value as the user wrote it).
std::string describe(const control::ParamCheck& c, std::string_view name, std::string_view value,
                     const control::ControlParams& params) {
  using control::ParamStatus;
  const std::string n = c.param != nullptr ? std::string(c.param->name) : std::string(name);
  switch (c.status) {
    case ParamStatus::kOk:
      return {};
    case ParamStatus::kUnknownName:
      return "unknown parameter '" + std::string(name) + "' (see --list-params)";
    case ParamStatus::kSyntax:
      return "expected NAME=VALUE, got '" + std::string(name) + "'";
    case ParamStatus::kBadValue:
      return "parameter '" + n + "' wants " + range_text(*c.param) + ", got '" +
             std::string(value) + "'";
    case ParamStatus::kOutOfRange:
      return "parameter '" + n + "' = " + std::string(value) + " is out of range: it wants " +
             range_text(*c.param);
    case ParamStatus::kNotPowerOfTwo:
      return "parameter '" + n + "' = " + std::string(value) + " must be a power of two in [" +
             num_text(c.param->min) + ", " + num_text(c.param->max) + "]";
    case ParamStatus::kBelowOneTick:
      return "parameter '" + n + "' (" + value_text(*c.param, params) +
             " s) is shorter than one tick: 0 or at least 1 / tick_rate_hz";
    case ParamStatus::kOrder:
      return "parameter '" + n + "' (" + value_text(*c.param, params) + ") must be below '" +
             std::string(c.other->name) + "' (" + value_text(*c.other, params) + ")";
  }
  return "bad parameter";
}

std::string trimmed(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) {
    s.remove_prefix(1);
  }
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) {
    s.remove_suffix(1);
  }
  return std::string(s);
}
}  // namespace

namespace {
/// `text` with the middleware's lines blanked (so line numbers stay), which go to `out`.
std::string core_lines(const std::string& text, const std::string& file, dds::Settings& out) {
  std::string core;
  std::size_t line_no = 0;
  std::size_t at = 0;
  while (at < text.size()) {
    std::size_t end = text.find('\n', at);
    if (end == std::string::npos) {
      end = text.size();
    }
    ++line_no;
    const std::string line = text.substr(at, end - at);
    const std::string content = line.substr(0, line.find('#'));
    const std::size_t eq = content.find('=');
    const std::string name = trimmed(eq == std::string::npos ? content : content.substr(0, eq));
    if (eq != std::string::npos && dds::is_middleware_setting(name)) {
      out.push_back({name, trimmed(content.substr(eq + 1)), file + ":" + std::to_string(line_no)});
    } else {
      core.append(line);
    }
    core.append("\n");
    at = end + 1;
  }
  return core;
}
}  // namespace

ParamsLoad load_params(const CliOptions& o) {
  ParamsLoad r;
  const std::optional<control::ControlParams> defaults = default_params(o.profile);
  if (!defaults) {
    r.error = "unknown profile '" + o.profile + "'";
    return r;
  }
  r.params = *defaults;
  if (!o.params_file.empty()) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(o.params_file, ec)) {
      r.error = "cannot open the parameters file '" + o.params_file + "' (not a regular file)";
      return r;
    }
    std::ifstream f(o.params_file, std::ios::binary);
    if (!f.is_open()) {
      r.error = "cannot open the parameters file '" + o.params_file + "'";
      return r;
    }
    std::stringstream text;
    text << f.rdbuf();
    if (f.bad()) {
      r.error = "cannot read the parameters file '" + o.params_file + "'";
      return r;
    }
    const std::string s = core_lines(text.str(), o.params_file, r.middleware);
    const control::ParamFileCheck c = control::apply_param_text(r.params, s);
    if (!c.ok()) {
      const std::string_view line = c.text;
      const std::size_t eq = line.find('=');
      const std::string name = trimmed(eq == std::string_view::npos ? line : line.substr(0, eq));
      const std::string value = eq == std::string_view::npos ? "" : trimmed(line.substr(eq + 1));
      r.error = o.params_file + ":" + std::to_string(c.line) + ": " +
                (c.check.status == control::ParamStatus::kSyntax
                     ? "expected 'name = value', got '" + trimmed(line) + "'"
                     : describe(c.check, name, value, r.params));
      return r;
    }
  }
  for (const std::string& a : o.param_sets) {
    const std::size_t split = a.find('=');
    const std::string key = trimmed(split == std::string::npos ? a : a.substr(0, split));
    if (split != std::string::npos && dds::is_middleware_setting(key)) {
      r.middleware.push_back({key, trimmed(a.substr(split + 1)), "--param"});
      continue;
    }
    const control::ParamCheck c = control::set_param_assignment(r.params, a);
    if (!c.ok()) {
      const std::size_t eq = a.find('=');
      const std::string name = eq == std::string::npos ? a : trimmed(a.substr(0, eq));
      const std::string value = eq == std::string::npos ? "" : trimmed(a.substr(eq + 1));
      r.error = "--param: " +
                describe(c, c.status == control::ParamStatus::kSyntax ? a : name, value, r.params);
      return r;
    }
  }
  const control::ParamCheck all = control::validate_params(r.params);
  if (!all.ok()) {
    r.error = describe(all, all.param->name, value_text(*all.param, r.params), r.params);
  }
  return r;
}

std::string list_params_text(const control::ControlParams& params) {
  std::string out;
  for (const control::ParamInfo& p : control::kControlParamTable) {
    char line[512];
    std::snprintf(line, sizeof line, "%-34s %-8s %-12s %-32s %s\n", std::string(p.name).c_str(),
                  type_text(p.type).c_str(), value_text(p, params).c_str(), range_text(p).c_str(),
                  std::string(p.reason).c_str());
    out += line;
  }
  return out;
}

std::string params_markdown() {
  using P = control::ControlParams;
  struct Column {
    const char* name;
    const P& params;
  };
  const std::array<Column, 4> cols{{{"tiago", profiles::TiagoProfile::kDefaultParams},
                                    {"tiago_mcu", profiles::TiagoMcuProfile::kDefaultParams},
                                    {"g1", profiles::G1Profile::kDefaultParams},
                                    {"srs", profiles::SrsProfile::kDefaultParams}}};
  std::string out = "| parameter | unit | range |";
  for (const Column& c : cols) {
    out += std::string(" ") + c.name + " |";
  }
  out += " why |\n|---|---|---|";
  for (std::size_t i = 0; i < cols.size(); ++i) {
    out += "---|";
  }
  out += "---|\n";
  for (const control::ParamInfo& p : control::kControlParamTable) {
    std::string range;
    if (p.type == control::ParamType::kBool) {
      range = "true, false";
    } else if (p.type == control::ParamType::kEnum) {
      range.append(p.choices[0]).append(", ").append(p.choices[1]);
    } else {
      range.append("[").append(num_text(p.min)).append(", ").append(num_text(p.max)).append("]");
    }
    out.append("| `").append(p.name).append("` | ").append(p.unit).append(" | ");
    out.append(range).append(" |");
    for (const Column& c : cols) {
      out.append(" ").append(value_text(p, c.params)).append(" |");
    }
    std::string why(p.reason);
    for (std::size_t k = why.find('|'); k != std::string::npos; k = why.find('|', k + 2)) {
      why.replace(k, 1, "\\|");  // a pipe would end the Markdown cell
    }
    out.append(" ").append(why).append(" |\n");
  }
  return out;
}

bool is_csv_operator(const std::string& op) {
  return op.size() > 4 && op.compare(op.size() - 4, 4, ".csv") == 0;
}

std::string usage() {
  return "usage: host_sim [--list] [--scene NAME] [--operator NAME|FILE.csv] [--seconds S]\n"
         "                [--seed N] [--out DIR] [--profile tiago|g1] [--params FILE]\n"
         "                [--param NAME=VALUE]... [--list-params] [--participant N]\n"
         "                [--video] [--video-fps N]\n"
         "                [--help]\n"
         "       host_sim --serve ros2|unitree [--scene NAME] [--domain N]\n"
         "                [--dds default|loopback|IFACE] [--clock wall|sim] [--idle-timeout S]\n"
         "                [--camera HZ]\n"
         "                [--seconds S] [--seed N] [--out DIR] [--params FILE] [--param ...]\n"
         "Runs a scene of the simulated home headless with a scripted (or recorded) VR\n"
         "operator driving the control core; writes log.csv, measures.json, topdown.png and\n"
         "gui.png to DIR (default ./host_sim_out), and the GUI at each event that matters to\n"
         "DIR/events/ (--participant N: a person drawn from the operator population drives\n"
         "the scripted plan; --video adds run.mp4, the top-down view beside the GUI at N frames "
         "per\n"
         "simulated second, default 25). With no arguments: the default scene\n"
         "with its sequential operator. --seconds caps the run, at most 86400 s (a recording\n"
         "runs to its last t + 1 s; its t must stay within that cap too; a row with dropout=1\n"
         "sends nothing until the next row). --params reads `name = value` lines, --param\n"
         "(repeatable, after the file) sets one; --list-params prints every parameter with the\n"
         "value the run would use. Exit code 0 when the run completed, 1 when an output could\n"
         "not be written, 2 for a bad argument or input file. --serve runs the scene's robot on\n"
         "its own middleware (ros2: TIAGo's ROS 2 topics; unitree: G1's Unitree SDK2 topics)\n"
         "with no core inside, for teleop_onboard --robot to drive; --clock sim steps once per\n"
         "answer of the core; --camera HZ (ros2) publishes the top-down view as the head\n"
         "camera's compressed image, HZ per simulated second. See docs/host_sim.md, "
         "docs/control-loop.md and\n"
         "docs/robot-integration.md.\n";
}

CliParse parse_cli(const std::vector<std::string>& args) {
  CliParse p;
  auto fail = [&p](std::string msg) {
    p.error = std::move(msg);
    return p;
  };
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "--help" || a == "-h") {
      p.options.help = true;
      continue;
    }
    if (a == "--list") {
      p.options.list = true;
      continue;
    }
    if (a == "--list-params") {
      p.options.list_params = true;
      continue;
    }
    if (a == "--list-params-markdown") {
      p.options.list_params_markdown = true;
      continue;
    }
    if (a == "--video") {
      p.options.video = true;
      continue;
    }
    static const std::vector<std::string> kValued{
        "--scene",        "--operator", "--seconds",   "--seed",       "--out", "--profile",
        "--param",        "--params",   "--serve",     "--domain",     "--dds", "--clock",
        "--idle-timeout", "--camera",   "--video-fps", "--participant"};
    if (!contains(kValued, a)) {
      return fail("unknown argument '" + a + "' (try --help)");
    }
    if (i + 1 >= args.size() || args[i + 1].empty()) {
      return fail(a + " needs a value");
    }
    const std::string& v = args[++i];
    if (a == "--scene") {
      if (find_scene(v) == nullptr) {
        return fail("unknown scene '" + v + "' (see --list)");
      }
      p.options.scene = v;
    } else if (a == "--operator") {
      if (!is_csv_operator(v) && !contains(scripted_operator_names(), v)) {
        return fail("unknown operator '" + v + "': a scripted operator name or a .csv file");
      }
      p.options.op = v;
    } else if (a == "--seconds") {
      double s = 0.0;
      if (!parse_double(v, s) || s <= 0.0 || s > kMaxRunSeconds) {
        return fail("--seconds wants a number of seconds in (0, " + num_text(kMaxRunSeconds) +
                    "], got '" + v + "'");
      }
      p.options.seconds = s;
    } else if (a == "--seed") {
      if (!parse_seed(v, p.options.seed)) {
        return fail("--seed wants an integer in [0, 4294967295], got '" + v + "'");
      }
    } else if (a == "--param") {
      if (v.find('=') == std::string::npos) {
        return fail("--param wants NAME=VALUE, got '" + v + "'");
      }
      p.options.param_sets.push_back(v);
    } else if (a == "--params") {
      p.options.params_file = v;
    } else if (a == "--out") {
      p.options.out_dir = v;
    } else if (a == "--serve") {
      if (v != "ros2" && v != "unitree") {
        return fail("--serve wants ros2 or unitree, got '" + v + "'");
      }
      p.options.serve = v;
    } else if (a == "--domain") {
      if (!parse_seed(v, p.options.domain_id) || p.options.domain_id > dds::kMaxDomainId) {
        return fail("--domain wants a DDS domain id in [0, " + std::to_string(dds::kMaxDomainId) +
                    "], got '" + v + "'");
      }
    } else if (a == "--dds") {
      p.options.dds_mode = v;
    } else if (a == "--clock") {
      if (v != "wall" && v != "sim") {
        return fail("--clock wants wall or sim, got '" + v + "'");
      }
      p.options.lockstep = v == "sim";
    } else if (a == "--idle-timeout") {
      double s = 0.0;
      if (!parse_double(v, s) || s <= 0.0 || s > 3600.0) {
        return fail("--idle-timeout wants seconds in (0, 3600], got '" + v + "'");
      }
      p.options.idle_timeout_s = s;
    } else if (a == "--camera") {
      double hz = 0.0;
      if (!parse_double(v, hz) || hz < 0.0 || hz > 30.0) {
        return fail("--camera wants pictures per second in [0, 30], got '" + v + "'");
      }
      p.options.camera_hz = hz;
    } else if (a == "--participant") {
      std::uint32_t n = 0;
      if (!parse_seed(v, n)) {
        return fail("--participant wants an integer in [0, 4294967295], got '" + v + "'");
      }
      p.options.participant = n;
    } else if (a == "--video-fps") {
      std::uint32_t fps = 0;
      if (!parse_seed(v, fps) || fps < 1U || fps > 60U) {
        return fail("--video-fps wants frames per second in [1, 60], got '" + v + "'");
      }
      p.options.video_fps = static_cast<int>(fps);
    } else if (a == "--profile") {
      if (!contains(profile_names(), v)) {
        return fail("unknown profile '" + v + "' (tiago or g1)");
      }
      p.options.profile = v;
    }
  }
  if (p.options.participant >= 0 && is_csv_operator(p.options.op)) {
    return fail("--participant draws a simulated person: not with a recorded operator");
  }
  return p;
}

}  // namespace teleop::host_sim

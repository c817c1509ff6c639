#include "host_sim/cli.hpp"

#include <charconv>
#include <cmath>

#include "host_sim/controller.hpp"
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
}  // namespace

bool is_csv_operator(const std::string& op) {
  return op.size() > 4 && op.compare(op.size() - 4, 4, ".csv") == 0;
}

std::string usage() {
  return "usage: host_sim [--list] [--scene NAME] [--operator NAME|FILE.csv] [--seconds S]\n"
         "                [--seed N] [--out DIR] [--profile tiago|g1] [--help]\n"
         "Runs a scene of the simulated home headless with a scripted (or recorded) VR\n"
         "operator driving the control core; writes log.csv, measures.json, topdown.png and\n"
         "gui.png to DIR (default ./host_sim_out). With no arguments: the default scene\n"
         "with its sequential operator. See docs/host_sim.md.\n";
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
    static const std::vector<std::string> kValued{"--scene", "--operator", "--seconds",
                                                  "--seed",  "--out",      "--profile"};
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
      if (!parse_double(v, s) || s <= 0.0 || s > 86400.0) {
        return fail("--seconds wants a number of seconds in (0, 86400], got '" + v + "'");
      }
      p.options.seconds = s;
    } else if (a == "--seed") {
      if (!parse_seed(v, p.options.seed)) {
        return fail("--seed wants an integer in [0, 4294967295], got '" + v + "'");
      }
    } else if (a == "--out") {
      p.options.out_dir = v;
    } else if (a == "--profile") {
      if (!contains(profile_names(), v)) {
        return fail("unknown profile '" + v + "' (tiago or g1)");
      }
      p.options.profile = v;
    }
  }
  return p;
}

}  // namespace teleop::host_sim

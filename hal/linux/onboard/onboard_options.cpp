#include "hal/linux/onboard/onboard_options.hpp"

#include <arpa/inet.h>

#include <algorithm>
#include <charconv>
#include <cmath>

namespace teleop::onboard {

bool parse_number(const std::string& s, double& out) {
  const char* end = s.data() + s.size();
  const auto r = std::from_chars(s.data(), end, out);
  return !s.empty() && r.ec == std::errc() && r.ptr == end && std::isfinite(out);
}

bool parse_u32(const std::string& s, std::uint32_t& out) {
  const char* end = s.data() + s.size();
  const auto r = std::from_chars(s.data(), end, out);
  return !s.empty() && s[0] != '-' && r.ec == std::errc() && r.ptr == end;
}

bool parse_endpoint(const std::string& text, std::string& address, std::uint16_t& port) {
  const std::size_t colon = text.rfind(':');
  if (colon == std::string::npos) {
    return false;
  }
  const std::string addr = text.substr(0, colon);
  std::uint32_t p = 0;
  in_addr probe{};
  if (!parse_u32(text.substr(colon + 1), p) || p > 65535 ||
      ::inet_pton(AF_INET, addr.c_str(), &probe) != 1) {
    return false;
  }
  address = addr;
  port = static_cast<std::uint16_t>(p);
  return true;
}

std::string onboard_usage() {
  return "usage: teleop_onboard --key FILE [--robot sim|ros2|unitree] [--scene NAME]\n"
         "                      [--profile NAME] [--domain N] [--dds default|loopback|IFACE]\n"
         "                      [--params FILE] [--param NAME=VALUE]... [--listen ADDR:PORT]\n"
         "                      [--clock wall|sim] [--realtime] [--seconds S] [--seed N]\n"
         "                      [--out DIR] [--sim-timeout S]\n"
         "                      [--operator-page --tls-cert FILE --tls-key FILE\n"
         "                       [--page-listen ADDR:PORT] [--page-dir DIR]]\n"
         "  --key FILE         the link's pre-shared key (tools/keygen; mode 0600)\n"
         "  --robot sim        the robot side: sim is host_sim's robot and world in-process;\n"
         "                     ros2 a TIAGo through PAL's ROS 2 controllers, unitree a G1\n"
         "                     through Unitree SDK2's topics, both over Cyclone DDS\n"
         "  --domain N         the DDS domain (ROS_DOMAIN_ID; default 0)\n"
         "  --dds MODE         default (Cyclone's own config, CYCLONEDDS_URI), loopback, or\n"
         "                     the robot's network interface name\n"
         "  --scene NAME       the sim robot's scene (host_sim --list)\n"
         "  --profile NAME     tiago (default) or g1\n"
         "  --params FILE      parameter file (the host_sim format); --param overrides\n"
         "  --listen ADDR:PORT where operator packets arrive (default 0.0.0.0:47800; port 0:\n"
         "                     any free port, printed at start)\n"
         "  --clock wall|sim   wall: the tick rate on CLOCK_MONOTONIC (default); sim: one tick\n"
         "                     per datagram, the simulated clock (tools/send --clock sim)\n"
         "  --realtime         SCHED_FIFO and mlockall (warns when refused)\n"
         "  --seconds S        run length cap [s] (default: the scene's)\n"
         "  --seed N           the sim robot's object placement jitter (default 1)\n"
         "  --out DIR          output directory (default onboard_out)\n"
         "  --sim-timeout S    sim clock: end the run after S s without a datagram (default 5)\n"
         "  --operator-page    also serve the operator's WebXR page over HTTPS, and take its\n"
         "                     WebSocket's packets through the same checks as UDP (wall clock)\n"
         "  --tls-cert FILE    the page's certificate and private key (PEM; tools/keygen --tls)\n"
         "  --tls-key FILE\n"
         "  --page-listen A:P  where the page is served (default 0.0.0.0:47843)\n"
         "  --page-dir DIR     the page's files (tools/operator, after npm ci)\n"
         "SIGINT or SIGTERM: e-stop, wait for the base to stop, write the outputs, exit 0.\n"
         "Exit codes: 0 ran, 1 an output or the socket failed, 2 a bad argument, key or file.\n";
}

OnboardParse parse_onboard_cli(const std::vector<std::string>& args) {
  OnboardParse p;
  OnboardOptions& o = p.options;
  auto fail = [&p](std::string msg) {
    p.error = std::move(msg);
    return p;
  };
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "--help" || a == "-h") {
      o.help = true;
      continue;
    }
    if (a == "--realtime") {
      o.realtime = true;
      continue;
    }
    if (a == "--operator-page") {
      o.operator_page = true;
      continue;
    }
    if (a.rfind("--", 0) != 0) {
      return fail("unexpected argument '" + a + "' (see --help)");
    }
    if (i + 1 >= args.size()) {
      return fail(a + " needs a value");
    }
    const std::string& v = args[++i];
    if (a == "--key") {
      o.key_file = v;
    } else if (a == "--robot") {
      if (v != "sim" && v != "ros2" && v != "unitree") {
        return fail("--robot wants sim, ros2 or unitree, got '" + v + "'");
      }
      o.robot = v;
    } else if (a == "--domain") {
      if (!parse_u32(v, o.domain_id) || o.domain_id > 232) {
        return fail("--domain wants a DDS domain id in [0, 232], got '" + v + "'");
      }
    } else if (a == "--dds") {
      o.dds_mode = v;
    } else if (a == "--scene") {
      o.scene = v;
    } else if (a == "--profile") {
      o.profile = v;
    } else if (a == "--params") {
      o.params_file = v;
    } else if (a == "--param") {
      o.param_sets.push_back(v);
    } else if (a == "--listen") {
      if (!parse_endpoint(v, o.listen_address, o.listen_port)) {
        return fail("--listen wants ADDR:PORT with a dotted IPv4 address, got '" + v + "'");
      }
    } else if (a == "--clock") {
      if (v != "wall" && v != "sim") {
        return fail("--clock wants wall or sim, got '" + v + "'");
      }
      o.clock = v == "sim" ? ClockMode::kSim : ClockMode::kWall;
    } else if (a == "--seconds") {
      if (!parse_number(v, o.seconds) || o.seconds <= 0.0 || o.seconds > 86400.0) {
        return fail("--seconds wants a number of seconds in (0, 86400], got '" + v + "'");
      }
    } else if (a == "--seed") {
      if (!parse_u32(v, o.seed)) {
        return fail("--seed wants an unsigned 32-bit integer, got '" + v + "'");
      }
    } else if (a == "--out") {
      o.out_dir = v;
    } else if (a == "--sim-timeout") {
      if (!parse_number(v, o.sim_timeout_s) || o.sim_timeout_s <= 0.0 || o.sim_timeout_s > 3600.0) {
        return fail("--sim-timeout wants a number of seconds in (0, 3600], got '" + v + "'");
      }
    } else if (a == "--page-listen") {
      if (!parse_endpoint(v, o.page_address, o.page_port)) {
        return fail("--page-listen wants ADDR:PORT with a dotted IPv4 address, got '" + v + "'");
      }
    } else if (a == "--tls-cert") {
      o.tls_cert_file = v;
    } else if (a == "--tls-key") {
      o.tls_key_file = v;
    } else if (a == "--page-dir") {
      o.page_dir = v;
    } else {
      return fail("unknown option '" + a + "' (see --help)");
    }
  }
  const bool page_option = !o.tls_cert_file.empty() || !o.tls_key_file.empty() ||
                           !o.page_dir.empty() ||
                           std::find(args.begin(), args.end(), "--page-listen") != args.end();
  if (page_option && !o.operator_page) {
    return fail("--page-listen, --page-dir, --tls-cert and --tls-key need --operator-page");
  }
  if (o.operator_page) {
    if (o.tls_cert_file.empty() || o.tls_key_file.empty()) {
      return fail("--operator-page needs --tls-cert FILE and --tls-key FILE (tools/keygen --tls)");
    }
    if (o.clock != ClockMode::kWall) {
      return fail("--operator-page runs on the wall clock: a headset sends in real time");
    }
  }
  if (o.robot == "ros2" && o.profile != "tiago") {
    return fail("--robot ros2 drives a TIAGo: --profile must be tiago");
  }
  if (o.robot == "unitree") {
    if (o.profile != "tiago" && o.profile != "g1") {
      return fail("--robot unitree drives a G1: --profile must be g1");
    }
    o.profile = "g1";
  }
  if (!o.help && o.key_file.empty()) {
    return fail("--key FILE is required (make one with tools/keygen)");
  }
  return p;
}

}  // namespace teleop::onboard

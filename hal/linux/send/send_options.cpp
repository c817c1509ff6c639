#include "hal/linux/send/send_options.hpp"

#include "hal/linux/onboard/onboard_options.hpp"

namespace teleop::send {

std::string send_usage() {
  return "usage: tools/send --key FILE [--to ADDR:PORT] [--rate R] [--loss P] [--jitter MS]\n"
         "                  [--seed N] [--clock wall|sim] [--tick-hz HZ] [--estop] FILE.csv\n"
         "Plays an operator CSV (host_sim's format) to teleop_onboard over UDP, authenticated\n"
         "with the key, at its recorded rate.\n"
         "  --to ADDR:PORT  the robot (default 127.0.0.1:47800)\n"
         "  --rate R        playback speed, (0, 100] (default 1)\n"
         "  --loss P        drop each packet with probability P in [0, 1) (default 0)\n"
         "  --jitter MS     delay each packet uniformly in [0, MS] ms, [0, 2000] (reorders)\n"
         "  --seed N        loss and jitter seed (default 1)\n"
         "  --clock sim     lockstep with teleop_onboard --clock sim: one datagram per tick\n"
         "  --tick-hz HZ    the robot's tick rate for --clock sim (default 500)\n"
         "  --estop         send the e-stop request in every packet\n"
         "Exit codes: 0 played, 1 the socket failed or the robot never answered, 2 bad input.\n";
}

SendParse parse_send_cli(const std::vector<std::string>& args) {
  SendParse p;
  SendOptions& o = p.options;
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
    if (a == "--estop") {
      o.estop = true;
      continue;
    }
    if (a.rfind("--", 0) != 0) {
      if (!o.csv.empty()) {
        return fail("one CSV file only, got '" + o.csv + "' and '" + a + "'");
      }
      o.csv = a;
      continue;
    }
    if (i + 1 >= args.size()) {
      return fail(a + " needs a value");
    }
    const std::string& v = args[++i];
    double x = 0.0;
    if (a == "--key") {
      o.key_file = v;
    } else if (a == "--to") {
      if (!onboard::parse_endpoint(v, o.to_address, o.to_port) || o.to_port == 0) {
        return fail("--to wants ADDR:PORT with a dotted IPv4 address, got '" + v + "'");
      }
    } else if (a == "--rate") {
      if (!onboard::parse_number(v, x) || x <= 0.0 || x > 100.0) {
        return fail("--rate wants a number in (0, 100], got '" + v + "'");
      }
      o.rate = x;
    } else if (a == "--loss") {
      if (!onboard::parse_number(v, x) || x < 0.0 || x >= 1.0) {
        return fail("--loss wants a probability in [0, 1), got '" + v + "'");
      }
      o.loss = x;
    } else if (a == "--jitter") {
      if (!onboard::parse_number(v, x) || x < 0.0 || x > 2000.0) {
        return fail("--jitter wants milliseconds in [0, 2000], got '" + v + "'");
      }
      o.jitter_ms = x;
    } else if (a == "--seed") {
      if (!onboard::parse_u32(v, o.seed)) {
        return fail("--seed wants an unsigned 32-bit integer, got '" + v + "'");
      }
    } else if (a == "--clock") {
      if (v != "wall" && v != "sim") {
        return fail("--clock wants wall or sim, got '" + v + "'");
      }
      o.clock = v == "sim" ? SendClock::kSim : SendClock::kWall;
    } else if (a == "--tick-hz") {
      if (!onboard::parse_number(v, x) || x < 1.0 || x > 10000.0) {
        return fail("--tick-hz wants a rate in [1, 10000] Hz, got '" + v + "'");
      }
      o.tick_hz = x;
    } else {
      return fail("unknown option '" + a + "' (see --help)");
    }
  }
  if (o.help) {
    return p;
  }
  if (o.key_file.empty()) {
    return fail("--key FILE is required (the same key as the robot's)");
  }
  if (o.csv.empty()) {
    return fail("no operator CSV given");
  }
  if (o.clock == SendClock::kSim && (o.loss > 0.0 || o.jitter_ms > 0.0)) {
    return fail("--loss and --jitter are wall-clock trials; not with --clock sim");
  }
  return p;
}

}  // namespace teleop::send

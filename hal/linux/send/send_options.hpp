#pragma once
// The tools/send command line (teleop_send): parsing and validation apart from sending.

#include <cstdint>
#include <string>
#include <vector>

namespace teleop::send {

enum class SendClock : std::uint8_t { kWall = 0, kSim = 1 };

struct SendOptions {
  bool help = false;
  std::string csv;                       ///< the operator CSV (host_sim's format)
  std::string key_file;                  ///< --key FILE (required)
  std::string to_address = "127.0.0.1";  ///< --to ADDR:PORT
  std::uint16_t to_port = 47800;
  double rate = 1.0;                   ///< --rate: playback speed (2 = twice as fast)
  double loss = 0.0;                   ///< --loss: probability of dropping each packet [0, 1)
  double jitter_ms = 0.0;              ///< --jitter: each packet delayed uniformly in [0, J] [ms]
  std::uint32_t seed = 1;              ///< --seed for loss and jitter
  SendClock clock = SendClock::kWall;  ///< --clock sim: paced by teleop_onboard --clock sim
  double tick_hz = 500.0;              ///< --tick-hz: the robot's tick rate (sim clock)
  bool estop = false;                  ///< --estop: every packet carries the e-stop request
};

struct SendParse {
  SendOptions options;
  std::string error;
  bool ok() const noexcept { return error.empty(); }
};

SendParse parse_send_cli(const std::vector<std::string>& args);
std::string send_usage();

}  // namespace teleop::send

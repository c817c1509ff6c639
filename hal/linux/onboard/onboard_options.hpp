#pragma once
// The teleop_onboard command line: parsing and validation, apart from running, so that every
// bad-argument path is testable without opening a socket.

#include <cstdint>
#include <string>
#include <vector>

#include "hal/linux/onboard/tick_timer.hpp"

namespace teleop::onboard {

struct OnboardOptions {
  bool help = false;
  std::string key_file;                    ///< --key FILE (required)
  std::string robot = "sim";               ///< --robot: the robot side (sim, ros2, unitree)
  std::uint32_t domain_id = 0;             ///< --domain: DDS domain for ros2/unitree
  std::string dds_mode = "default";        ///< --dds default|loopback|INTERFACE
  std::string scene;                       ///< --scene NAME for --robot sim (empty: default)
  std::string profile = "tiago";           ///< --profile
  std::string params_file;                 ///< --params FILE
  std::vector<std::string> param_sets;     ///< --param NAME=VALUE, in order
  std::string listen_address = "0.0.0.0";  ///< --listen ADDR:PORT
  std::uint16_t listen_port = 47800;
  ClockMode clock = ClockMode::kWall;   ///< --clock wall|sim
  bool realtime = false;                ///< --realtime
  double seconds = 0.0;                 ///< --seconds: run length cap [s] (0: the robot's own)
  std::uint32_t seed = 1;               ///< --seed: the sim robot's scene jitter
  std::string out_dir = "onboard_out";  ///< --out DIR
  double sim_timeout_s = 5.0;  ///< --sim-timeout: sim clock ends when no datagram for this long
  bool operator_page = false;  ///< --operator-page: serve the WebXR page and its WebSocket
  std::string page_address = "0.0.0.0";  ///< --page-listen ADDR:PORT
  std::uint16_t page_port = 47843;
  std::string tls_cert_file;  ///< --tls-cert FILE (PEM, tools/keygen --tls)
  std::string tls_key_file;   ///< --tls-key FILE
  std::string page_dir;       ///< --page-dir DIR (default: the source tree's tools/operator)
};

struct OnboardParse {
  OnboardOptions options;
  std::string error;  ///< empty when valid; else one line for the user
  bool ok() const noexcept { return error.empty(); }
};

OnboardParse parse_onboard_cli(const std::vector<std::string>& args);

/// The whole of `s` as a finite number (no trailing text).
bool parse_number(const std::string& s, double& out);
/// The whole of `s` as an unsigned 32-bit integer (no sign, no trailing text).
bool parse_u32(const std::string& s, std::uint32_t& out);

/// "ADDR:PORT" with a dotted IPv4 address and a port in [0, 65535] (0: any free port).
bool parse_endpoint(const std::string& text, std::string& address, std::uint16_t& port);

std::string onboard_usage();

}  // namespace teleop::onboard

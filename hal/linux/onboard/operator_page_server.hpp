#pragma once
// The operator page's server, on libwebsockets: the page's static files over HTTPS (a
// headset's browser grants WebXR only to a secure context), and one WebSocket connection
// whose binary messages are operator packets, handed to the control tick through a
// PagePort and judged there by the link's guard like any UDP datagram. It runs on a thread
// of its own, so the tick never waits on TLS or TCP.
//
// One operator at a time: a connection owns the operator slot from its opening; while the
// owner is live (opened less than handshake_grace_ms ago, or one of its packets accepted in
// the last owner_idle_ms) every other connection is closed with code 4001 and a reason the
// page shows; once it is not, the next connection takes the slot and the old owner is
// closed with 4002. A stranger without the key can therefore hold the slot for the grace
// time only, and a recorder replaying packets never (a replay is never accepted).
//
// The robot's camera pictures (FrameMailbox, filled by the robot side) go to the owner as
// tagged "TOPC" messages (hal/linux/camera_frame.hpp), only while one of its packets was
// accepted within owner_idle_ms, at most frame_rate_hz, and never while the connection is
// still sending the previous one.

#include <cstdint>
#include <memory>
#include <string>

#include "hal/linux/frame_mailbox.hpp"
#include "hal/linux/page_port.hpp"
#include "hal/linux/sodium_hmac.hpp"

namespace teleop::onboard {

/// Where and what the page server serves.
struct PageServerConfig {
  std::string listen_address = "0.0.0.0";   ///< dotted IPv4
  std::uint16_t listen_port = 47843;        ///< 0: an ephemeral port (see port())
  std::string tls_cert_file;                ///< PEM certificate (tools/keygen --tls)
  std::string tls_key_file;                 ///< its PEM private key
  std::string page_dir;                     ///< tools/operator: www/ and the npm packages it loads
  std::uint32_t handshake_grace_ms = 2000;  ///< a new owner's time to be accepted [ms]
  std::uint32_t owner_idle_ms = 1000;       ///< the owner is live this long after an accept [ms]
  std::uint32_t notice_period_ms = 1000;    ///< least time between rejection notices [ms]
  double frame_rate_hz = 10.0;              ///< camera pictures to the page at most [1/s]
};

/// What the server saw since it started (read from any thread; each is a snapshot).
struct PageServerCounters {
  std::uint32_t connections = 0;  ///< WebSocket connections opened
  std::uint32_t refused = 0;      ///< closed with 4001: another operator was live
  std::uint32_t displaced = 0;    ///< owners closed with 4002 for a new connection
  std::uint32_t bad_upgrade = 0;  ///< upgrades refused: wrong path or cross-site origin
  std::uint32_t ring_full = 0;    ///< messages dropped: the tick had not taken the last 256
  std::uint32_t notices = 0;      ///< rejection notices sent to the owner
  std::uint32_t statuses = 0;     ///< status packets written to the owner
  std::uint32_t frames = 0;       ///< camera pictures written to the owner
};

class OperatorPageServer {
 public:
  virtual ~OperatorPageServer() = default;
  /// The port between this server and the link (OperatorLink::attach_page).
  virtual hal::PagePort& port() noexcept = 0;
  /// The port it listens on (the ephemeral one when listen_port was 0).
  virtual std::uint16_t listen_port() const noexcept = 0;
  virtual PageServerCounters counters() const noexcept = 0;
};

/// Checks the files, starts the server and its thread; nullptr with `error` set (one line
/// for the user) when the page, the certificate or the port is not usable. `auth` (the link
/// key, which tags the camera pictures) and `frames` (where the robot side puts them) must
/// outlive the server.
std::unique_ptr<OperatorPageServer> start_operator_page_server(const PageServerConfig& config,
                                                               const hal::SodiumHmac128& auth,
                                                               const hal::FrameMailbox& frames,
                                                               std::string& error);

}  // namespace teleop::onboard

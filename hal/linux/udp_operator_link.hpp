#pragma once
// The onboard link on Linux: one non-blocking UDP socket that receives operator-input packets
// from the VR PC and sends status packets to the headset GUI. Each poll drains what has
// arrived (bounded), keeps the newest valid OperatorInput and counts what it drops, so a tick
// never waits on the network. POSIX sockets are allowed here only (hal/linux/); no heap.
//
// Status goes to a configured address, or else back to the sender of the newest accepted
// input (the VR PC runs the GUI), so a default set-up needs one port on each side.

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstddef>
#include <cstdint>
#include <span>

#include "firmware/io/operator_input.hpp"
#include "firmware/io/status.hpp"
#include "firmware/protocol/operator_input_packet.hpp"
#include "firmware/protocol/sequence_filter.hpp"
#include "firmware/protocol/status_packet.hpp"

namespace teleop::hal {

/// Outcome of opening the link or sending a status.
enum class LinkStatus : std::uint8_t {
  kOk = 0,
  kNotOpen = 1,        ///< open() has not succeeded
  kBadAddress = 2,     ///< not a dotted IPv4 address
  kSocketError = 3,    ///< socket() failed
  kBindError = 4,      ///< bind() failed (port in use, address not local)
  kNoDestination = 5,  ///< no status address configured and no input received yet
  kEncodeError = 6,    ///< the status holds a value the packet rejects (NaN, range)
  kSendError = 7,      ///< sendto() failed or would block: this status is dropped
};

/// Where the link listens and where status goes.
struct UdpLinkConfig {
  const char* bind_address = "0.0.0.0";       ///< dotted IPv4 to listen on
  std::uint16_t bind_port = 0;                ///< 0: an ephemeral port (see local_port())
  const char* status_address = nullptr;       ///< nullptr: reply to the newest input's sender
  std::uint16_t status_port = 0;              ///< used with status_address
  std::uint32_t max_datagrams_per_poll = 64;  ///< bound on one poll's work
  std::uint32_t restart_window = 1024;        ///< protocol::SequenceFilter's window [packets]
};

/// What the link has seen since open().
struct LinkCounters {
  std::uint32_t datagrams = 0;   ///< received, of any content
  std::uint32_t accepted = 0;    ///< valid and newer: became the latest input
  std::uint32_t malformed = 0;   ///< failed decode (see by_status)
  std::uint32_t stale = 0;       ///< valid but older than the latest (reordered, late)
  std::uint32_t duplicates = 0;  ///< valid with the latest's sequence
  std::uint32_t restarts = 0;    ///< accepted as a sender restart
  std::uint32_t receive_errors = 0;
  std::uint32_t status_sent = 0;
  std::uint32_t send_errors = 0;  ///< kEncodeError, kSendError
  /// Decode failures by protocol::ProtocolStatus value (index 0, kOk, stays 0).
  std::array<std::uint32_t, 7> by_status{};
};

/// The onboard UDP link for a core of scalar S. Not copyable (it owns a socket).
template <class S>
class UdpOperatorLink {
 public:
  UdpOperatorLink() noexcept = default;
  UdpOperatorLink(const UdpOperatorLink&) = delete;
  UdpOperatorLink& operator=(const UdpOperatorLink&) = delete;
  ~UdpOperatorLink() { close(); }

  /// Opens and binds the socket (closing any previous one) and resets input and counters.
  LinkStatus open(const UdpLinkConfig& config) noexcept {
    close();
    reset_state();
    config_ = config;
    filter_ = protocol::SequenceFilter(config.restart_window);
    sockaddr_in local{};
    if (!make_address(config.bind_address, config.bind_port, local)) {
      return LinkStatus::kBadAddress;
    }
    if (config.status_address != nullptr) {
      if (!make_address(config.status_address, config.status_port, dest_)) {
        return LinkStatus::kBadAddress;
      }
      has_dest_ = true;
    }
    fd_ = ::socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
    if (fd_ < 0) {
      return LinkStatus::kSocketError;
    }
    if (::bind(fd_, as_sockaddr(&local), sizeof(local)) != 0) {
      close();
      return LinkStatus::kBindError;
    }
    return LinkStatus::kOk;
  }

  /// Closes the socket; the latest input and the counters are kept until the next open().
  void close() noexcept {
    if (fd_ >= 0) {
      ::close(fd_);
      fd_ = -1;
    }
  }

  bool is_open() const noexcept { return fd_ >= 0; }

  /// The bound port (the ephemeral one when bind_port was 0), or 0 when closed.
  std::uint16_t local_port() const noexcept {
    sockaddr_in a{};
    socklen_t len = sizeof(a);
    if (fd_ < 0 || ::getsockname(fd_, as_sockaddr(&a), &len) != 0) {
      return 0;
    }
    return ntohs(a.sin_port);
  }

  /// Waits up to `timeout_ms` [ms] for a datagram (0: just check). For loops and tests
  /// that have nothing else to do; the control loop itself only calls poll_input().
  bool wait_readable(int timeout_ms) const noexcept {
    if (fd_ < 0) {
      return false;
    }
    pollfd p{fd_, POLLIN, 0};
    return ::poll(&p, 1, timeout_ms) > 0 && (p.revents & POLLIN) != 0;
  }

  /// Receives every pending datagram (at most max_datagrams_per_poll), without blocking.
  /// Returns how many became the latest input in turn.
  std::uint32_t poll_input() noexcept {
    std::uint32_t accepted_now = 0;
    for (std::uint32_t i = 0; fd_ >= 0 && i < config_.max_datagrams_per_poll; ++i) {
      sockaddr_in from{};
      socklen_t from_len = sizeof(from);
      const ssize_t n = ::recvfrom(fd_, rx_.data(), rx_.size(), MSG_DONTWAIT | MSG_TRUNC,
                                   as_sockaddr(&from), &from_len);
      if (n < 0) {
        if (errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR) {
          ++counters_.receive_errors;
        }
        if (errno != EINTR) {
          break;
        }
        continue;
      }
      ++counters_.datagrams;
      // MSG_TRUNC makes n the datagram's real size: one larger than the buffer is not ours.
      const std::size_t size =
          static_cast<std::size_t>(n) <= rx_.size() ? static_cast<std::size_t>(n) : rx_.size();
      const auto r =
          protocol::decode_operator_input<S>(std::span<const std::uint8_t>(rx_.data(), size));
      if (!r.ok() || static_cast<std::size_t>(n) > rx_.size()) {
        const auto code = r.ok() ? protocol::ProtocolStatus::kBadLength : r.status;
        ++counters_.malformed;
        ++counters_.by_status[static_cast<std::size_t>(code)];
        continue;
      }
      const protocol::SequenceVerdict v = filter_.check(r.value.sequence);
      if (v == protocol::SequenceVerdict::kDuplicate) {
        ++counters_.duplicates;
        continue;
      }
      if (v == protocol::SequenceVerdict::kStale) {
        ++counters_.stale;
        continue;
      }
      if (v == protocol::SequenceVerdict::kRestart) {
        ++counters_.restarts;
      }
      latest_ = r.value;
      has_input_ = true;
      sender_ = from;
      has_sender_ = true;
      ++counters_.accepted;
      ++accepted_now;
    }
    return accepted_now;
  }

  /// True once a valid input has been accepted.
  bool has_input() const noexcept { return has_input_; }

  /// The newest accepted input (default-constructed, sequence 0, before the first).
  const io::OperatorInput<S>& latest() const noexcept { return latest_; }

  /// HAL read_input: polls, then copies the newest input (the previous one again, same
  /// sequence, when nothing new arrived, so the core can see the link go stale).
  void read_input(io::OperatorInput<S>& in) noexcept {
    poll_input();
    in = latest_;
  }

  /// Encodes and sends one status packet without blocking.
  LinkStatus send_status(const io::Status<S>& s) noexcept {
    if (fd_ < 0) {
      return LinkStatus::kNotOpen;
    }
    const sockaddr_in* to = has_dest_ ? &dest_ : (has_sender_ ? &sender_ : nullptr);
    if (to == nullptr) {
      return LinkStatus::kNoDestination;
    }
    const protocol::EncodeResult e = protocol::encode(s, std::span<std::uint8_t>(tx_));
    if (e.status != protocol::ProtocolStatus::kOk) {
      ++counters_.send_errors;
      return LinkStatus::kEncodeError;
    }
    const ssize_t n = ::sendto(fd_, tx_.data(), e.size, MSG_DONTWAIT | MSG_NOSIGNAL,
                               as_sockaddr(to), sizeof(*to));
    if (n != static_cast<ssize_t>(e.size)) {
      ++counters_.send_errors;
      return LinkStatus::kSendError;
    }
    ++counters_.status_sent;
    return LinkStatus::kOk;
  }

  /// HAL publish_status: send_status() with the outcome left in the counters.
  void publish_status(const io::Status<S>& s) noexcept { (void)send_status(s); }

  const LinkCounters& counters() const noexcept { return counters_; }

 private:
  // Everything open() resets, so that re-opening starts from a clean state.
  void reset_state() noexcept {
    latest_ = io::OperatorInput<S>{};
    has_input_ = false;
    has_sender_ = false;
    has_dest_ = false;
    counters_ = LinkCounters{};
  }

  static bool make_address(const char* dotted, std::uint16_t port, sockaddr_in& out) noexcept {
    out = sockaddr_in{};
    out.sin_family = AF_INET;
    out.sin_port = htons(port);
    return dotted != nullptr && ::inet_pton(AF_INET, dotted, &out.sin_addr) == 1;
  }

  // The sockets API takes sockaddr*; sockaddr_in is its IPv4 form by POSIX definition.
  static sockaddr* as_sockaddr(sockaddr_in* a) noexcept { return reinterpret_cast<sockaddr*>(a); }
  static const sockaddr* as_sockaddr(const sockaddr_in* a) noexcept {
    return reinterpret_cast<const sockaddr*>(a);
  }

  int fd_ = -1;
  UdpLinkConfig config_{};
  protocol::SequenceFilter filter_{};
  io::OperatorInput<S> latest_{};
  bool has_input_ = false;
  sockaddr_in sender_{};
  bool has_sender_ = false;
  sockaddr_in dest_{};
  bool has_dest_ = false;
  LinkCounters counters_{};
  // One MTU: an operator-input packet is 144 bytes; anything larger is rejected as such.
  std::array<std::uint8_t, 1500> rx_{};
  std::array<std::uint8_t, protocol::kStatusBytes> tx_{};
};

}  // namespace teleop::hal

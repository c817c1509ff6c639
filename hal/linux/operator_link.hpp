#pragma once
// The robot's end of the authenticated operator link on Linux: one non-blocking UDP socket,
// and optionally the operator page's WebSocket (a PagePort fed by the page server's thread).
// Each poll drains what has arrived on both (bounded), runs every message through the one
// protocol::OperatorLinkGuard and keeps the newest authentic input, so a tick never waits
// on the network, garbage ahead of the real packet cannot hide it, and a packet is judged
// the same whichever way it came. Status goes only to where the newest accepted packet came
// from (an address, or the page's connection), at a bounded rate; an authentic packet that
// is not bound to this robot's nonce (an operator that has not learned it yet, or one from
// before a restart) gets a status answer at a bounded rate too, so the operator can learn
// the nonce and rebind. POSIX sockets are allowed here only (hal/linux/); no heap.

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>

#include "firmware/io/operator_input.hpp"
#include "firmware/io/status.hpp"
#include "firmware/protocol/authenticator.hpp"
#include "firmware/protocol/operator_input_packet.hpp"
#include "firmware/protocol/operator_link_guard.hpp"
#include "firmware/protocol/status_packet.hpp"
#include "hal/linux/monotonic_clock.hpp"
#include "hal/linux/page_port.hpp"
#include "hal/linux/random.hpp"

namespace teleop::hal {

/// Outcome of opening the link or sending a status.
enum class LinkStatus : std::uint8_t {
  kOk = 0,
  kNotOpen = 1,        ///< open() has not succeeded
  kBadAddress = 2,     ///< not a dotted IPv4 address
  kSocketError = 3,    ///< socket() failed
  kBindError = 4,      ///< bind() failed (port in use, address not local)
  kNoDestination = 5,  ///< no authenticated operator packet accepted yet
  kEncodeError = 6,    ///< the status holds a value the packet rejects (NaN, range)
  kSendError = 7,      ///< sendto() failed or would block: this status is dropped
  kNotDue = 8,         ///< less than status_period_ns since the last status: not sent
  kBadNonce = 9,       ///< open() with robot nonce 0
};

/// Where the link listens and its rate limits.
struct LinkConfig {
  const char* bind_address = "0.0.0.0";                 ///< dotted IPv4 to listen on
  std::uint16_t bind_port = 0;                          ///< 0: an ephemeral port (see local_port())
  std::uint32_t max_datagrams_per_poll = 256;           ///< bound on one poll's receive work
  std::uint64_t status_period_ns = 20'000'000;          ///< least time between statuses [ns]
  std::uint64_t unbound_reply_period_ns = 100'000'000;  ///< least time between answers [ns]
  protocol::GuardConfig guard{};
};

/// What the link itself has seen since open() (the guard counts each verdict).
struct LinkCounters {
  std::uint32_t datagrams = 0;  ///< received, of any content
  std::uint32_t oversize = 0;   ///< larger than one MTU: dropped before the guard
  std::uint32_t receive_errors = 0;
  std::uint32_t status_sent = 0;      ///< to the authenticated operator
  std::uint32_t unbound_replies = 0;  ///< status answers to unbound packets
  std::uint32_t encode_errors = 0;
  std::uint32_t send_errors = 0;
  std::uint32_t nonce_rotations = 0;  ///< the guard's retired table filled up
  std::uint32_t page_messages = 0;    ///< of the datagrams, WebSocket messages from the page
};

/// The robot's operator link (UDP, and the page's WebSocket once attached) for a core of
/// scalar S, authenticated by A. Not copyable (it owns a socket). Holds a reference to the
/// authenticator given to open().
template <class S, protocol::MessageAuthenticator A>
class OperatorLink {
 public:
  OperatorLink() noexcept = default;
  OperatorLink(const OperatorLink&) = delete;
  OperatorLink& operator=(const OperatorLink&) = delete;
  ~OperatorLink() { close(); }

  /// Opens and binds the socket (closing any previous one) and starts a fresh guard with
  /// `robot_nonce` (random, never 0: hal::random_u64()); resets input and counters.
  LinkStatus open(const LinkConfig& config, const A& auth, std::uint64_t robot_nonce) noexcept {
    close();
    reset_state();
    config_ = config;
    if (robot_nonce == 0) {
      return LinkStatus::kBadNonce;
    }
    sockaddr_in local{};
    if (!make_address(config.bind_address, config.bind_port, local)) {
      return LinkStatus::kBadAddress;
    }
    fd_ = ::socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
    if (fd_ < 0) {
      return LinkStatus::kSocketError;
    }
    if (::bind(fd_, as_sockaddr(&local), sizeof(local)) != 0) {
      close();
      return LinkStatus::kBindError;
    }
    auth_ = &auth;
    guard_.emplace(auth, robot_nonce, config.guard);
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

  /// Takes the operator page's messages too, from now on (nullptr: UDP only). The port must
  /// outlive the link's use of it; call between ticks, before the first.
  void attach_page(PagePort* port) noexcept { page_ = port; }

  /// The bound port (the ephemeral one when bind_port was 0), or 0 when closed.
  std::uint16_t local_port() const noexcept {
    sockaddr_in a{};
    socklen_t len = sizeof(a);
    if (fd_ < 0 || ::getsockname(fd_, as_sockaddr(&a), &len) != 0) {
      return 0;
    }
    return ntohs(a.sin_port);
  }

  /// Waits up to `timeout_ms` [ms] for a datagram (0: just check). For tools and tests
  /// that have nothing else to do; the control loop itself only calls poll_input().
  bool wait_readable(int timeout_ms) const noexcept {
    if (fd_ < 0) {
      return false;
    }
    pollfd p{fd_, POLLIN, 0};
    return ::poll(&p, 1, timeout_ms) > 0 && (p.revents & POLLIN) != 0;
  }

  /// One tick's receive: starts the guard's tick, then takes every pending page message and
  /// UDP datagram (at most max_datagrams_per_poll in all, the page's first: its one
  /// connection is the page's operator, while anyone on the network can flood the UDP
  /// port) without blocking, all stamped `now_ns` [ns, monotonic]. Every message goes
  /// through the guard; each accepted one is newer than the last, so the newest authentic
  /// packet wins. Returns how many were accepted.
  std::uint32_t poll_input(std::uint64_t now_ns) noexcept {
    if (fd_ < 0 || !guard_) {
      return 0;
    }
    guard_->begin_tick();
    std::uint32_t accepted_now = 0;
    std::uint32_t i = 0;
    for (; page_ != nullptr && i < config_.max_datagrams_per_poll; ++i) {
      const DatagramSlot<PagePort::kInboundBytes>* m = page_->inbound.front();
      if (m == nullptr) {
        break;
      }
      ++counters_.datagrams;
      ++counters_.page_messages;
      if (!m->complete()) {
        ++counters_.oversize;
      } else {
        Peer from{};
        from.page_connection = m->connection;
        accepted_now += judge(m->view(), now_ns, from);
      }
      page_->inbound.release();
    }
    for (; i < config_.max_datagrams_per_poll; ++i) {
      Peer from{};
      socklen_t from_len = sizeof(from.udp);
      const ssize_t n = ::recvfrom(fd_, rx_.data(), rx_.size(), MSG_DONTWAIT | MSG_TRUNC,
                                   as_sockaddr(&from.udp), &from_len);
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
      if (static_cast<std::size_t>(n) > rx_.size()) {
        ++counters_.oversize;
        continue;
      }
      accepted_now += judge(std::span<const std::uint8_t>(rx_.data(), static_cast<std::size_t>(n)),
                            now_ns, from);
    }
    return accepted_now;
  }

  /// True once an authentic input has been accepted.
  bool has_input() const noexcept { return has_input_; }
  /// The newest accepted input (default-constructed before the first).
  const io::OperatorInput<S>& latest() const noexcept { return latest_; }
  /// The poll time at which latest() was accepted [ns] (0 before the first).
  std::uint64_t latest_rx_ns() const noexcept { return latest_rx_ns_; }
  /// The accepted operator session id (0 before the first).
  std::uint64_t operator_session() const noexcept { return guard_ ? guard_->session() : 0; }
  /// This robot session's nonce (0 when not open).
  std::uint64_t robot_nonce() const noexcept { return guard_ ? guard_->nonce() : 0; }

  /// Sends, without blocking: first a pending answer to an unbound packet (at most once per
  /// unbound_reply_period_ns; a blank status, for the nonce in its header), then `s` to the sender
  /// of the newest accepted packet if status_period_ns has passed since the last one. Returns the
  /// regular send's outcome.
  LinkStatus send_status(const io::Status<S>& s, std::uint64_t now_ns) noexcept {
    if (fd_ < 0 || !guard_) {
      return LinkStatus::kNotOpen;
    }
    if (has_unbound_ &&
        due(now_ns, last_unbound_ns_, has_replied_, config_.unbound_reply_period_ns)) {
      has_unbound_ = false;
      // A blank status: the answer tells the nonce, nothing of the robot. A recorded
      // handshake packet passes the tag again and again, so its sender is no one trusted.
      if (send_one(blank_status_, now_ns, unbound_session_, unbound_to_) == LinkStatus::kOk) {
        ++counters_.unbound_replies;
        last_unbound_ns_ = now_ns;
        has_replied_ = true;
      }
    }
    if (!has_sender_) {
      return LinkStatus::kNoDestination;
    }
    if (!due(now_ns, last_status_ns_, has_sent_, config_.status_period_ns)) {
      return LinkStatus::kNotDue;
    }
    const LinkStatus r = send_one(s, now_ns, guard_->session(), sender_);
    if (r == LinkStatus::kOk) {
      ++counters_.status_sent;
      last_status_ns_ = now_ns;
      has_sent_ = true;
    }
    return r;
  }

  /// HAL read_input: polls now, then copies the newest input (the previous one again, same
  /// sequence, when nothing new arrived, so the core can see the link go stale).
  void read_input(io::OperatorInput<S>& in) noexcept {
    poll_input(monotonic_ns());
    in = latest_;
  }

  /// HAL publish_status: send_status() now, the outcome left in the counters.
  void publish_status(const io::Status<S>& s) noexcept { (void)send_status(s, monotonic_ns()); }

  const LinkCounters& counters() const noexcept { return counters_; }
  /// The guard's per-verdict counters (all zero when not open).
  protocol::GuardCounters guard_counters() const noexcept {
    return guard_ ? guard_->counters() : protocol::GuardCounters{};
  }

 private:
  /// Where a message came from: a UDP address, or (page_connection != 0) the page's
  /// WebSocket connection of that id.
  struct Peer {
    sockaddr_in udp{};
    std::uint32_t page_connection = 0;
  };

  /// One message through the guard; 1 when it is the new latest input.
  std::uint32_t judge(std::span<const std::uint8_t> d, std::uint64_t now_ns,
                      const Peer& from) noexcept {
    const protocol::Verdict v = guard_->check(d, now_ns, candidate_);
    std::uint32_t accepted = 0;
    if (v == protocol::Verdict::kAccepted) {
      latest_ = candidate_;
      has_input_ = true;
      latest_rx_ns_ = now_ns;
      sender_ = from;
      has_sender_ = true;
      accepted = 1;
    } else if (v == protocol::Verdict::kUnbound) {
      // Authentic (the tag passed): remember whom to tell the nonce; answered at a
      // bounded rate by send_status().
      unbound_to_ = from;
      unbound_session_ = protocol::get_header(d).session_id;
      has_unbound_ = true;
    }
    if (from.page_connection != 0) {
      if (v == protocol::Verdict::kAccepted) {
        page_->note_accepted(from.page_connection, static_cast<std::uint32_t>(now_ns / 1'000'000));
      } else if (v != protocol::Verdict::kUnbound && v != protocol::Verdict::kLate) {
        page_->note_rejected(from.page_connection, v);  // the page tells its operator
      }
    }
    if (guard_->nonce_rotation_due() && guard_->rotate_nonce(random_u64())) {
      ++counters_.nonce_rotations;
    }
    return accepted;
  }

  static bool due(std::uint64_t now, std::uint64_t last, bool has_last,
                  std::uint64_t period) noexcept {
    return !has_last || now - last >= period;
  }

  LinkStatus send_one(const io::Status<S>& s, std::uint64_t now_ns, std::uint64_t peer,
                      const Peer& to) noexcept {
    const protocol::Header h{0, guard_->nonce(), status_counter_ + 1, now_ns, peer};
    const protocol::EncodeResult e = protocol::encode_status(s, h, *auth_, std::span(tx_));
    if (e.status != protocol::ProtocolStatus::kOk) {
      ++counters_.encode_errors;
      return LinkStatus::kEncodeError;
    }
    ++status_counter_;  // consumed even if the send fails: a counter is never reused
    if (to.page_connection != 0) {
      // The server sends it, to that connection only if it is still the page's operator.
      const bool queued = page_ != nullptr &&
                          page_->outbound.push(std::span<const std::uint8_t>(tx_.data(), e.size),
                                               to.page_connection);
      if (page_ != nullptr) {
        page_->wake();
      }
      if (!queued) {
        ++counters_.send_errors;
        return LinkStatus::kSendError;
      }
      return LinkStatus::kOk;
    }
    const ssize_t n = ::sendto(fd_, tx_.data(), e.size, MSG_DONTWAIT | MSG_NOSIGNAL,
                               as_sockaddr(&to.udp), sizeof(to.udp));
    if (n != static_cast<ssize_t>(e.size)) {
      ++counters_.send_errors;
      return LinkStatus::kSendError;
    }
    return LinkStatus::kOk;
  }

  // Everything open() resets, so that re-opening starts from a clean state.
  void reset_state() noexcept {
    guard_.reset();
    auth_ = nullptr;
    latest_ = io::OperatorInput<S>{};
    has_input_ = false;
    latest_rx_ns_ = 0;
    has_sender_ = false;
    has_unbound_ = false;
    has_sent_ = false;
    has_replied_ = false;
    status_counter_ = 0;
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
  LinkConfig config_{};
  const A* auth_ = nullptr;
  std::optional<protocol::OperatorLinkGuard<S, A>> guard_{};
  io::OperatorInput<S> latest_{};
  io::OperatorInput<S> candidate_{};
  bool has_input_ = false;
  std::uint64_t latest_rx_ns_ = 0;
  PagePort* page_ = nullptr;
  Peer sender_{};
  bool has_sender_ = false;
  Peer unbound_to_{};
  std::uint64_t unbound_session_ = 0;
  bool has_unbound_ = false;
  std::uint64_t last_status_ns_ = 0;
  bool has_sent_ = false;
  std::uint64_t last_unbound_ns_ = 0;
  bool has_replied_ = false;
  std::uint64_t status_counter_ = 0;
  LinkCounters counters_{};
  io::Status<S> blank_status_{};
  // One MTU: an operator packet is 184 bytes; anything larger is rejected as such.
  std::array<std::uint8_t, 1500> rx_{};
  std::array<std::uint8_t, protocol::kStatusBytes> tx_{};
};

}  // namespace teleop::hal

#pragma once
// Where the operator page's WebSocket meets the operator link: two fixed rings between the
// page server's thread and the control tick, and what each side tells the other about the
// one connection that may drive the robot (its owner). The tick runs every message through
// the same guard as a UDP datagram; the server decides who owns the connection slot from
// how recently one of the owner's packets was accepted. Nothing here blocks or allocates, and
// nothing here knows the WebSocket library, so the link stays testable without a server.

#include <atomic>
#include <cstddef>
#include <cstdint>

#include "firmware/protocol/guard_verdict.hpp"
#include "firmware/protocol/status_packet.hpp"
#include "hal/linux/datagram_ring.hpp"

namespace teleop::hal {

/// The two directions of the page's link and the owner's standing.
class PagePort {
 public:
  /// Messages from the owner waiting for the tick: as many as one tick may judge (the link's
  /// budget), two seconds of a 120 Hz headset, so that a burst after the server's thread was
  /// held up (the messages queue in TCP meanwhile) still reaches the tick whole. 384 kB.
  static constexpr std::size_t kInboundSlots = 257;
  /// One MTU, as on UDP: anything larger is counted oversize by the link.
  static constexpr std::size_t kInboundBytes = 1500;
  static constexpr std::size_t kOutboundSlots = 8;

  DatagramRing<kInboundSlots, kInboundBytes> inbound;
  DatagramRing<kOutboundSlots, protocol::kStatusBytes> outbound;

  /// Called by the link after it queued a status: wakes the server's thread. Must not block.
  using WakeFn = void (*)(void* context) noexcept;
  void set_wake(WakeFn fn, void* context) noexcept {
    wake_ = fn;
    wake_context_ = context;
  }
  void wake() const noexcept {
    if (wake_ != nullptr) {
      wake_(wake_context_);
    }
  }

  /// The link: a packet of `connection` was accepted at `now_ms` [ms, monotonic, low 32
  /// bits]. Only an accepted packet counts: a replayed or unbound one passes the tag too,
  /// and must not keep a recorder in the slot. Connection and time travel in one atomic
  /// word, so the server never reads one connection's time as another's.
  void note_accepted(std::uint32_t connection, std::uint32_t now_ms) noexcept {
    accepted_.store(pack(connection, now_ms), std::memory_order_release);
  }
  /// The server: when a packet of `connection` was last accepted, if one ever was.
  bool last_accepted(std::uint32_t connection, std::uint32_t& ms) const noexcept {
    const std::uint64_t v = accepted_.load(std::memory_order_acquire);
    ms = static_cast<std::uint32_t>(v);
    return static_cast<std::uint32_t>(v >> 32U) == connection;
  }

  /// The link: a packet of `connection` was refused with `verdict`.
  void note_rejected(std::uint32_t connection, protocol::Verdict verdict) noexcept {
    const std::uint64_t v = rejected_.load(std::memory_order_relaxed);
    const std::uint32_t count =
        static_cast<std::uint32_t>(v >> 32U) == connection ? static_cast<std::uint32_t>(v) + 1 : 1;
    last_verdict_.store(static_cast<std::uint8_t>(verdict), std::memory_order_relaxed);
    rejected_.store(pack(connection, count), std::memory_order_release);
  }
  /// The server: how many of `connection`'s packets were refused (0 if none), and the last
  /// reason.
  std::uint32_t rejected(std::uint32_t connection, protocol::Verdict& last) const noexcept {
    const std::uint64_t v = rejected_.load(std::memory_order_acquire);
    last = static_cast<protocol::Verdict>(last_verdict_.load(std::memory_order_relaxed));
    return static_cast<std::uint32_t>(v >> 32U) == connection ? static_cast<std::uint32_t>(v) : 0;
  }

 private:
  static std::uint64_t pack(std::uint32_t hi, std::uint32_t lo) noexcept {
    return (static_cast<std::uint64_t>(hi) << 32U) | lo;
  }

  WakeFn wake_ = nullptr;
  void* wake_context_ = nullptr;
  std::atomic<std::uint64_t> accepted_{0};
  std::atomic<std::uint64_t> rejected_{0};
  std::atomic<std::uint8_t> last_verdict_{0};
};

}  // namespace teleop::hal

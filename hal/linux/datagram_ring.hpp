#pragma once
// A fixed single-producer single-consumer ring of datagrams between two threads: the
// operator page's server thread hands each WebSocket message to the control tick, and the
// tick hands statuses back, without either one waiting on the other or allocating. Each
// slot keeps the message's real size, so a message larger than a slot still travels (as a
// size without bytes) and is counted by the consumer exactly as an oversize UDP datagram.

#include <algorithm>
#include <array>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <span>

namespace teleop::hal {

/// One message in a ring: its bytes (the first min(size, Bytes)), its real size and whom it
/// came from or is for (a connection id; 0 is never a connection).
template <std::size_t Bytes>
struct DatagramSlot {
  std::uint32_t size = 0;        ///< the message's real size [bytes]; may exceed Bytes
  std::uint32_t connection = 0;  ///< the WebSocket connection
  std::array<std::uint8_t, Bytes> bytes{};

  /// True when the bytes are the whole message.
  bool complete() const noexcept { return size <= Bytes; }
  std::span<const std::uint8_t> view() const noexcept {
    return {bytes.data(), std::min<std::size_t>(size, Bytes)};
  }
};

/// Slots - 1 messages in flight at most (one slot tells full from empty). Lock-free: push()
/// on one thread only, pop() on one other thread only.
template <std::size_t Slots, std::size_t Bytes>
class DatagramRing {
  static_assert(Slots >= 2, "one slot is always free");

 public:
  /// Copies `message` (its first Bytes when longer) for `connection`; `real_size` is the
  /// whole message's size when `message` is only its start (0: message.size()). False when
  /// the ring is full, and the message is then dropped by the producer, which counts it.
  bool push(std::span<const std::uint8_t> message, std::uint32_t connection,
            std::uint32_t real_size = 0) noexcept {
    const std::size_t head = head_.load(std::memory_order_relaxed);
    const std::size_t next = (head + 1) % Slots;
    if (next == tail_.load(std::memory_order_acquire)) {
      return false;
    }
    DatagramSlot<Bytes>& s = slots_[head];
    s.size = real_size != 0 ? real_size : static_cast<std::uint32_t>(message.size());
    s.connection = connection;
    std::copy_n(message.begin(), std::min(message.size(), Bytes), s.bytes.begin());
    head_.store(next, std::memory_order_release);
    return true;
  }

  /// The oldest message, or nullptr when the ring is empty. The slot stays the consumer's
  /// until release(); nothing is copied.
  const DatagramSlot<Bytes>* front() const noexcept {
    const std::size_t tail = tail_.load(std::memory_order_relaxed);
    return tail == head_.load(std::memory_order_acquire) ? nullptr : &slots_[tail];
  }

  /// Frees the slot front() returned.
  void release() noexcept {
    const std::size_t tail = tail_.load(std::memory_order_relaxed);
    tail_.store((tail + 1) % Slots, std::memory_order_release);
  }

  bool empty() const noexcept { return front() == nullptr; }

 private:
  std::array<DatagramSlot<Bytes>, Slots> slots_{};
  alignas(64) std::atomic<std::size_t> head_{0};
  alignas(64) std::atomic<std::size_t> tail_{0};
};

}  // namespace teleop::hal

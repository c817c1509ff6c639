#pragma once
// Datagrams held back until their send time, for tools/send's --jitter: a fixed number of
// slots, each one packet; the earliest due leaves first, so a later packet with a shorter
// delay overtakes an earlier one (the reordering a jittery network produces).

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

namespace teleop::send {

template <std::size_t kSlots, std::size_t kBytes>
class DelayQueue {
 public:
  /// Holds `bytes` until `due_ns`. False (and nothing held) when every slot is taken or the
  /// datagram is larger than a slot.
  bool push(std::span<const std::uint8_t> bytes, std::uint64_t due_ns) noexcept {
    if (bytes.size() > kBytes) {
      return false;
    }
    for (Slot& s : slots_) {
      if (!s.used) {
        s.used = true;
        s.due_ns = due_ns;
        s.order = next_order_++;
        s.size = bytes.size();
        for (std::size_t i = 0; i < bytes.size(); ++i) {
          s.bytes[i] = bytes[i];
        }
        return true;
      }
    }
    return false;
  }

  /// The earliest datagram due by `now_ns` (ties: the first pushed), removed from the queue;
  /// an empty span when none is due. The span stays valid until the next push.
  std::span<const std::uint8_t> pop_due(std::uint64_t now_ns) noexcept {
    Slot* best = nullptr;
    for (Slot& s : slots_) {
      if (s.used && s.due_ns <= now_ns &&
          (best == nullptr || s.due_ns < best->due_ns ||
           (s.due_ns == best->due_ns && s.order < best->order))) {
        best = &s;
      }
    }
    if (best == nullptr) {
      return {};
    }
    best->used = false;
    return {best->bytes.data(), best->size};
  }

  bool empty() const noexcept {
    for (const Slot& s : slots_) {
      if (s.used) {
        return false;
      }
    }
    return true;
  }

 private:
  struct Slot {
    bool used = false;
    std::uint64_t due_ns = 0;
    std::uint64_t order = 0;
    std::size_t size = 0;
    std::array<std::uint8_t, kBytes> bytes{};
  };
  std::array<Slot, kSlots> slots_{};
  std::uint64_t next_order_ = 0;
};

}  // namespace teleop::send

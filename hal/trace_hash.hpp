#pragma once
// A 32-bit FNV-1a hash of a command trace: the fingerprint that proves a fixed-point run
// is bit-identical on every target (host x86, aarch64 under qemu, Cortex-M under qemu).
// It hashes each scalar's object representation, so two traces hash alike only when every
// bit of every command matches. All supported targets are little-endian (asserted), so the
// byte order of a representation is the same everywhere.

#include <array>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <type_traits>

#include "firmware/io/command.hpp"

namespace teleop::hal {

static_assert(std::endian::native == std::endian::little,
              "trace hashes compare object representations: little-endian targets only");

/// Incremental FNV-1a (32-bit); the empty trace hashes to the offset basis.
class TraceHash {
 public:
  static constexpr std::uint32_t kOffsetBasis = 2166136261u;
  static constexpr std::uint32_t kPrime = 16777619u;

  /// Folds in the object representation of a trivially copyable value (a scalar: no
  /// padding bytes, so nothing indeterminate is hashed).
  template <class T>
  requires std::is_trivially_copyable_v<T> && std::has_unique_object_representations_v<T>
  constexpr void add(const T& value) noexcept {
    const auto bytes = std::bit_cast<std::array<unsigned char, sizeof(T)>>(value);
    for (const unsigned char b : bytes) {
      hash_ = (hash_ ^ b) * kPrime;
    }
  }

  /// Floats have no unique representation in the standard's sense (+0/-0), but their
  /// bits are what "bit-exact" means; hash the bits.
  constexpr void add(float value) noexcept { add(std::bit_cast<std::uint32_t>(value)); }
  constexpr void add(double value) noexcept { add(std::bit_cast<std::uint64_t>(value)); }
  constexpr void add(bool value) noexcept { add(static_cast<std::uint8_t>(value ? 1 : 0)); }

  /// Every field of one tick's command, in declaration order.
  template <class S>
  constexpr void add(const io::Command<S>& c) noexcept {
    for (const S v : c.head_pan_tilt_rad) {
      add(v);
    }
    for (const auto& arm : c.arm_q_rad) {
      for (const S v : arm) {
        add(v);
      }
    }
    for (const bool closed : c.gripper_closed) {
      add(closed);
    }
    add(c.torso_lift_m);
    add(c.base.vx_mps);
    add(c.base.vy_mps);
    add(c.base.wz_radps);
  }

  constexpr std::uint32_t value() const noexcept { return hash_; }

 private:
  std::uint32_t hash_ = kOffsetBasis;
};

}  // namespace teleop::hal

namespace teleop::hal {

/// A ScriptedHal sink that folds every tick's command into a TraceHash.
struct TraceHashSink {
  TraceHash hash;

  template <class S, class Status, class Record>
  void operator()(const io::Command<S>& c, const Status& /*status*/,
                  const Record& /*record*/) noexcept {
    hash.add(c);
  }
};

}  // namespace teleop::hal

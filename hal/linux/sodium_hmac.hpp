#pragma once
// HMAC-SHA-256 truncated to 128 bits with a pre-shared 256-bit key, from libsodium: the
// link's protocol::MessageAuthenticator on Linux. The keyed inner and outer hash states are
// computed once at construction (two SHA-256 blocks per message saved) and wiped with the
// key in the destructor. Not copyable, so no stray copy of the key outlives it.

#include <sodium.h>

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

#include "firmware/protocol/authenticator.hpp"

namespace teleop::hal {

class SodiumHmac128 {
 public:
  static constexpr std::size_t kTagBytes = 16;
  static constexpr std::size_t kKeyBytes = crypto_auth_hmacsha256_KEYBYTES;

  /// Keys the MAC. If libsodium cannot initialise, ok() is false and verify() refuses
  /// every tag (fails closed).
  explicit SodiumHmac128(std::span<const std::uint8_t, kKeyBytes> key) noexcept
      : ok_(sodium_init() >= 0) {
    if (ok_) {
      ok_ = crypto_auth_hmacsha256_init(&keyed_, key.data(), key.size()) == 0;
    }
  }
  SodiumHmac128(const SodiumHmac128&) = delete;
  SodiumHmac128& operator=(const SodiumHmac128&) = delete;
  ~SodiumHmac128() { sodium_memzero(&keyed_, sizeof(keyed_)); }

  /// True when libsodium initialised and took the key.
  bool ok() const noexcept { return ok_; }

  /// The first 16 bytes of HMAC-SHA-256(key, msg); all zeros when !ok().
  void tag(std::span<const std::uint8_t> msg,
           std::span<std::uint8_t, kTagBytes> out) const noexcept {
    std::array<std::uint8_t, crypto_auth_hmacsha256_BYTES> full{};
    if (ok_) {
      mac(msg, full);
    }
    for (std::size_t i = 0; i < kTagBytes; ++i) {
      out[i] = full[i];
    }
    sodium_memzero(full.data(), full.size());
  }

  /// True when `tag` is msg's tag; the comparison takes the same time whatever bytes differ.
  bool verify(std::span<const std::uint8_t> msg,
              std::span<const std::uint8_t, kTagBytes> tag) const noexcept {
    if (!ok_) {
      return false;
    }
    std::array<std::uint8_t, crypto_auth_hmacsha256_BYTES> full{};
    mac(msg, full);
    const bool same = sodium_memcmp(full.data(), tag.data(), kTagBytes) == 0;
    sodium_memzero(full.data(), full.size());
    return same;
  }

 private:
  void mac(std::span<const std::uint8_t> msg,
           std::array<std::uint8_t, crypto_auth_hmacsha256_BYTES>& full) const noexcept {
    crypto_auth_hmacsha256_state st = keyed_;  // a copy: the keyed state is reused
    crypto_auth_hmacsha256_update(&st, msg.data(), msg.size());
    crypto_auth_hmacsha256_final(&st, full.data());
    sodium_memzero(&st, sizeof(st));
  }

  crypto_auth_hmacsha256_state keyed_{};
  bool ok_;
};

static_assert(protocol::MessageAuthenticator<SodiumHmac128>);

}  // namespace teleop::hal

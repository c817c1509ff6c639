#pragma once
// Random session ids and nonces from libsodium's CSPRNG (getrandom() on Linux): an attacker
// must not be able to guess the next robot nonce or operator session id.

#include <sodium.h>

#include <cstdint>

namespace teleop::hal {

/// A uniformly random 64-bit value, never 0 (0 means "none" on the wire).
inline std::uint64_t random_u64() noexcept {
  // Idempotent; randombytes works (from getrandom()) even if it fails, so the result
  // does not matter here.
  if (sodium_init() < 0) {
    randombytes_stir();
  }
  std::uint64_t v = 0;
  while (v == 0) {
    randombytes_buf(&v, sizeof(v));
  }
  return v;
}

}  // namespace teleop::hal

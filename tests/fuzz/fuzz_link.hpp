#pragma once
// The fixed link of the packet targets: the test key (bytes 0..31, as in the protocol tests),
// the robot's first nonce and how the target rotates it, and the operator session the status
// target plays. Shared by the targets, the mutator and make_seeds, so a seed and a mutant are
// tagged under the key the target checks with.

#include <array>
#include <cstdint>
#include <span>

#include "hal/linux/sodium_hmac.hpp"

namespace teleop::fuzz {

inline constexpr std::uint64_t kRobotNonce = 0x5EED5EED12345678ULL;
inline constexpr std::uint64_t kOperatorSession = 0xA000000000000001ULL;
/// The guard's tag checks per tick in the operator target: small, so that a stream of
/// kMaxDatagrams can spend the budget and reach kRateLimited.
inline constexpr std::uint32_t kTagChecksPerTick = 4;

/// The nonce the target rotates to after `nonce` (a real robot draws a random one; a fixed
/// sequence lets a seed hold packets bound to the second nonce).
constexpr std::uint64_t next_nonce(std::uint64_t nonce) noexcept {
  return nonce * 6364136223846793005ULL + 1442695040888963407ULL;
}

/// The authenticator under the test key, built once per process.
inline const hal::SodiumHmac128& fuzz_auth() {
  static const std::array<std::uint8_t, 32> key = [] {
    std::array<std::uint8_t, 32> k{};
    for (std::size_t i = 0; i < k.size(); ++i) {
      k[i] = static_cast<std::uint8_t>(i);
    }
    return k;
  }();
  static const hal::SodiumHmac128 auth{std::span<const std::uint8_t, 32>(key)};
  return auth;
}

}  // namespace teleop::fuzz

#pragma once
// The message authenticator the link's packets are signed with, as a concept: the firmware
// has no crypto code of its own; a platform supplies one (hal/linux/sodium_hmac.hpp wraps
// libsodium's HMAC-SHA-256). Chosen at compile time, no virtual call.

#include <concepts>
#include <cstddef>
#include <cstdint>
#include <span>

namespace teleop::protocol {

/// A MAC with a 16-byte tag under a key the object holds:
///  - tag(msg, out): writes the tag of `msg`;
///  - verify(msg, tag): true when `tag` is msg's tag, compared in constant time (the time
///    must not tell a forger how many leading bytes were right).
template <class A>
concept MessageAuthenticator = requires(const A& a, std::span<const std::uint8_t> msg,
                                        std::span<std::uint8_t, 16> out,
                                        std::span<const std::uint8_t, 16> tag) {
  requires A::kTagBytes == std::size_t{16};
  { a.tag(msg, out) }
  noexcept->std::same_as<void>;
  { a.verify(msg, tag) }
  noexcept->std::same_as<bool>;
};

}  // namespace teleop::protocol

#pragma once
// A fixed-capacity text line for reports without printf (newlib's printf family pulls in
// malloc). Appends truncate silently at capacity; the last byte is always the NUL.

#include <array>
#include <cstddef>
#include <cstdint>

namespace teleop::hal::bare_metal {

/// A NUL-terminated line of at most Capacity - 1 characters.
template <std::size_t Capacity>
class LineBuffer {
  static_assert(Capacity >= 2);

 public:
  LineBuffer& append(const char* text) noexcept {
    for (; *text != '\0'; ++text) {
      put(*text);
    }
    return *this;
  }

  /// `value` as 0x followed by exactly 8 lower-case hex digits (the trace hash format).
  LineBuffer& append_hex(std::uint32_t value) noexcept {
    append("0x");
    for (int shift = 28; shift >= 0; shift -= 4) {
      const auto nibble = static_cast<unsigned>((value >> shift) & 0xFu);
      put(static_cast<char>(nibble < 10 ? '0' + nibble : 'a' + (nibble - 10)));
    }
    return *this;
  }

  /// `value` in decimal, no padding.
  LineBuffer& append_dec(std::uint64_t value) noexcept {
    std::array<char, 20> digits{};
    std::size_t n = 0;
    do {
      digits[n++] = static_cast<char>('0' + value % 10);
      value /= 10;
    } while (value != 0);
    while (n > 0) {
      put(digits[--n]);
    }
    return *this;
  }

  const char* c_str() const noexcept { return text_.data(); }
  std::size_t size() const noexcept { return size_; }

 private:
  void put(char c) noexcept {
    if (size_ + 1 < Capacity) {
      text_[size_++] = c;
      text_[size_] = '\0';
    }
  }

  std::array<char, Capacity> text_{};
  std::size_t size_ = 0;
};

}  // namespace teleop::hal::bare_metal

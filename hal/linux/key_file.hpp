#pragma once
// The link's pre-shared key on Linux: a file of exactly 64 hex digits (either case) and at
// most one line end ("\n" or "\r\n"), as tools/keygen writes it. The file must be a regular
// file owned by the effective user with no group or other permission bit, so a key that
// others could read or replace is refused before it is trusted. No heap; the bytes read are
// wiped before returning.

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstddef>
#include <cstdint>
#include <cstring>

namespace teleop::hal {

/// The key's size [bytes] (256 bits).
inline constexpr std::size_t kLinkKeyBytes = 32;
using LinkKey = std::array<std::uint8_t, kLinkKeyBytes>;

/// Outcome of loading a key file, in the order the checks run.
enum class KeyFileStatus : std::uint8_t {
  kOk = 0,
  kMissing = 1,        ///< no such file (or a path component is not a directory)
  kNotRegular = 2,     ///< a symlink, directory, FIFO, device or socket
  kUnreadable = 3,     ///< permission denied or an I/O error
  kWrongOwner = 4,     ///< not owned by the effective uid
  kTooPermissive = 5,  ///< a group or other permission bit is set (must be 0600 or 0400)
  kBadFormat = 6,      ///< not 64 hex digits and an optional line end (see KeyFormatError)
  kAllZero = 7,        ///< 64 zero digits: a placeholder, never a real key
};

/// Why a file's content is kBadFormat.
enum class KeyFormatError : std::uint8_t {
  kNone = 0,
  kShort = 1,   ///< hex digits only, fewer than 64
  kLong = 2,    ///< hex digits only, more than 64
  kNotHex = 3,  ///< a character other than a hex digit (a second line end counts)
};

/// A load's outcome; `key` holds the key only when status is kOk (else zeros).
struct KeyFileResult {
  KeyFileStatus status = KeyFileStatus::kMissing;
  KeyFormatError format = KeyFormatError::kNone;  ///< set when status is kBadFormat
  LinkKey key{};
  bool ok() const noexcept { return status == KeyFileStatus::kOk; }
};

/// One line for an operator, saying what is wrong and what to do.
constexpr const char* to_message(KeyFileStatus s) noexcept {
  switch (s) {
    case KeyFileStatus::kOk:
      return "key file loaded";
    case KeyFileStatus::kMissing:
      return "key file not found (create one with tools/keygen FILE)";
    case KeyFileStatus::kNotRegular:
      return "key file is not a regular file (symlinks, directories and devices are refused)";
    case KeyFileStatus::kUnreadable:
      return "key file cannot be read (permission denied or I/O error)";
    case KeyFileStatus::kWrongOwner:
      return "key file is not owned by the user running this program";
    case KeyFileStatus::kTooPermissive:
      return "key file is accessible to group or others (chmod 600 FILE)";
    case KeyFileStatus::kBadFormat:
      return "key file is not 64 hex digits followed by at most one line end";
    case KeyFileStatus::kAllZero:
      return "key file holds the all-zero key (generate a real one with tools/keygen FILE)";
  }
  return "unknown key file status";
}

/// One line for the detail of a kBadFormat.
constexpr const char* to_message(KeyFormatError e) noexcept {
  switch (e) {
    case KeyFormatError::kNone:
      return "well formed";
    case KeyFormatError::kShort:
      return "short: fewer than 64 hex digits";
    case KeyFormatError::kLong:
      return "long: more than 64 hex digits";
    case KeyFormatError::kNotHex:
      return "not hex: a character other than 0-9, a-f, A-F before the line end";
  }
  return "unknown key format error";
}

namespace key_detail {
/// The most a key file is read [bytes]: far above the 66 of a valid one, so any longer file
/// is still reported as long, and a large file is never read whole.
inline constexpr std::size_t kMaxRead = 200;
inline constexpr std::size_t kHexDigits = 2 * kLinkKeyBytes;

constexpr int hex_value(char c) noexcept {
  if (c >= '0' && c <= '9') {
    return c - '0';
  }
  if (c >= 'a' && c <= 'f') {
    return c - 'a' + 10;
  }
  if (c >= 'A' && c <= 'F') {
    return c - 'A' + 10;
  }
  return -1;
}

/// Parses `n` bytes of file content into `r` (status kOk, kBadFormat or kAllZero).
inline void parse(const char* text, std::size_t n, KeyFileResult& r) noexcept {
  if (n >= 1 && text[n - 1] == '\n') {
    n -= n >= 2 && text[n - 2] == '\r' ? 2 : 1;
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (hex_value(text[i]) < 0) {
      r.status = KeyFileStatus::kBadFormat;
      r.format = KeyFormatError::kNotHex;
      return;
    }
  }
  if (n != kHexDigits) {
    r.status = KeyFileStatus::kBadFormat;
    r.format = n < kHexDigits ? KeyFormatError::kShort : KeyFormatError::kLong;
    return;
  }
  std::uint8_t any = 0;
  for (std::size_t i = 0; i < kLinkKeyBytes; ++i) {
    const int hi = hex_value(text[2 * i]);
    const int lo = hex_value(text[2 * i + 1]);
    r.key[i] = static_cast<std::uint8_t>(hi * 16 + lo);
    any = static_cast<std::uint8_t>(any | r.key[i]);
  }
  r.status = any == 0 ? KeyFileStatus::kAllZero : KeyFileStatus::kOk;
}

inline KeyFileStatus open_status(int error) noexcept {
  switch (error) {
    case ENOENT:
    case ENOTDIR:
      return KeyFileStatus::kMissing;
    case ELOOP:  // O_NOFOLLOW on a symlink: a key must not be redirected elsewhere
      return KeyFileStatus::kNotRegular;
    default:
      return KeyFileStatus::kUnreadable;
  }
}

/// Checks the opened file and reads its content into `r`.
inline void load_fd(int fd, KeyFileResult& r) noexcept {
  // fstat on the descriptor, not stat on the path: what is checked is what is read.
  struct stat st {};
  if (::fstat(fd, &st) != 0) {
    r.status = KeyFileStatus::kUnreadable;
    return;
  }
  if (!S_ISREG(st.st_mode)) {
    r.status = KeyFileStatus::kNotRegular;
    return;
  }
  if (st.st_uid != ::geteuid()) {
    r.status = KeyFileStatus::kWrongOwner;
    return;
  }
  if ((st.st_mode & (S_IRWXG | S_IRWXO)) != 0) {
    r.status = KeyFileStatus::kTooPermissive;
    return;
  }
  std::array<char, kMaxRead> buf{};
  std::size_t n = 0;
  bool read_ok = true;
  while (n < buf.size()) {
    const ssize_t got = ::read(fd, buf.data() + n, buf.size() - n);
    if (got < 0 && errno == EINTR) {
      continue;
    }
    if (got < 0) {
      read_ok = false;
      break;
    }
    if (got == 0) {
      break;
    }
    n += static_cast<std::size_t>(got);
  }
  if (read_ok) {
    parse(buf.data(), n, r);
  } else {
    r.status = KeyFileStatus::kUnreadable;
  }
  // The key's text must not outlive this call on the stack; explicit_bzero is not elided.
  ::explicit_bzero(buf.data(), buf.size());
}
}  // namespace key_detail

/// Loads the key file at `path` (see KeyFileStatus for the checks, in order). The open does
/// not follow a final symlink and does not block on a FIFO (O_NONBLOCK has no effect on a
/// regular file's reads).
inline KeyFileResult load_key_file(const char* path) noexcept {
  KeyFileResult r;
  if (path == nullptr) {
    return r;  // kMissing
  }
  const int fd = ::open(path, O_RDONLY | O_NOFOLLOW | O_CLOEXEC | O_NOCTTY | O_NONBLOCK);
  if (fd < 0) {
    r.status = key_detail::open_status(errno);
    return r;
  }
  key_detail::load_fd(fd, r);
  ::close(fd);
  if (!r.ok()) {
    ::explicit_bzero(r.key.data(), r.key.size());
  }
  return r;
}

}  // namespace teleop::hal

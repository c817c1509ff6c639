#pragma once
// The operator side's socket: one UDP socket connected to the robot, so the kernel delivers
// only the robot's datagrams to it. Non-blocking; waits are explicit and bounded.

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cstdint>
#include <span>

namespace teleop::send {

class UdpPeer {
 public:
  UdpPeer() noexcept = default;
  UdpPeer(const UdpPeer&) = delete;
  UdpPeer& operator=(const UdpPeer&) = delete;
  ~UdpPeer() {
    if (fd_ >= 0) {
      ::close(fd_);
    }
  }

  /// Opens a socket on an ephemeral port connected to `address`:`port`.
  bool open(const char* address, std::uint16_t port) noexcept {
    sockaddr_in to{};
    to.sin_family = AF_INET;
    to.sin_port = htons(port);
    if (::inet_pton(AF_INET, address, &to.sin_addr) != 1) {
      return false;
    }
    fd_ = ::socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
    // sockaddr_in is the IPv4 form of sockaddr by POSIX definition.
    return fd_ >= 0 && ::connect(fd_, reinterpret_cast<const sockaddr*>(&to), sizeof(to)) == 0;
  }

  /// Sends one datagram (an empty span sends an empty datagram). False when not all sent.
  bool send(std::span<const std::uint8_t> bytes) noexcept {
    const ssize_t n = ::send(fd_, bytes.data(), bytes.size(), MSG_DONTWAIT | MSG_NOSIGNAL);
    return n == static_cast<ssize_t>(bytes.size());
  }

  /// Receives one datagram into `buf` without waiting: its size, or -1 when none is there.
  /// A datagram larger than `buf` is reported with its real size (MSG_TRUNC).
  long receive(std::span<std::uint8_t> buf) noexcept {
    return static_cast<long>(::recv(fd_, buf.data(), buf.size(), MSG_DONTWAIT | MSG_TRUNC));
  }

  /// Waits up to `timeout_ms` for a datagram.
  bool wait_readable(int timeout_ms) const noexcept {
    pollfd p{fd_, POLLIN, 0};
    return ::poll(&p, 1, timeout_ms) > 0 && (p.revents & POLLIN) != 0;
  }

 private:
  int fd_ = -1;
};

}  // namespace teleop::send

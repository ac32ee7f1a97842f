#include "skate/hal/udp_socket.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace skate::hal::udp {

bool ParseLoopback(const std::string& text, in_addr* out) {
  in_addr a{};
  if (inet_pton(AF_INET, text.c_str(), &a) != 1) return false;
  if ((ntohl(a.s_addr) >> 24) != 127u) return false;
  *out = a;
  return true;
}

sockaddr_in LoopbackAddress(const in_addr& address, int port) {
  sockaddr_in s{};
  s.sin_family = AF_INET;
  s.sin_addr = address;
  s.sin_port = htons(static_cast<std::uint16_t>(port));
  return s;
}

Socket::Socket(const std::string& address, int port) {
  in_addr a{};
  if (!ParseLoopback(address, &a)) {
    throw std::runtime_error("UDP address '" + address +
                             "': only loopback addresses (127.x.x.x) are allowed");
  }
  if (port < 0 || port > 65535) throw std::runtime_error("UDP port out of range");
  fd_ = ::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC | SOCK_NONBLOCK, 0);
  if (fd_ < 0) throw std::runtime_error(std::string("socket(): ") + std::strerror(errno));
  const sockaddr_in local = LoopbackAddress(a, port);
  if (::bind(fd_, reinterpret_cast<const sockaddr*>(&local), sizeof(local)) != 0) {
    const std::string why = std::strerror(errno);
    ::close(fd_);
    throw std::runtime_error("bind(" + address + ":" + std::to_string(port) + "): " + why);
  }
  sockaddr_in bound{};
  socklen_t len = sizeof(bound);
  ::getsockname(fd_, reinterpret_cast<sockaddr*>(&bound), &len);
  port_ = ntohs(bound.sin_port);
}

Socket::~Socket() {
  if (fd_ >= 0) ::close(fd_);
}

bool Socket::SendTo(const std::uint8_t* data, std::size_t size, const sockaddr_in& to) {
  const ssize_t n =
      ::sendto(fd_, data, size, 0, reinterpret_cast<const sockaddr*>(&to), sizeof(to));
  return n == static_cast<ssize_t>(size);
}

long Socket::Receive(std::uint8_t* data, std::size_t capacity, std::chrono::nanoseconds timeout,
                     sockaddr_in* from) {
  if (timeout.count() > 0) {
    pollfd p{fd_, POLLIN, 0};
    // Round up to whole milliseconds so a sub-millisecond timeout still waits.
    const auto ms = std::chrono::ceil<std::chrono::milliseconds>(timeout).count();
    const int r = ::poll(&p, 1, static_cast<int>(ms));
    if (r < 0) return errno == EINTR ? kNothing : kError;
    if (r == 0) return kNothing;
  }
  sockaddr_in source{};
  socklen_t len = sizeof(source);
  // MSG_TRUNC: the real size of a datagram larger than the buffer (so it counts as oversized).
  const ssize_t n =
      ::recvfrom(fd_, data, capacity, MSG_TRUNC, reinterpret_cast<sockaddr*>(&source), &len);
  if (n < 0) return (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR) ? kNothing : kError;
  if (from != nullptr) *from = source;
  return static_cast<std::size_t>(n) > capacity ? static_cast<long>(capacity) + 1
                                                : static_cast<long>(n);
}

}  // namespace skate::hal::udp

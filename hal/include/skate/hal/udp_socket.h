#pragma once
// A small UDP socket on the loopback interface (127.0.0.0/8 only: the HAL's link never leaves
// the machine in this project). Non-blocking sends; receives with a bounded poll. No
// allocation after construction; the constructor throws std::runtime_error with errno's text.

#include <netinet/in.h>

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <string>

namespace skate::hal::udp {

// Parses a dotted IPv4 loopback address ("127.0.0.1"); false for anything else.
bool ParseLoopback(const std::string& text, in_addr* out);

class Socket {
 public:
  // Binds to address:port (port 0 = an ephemeral port).
  Socket(const std::string& address, int port);
  ~Socket();
  Socket(const Socket&) = delete;
  Socket& operator=(const Socket&) = delete;

  int port() const { return port_; }
  int fd() const { return fd_; }
  bool SendTo(const std::uint8_t* data, std::size_t size, const sockaddr_in& to);
  static constexpr long kNothing = -1;
  static constexpr long kError = -2;
  // Waits up to `timeout` (0: poll only) for a datagram; returns its size (0 for an empty one;
  // a datagram larger than `capacity` is truncated and returns capacity + 1 so the caller can
  // count it as oversized), kNothing when nothing came, kError on error. `from` may be null.
  long Receive(std::uint8_t* data, std::size_t capacity, std::chrono::nanoseconds timeout,
               sockaddr_in* from);

 private:
  int fd_{-1};
  int port_{0};
};

sockaddr_in LoopbackAddress(const in_addr& address, int port);

}  // namespace skate::hal::udp

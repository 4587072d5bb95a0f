#include "hw/pa10/transport.h"

#include <arpa/inet.h>
#include <linux/if_packet.h>
#include <net/if.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

#include "engine/error.h"

namespace photomodel {
namespace {

// Linux <linux/if_ether.h>: ETH_P_ARCNET = 0x001A, the protocol the arcnet raw mode gives the
// frames it receives. (The public driver listens with ETH_P_ALL, which also returns a socket's
// own outgoing frames; hw/README.md.)
constexpr uint16_t kEthPArcnet = 0x001A;

std::string Errno(const std::string& what) { return what + ": " + std::strerror(errno); }

}  // namespace

FdTransport::FdTransport(int fd, std::string description)
    : fd_(fd), description_(std::move(description)) {}

FdTransport::~FdTransport() {
  if (fd_ >= 0) ::close(fd_);
}

void FdTransport::Send(const ArcnetFrame& frame) {
  const ssize_t n = ::send(fd_, frame.data(), frame.size(), MSG_NOSIGNAL);
  if (n != static_cast<ssize_t>(frame.size()))
    throw std::runtime_error(Errno(description_ + ": send"));
}

bool FdTransport::Receive(ArcnetFrame* frame, int timeout_ms) {
  pollfd p{fd_, POLLIN, 0};
  int rc;
  do {
    rc = ::poll(&p, 1, timeout_ms);
  } while (rc < 0 && errno == EINTR);
  if (rc < 0) throw std::runtime_error(Errno(description_ + ": poll"));
  if (rc == 0) return false;
  uint8_t buffer[kArcnetPageBytes + 64];
  const ssize_t n = ::recv(fd_, buffer, sizeof(buffer), 0);
  if (n < 0) throw std::runtime_error(Errno(description_ + ": recv"));
  if (n == 0) throw std::runtime_error(description_ + ": peer closed");
  if (n > static_cast<ssize_t>(kArcnetPageBytes)) {
    throw ProtocolError(description_ + ": received " + std::to_string(n) +
                        " bytes, more than an ARCNET page (256)");
  }
  frame->assign(buffer, buffer + n);
  return true;
}

std::pair<std::unique_ptr<Transport>, std::unique_ptr<Transport>> MakeSocketPairTransports() {
  int fds[2];
  if (::socketpair(AF_UNIX, SOCK_SEQPACKET, 0, fds) != 0)
    throw std::runtime_error(Errno("socketpair"));
  return {std::make_unique<FdTransport>(fds[0], "socket pair (driver end)"),
          std::make_unique<FdTransport>(fds[1], "socket pair (controller end)")};
}

std::unique_ptr<Transport> OpenArcnetRawSocket(const std::string& interface_name) {
  const unsigned index = ::if_nametoindex(interface_name.c_str());
  if (index == 0)
    throw InputError("ARCNET interface \"" + interface_name + "\"", "no such network interface");
  const int fd = ::socket(AF_PACKET, SOCK_RAW, htons(kEthPArcnet));
  if (fd < 0) throw std::runtime_error(Errno("ARCNET raw socket (needs CAP_NET_RAW)"));
  sockaddr_ll address{};
  address.sll_family = AF_PACKET;
  address.sll_protocol = htons(kEthPArcnet);
  address.sll_ifindex = static_cast<int>(index);
  if (::bind(fd, reinterpret_cast<sockaddr*>(&address), sizeof(address)) != 0) {
    ::close(fd);
    throw std::runtime_error(Errno("bind to " + interface_name));
  }
  return std::make_unique<FdTransport>(fd, "ARCNET raw socket on " + interface_name);
}

}  // namespace photomodel

// How PA10 frames travel: a Linux raw packet socket on the lab's ARCNET interface, or one end of
// a socket pair whose other end a simulated controller serves (tests and --simulate). A frame is
// the ARCNET hardware header and the message (arcnet_packet.h), at most 256 bytes.
#pragma once

#include <memory>
#include <string>
#include <utility>

#include "hw/pa10/arcnet_packet.h"

namespace photomodel {

class Transport {
 public:
  virtual ~Transport() = default;
  virtual std::string Describe() const = 0;
  // Throws std::runtime_error if the frame cannot be sent.
  virtual void Send(const ArcnetFrame& frame) = 0;
  // Waits up to `timeout_ms` for one frame; false on timeout. Throws ProtocolError for a frame
  // longer than a page, std::runtime_error on a socket error or a closed peer.
  virtual bool Receive(ArcnetFrame* frame, int timeout_ms) = 0;
};

// A transport over a connected datagram file descriptor (owns and closes it).
class FdTransport : public Transport {
 public:
  FdTransport(int fd, std::string description);
  ~FdTransport() override;
  FdTransport(const FdTransport&) = delete;
  FdTransport& operator=(const FdTransport&) = delete;
  std::string Describe() const override { return description_; }
  void Send(const ArcnetFrame& frame) override;
  bool Receive(ArcnetFrame* frame, int timeout_ms) override;

 protected:
  int fd_ = -1;
  std::string description_;
};

// Two connected ends (AF_UNIX, SOCK_SEQPACKET: packet boundaries kept, like ARCNET frames).
std::pair<std::unique_ptr<Transport>, std::unique_ptr<Transport>> MakeSocketPairTransports();

// A raw AF_PACKET socket bound to an ARCNET interface (e.g. "arc0", Linux arcnet driver in raw
// mode; needs CAP_NET_RAW). Frames go out and come in whole, hardware header included. Untested
// here: no ARCNET hardware (hw/README.md).
std::unique_ptr<Transport> OpenArcnetRawSocket(const std::string& interface_name);

}  // namespace photomodel

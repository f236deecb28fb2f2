#pragma once
// RAII Unix-domain stream sockets carrying length-prefixed frames: a u32 little-endian payload
// length (at most kMaxFrameBytes) followed by the payload. Used by the world IPC.
#include <chrono>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>

#include "overwatch/nodes/world/wire.hpp"

namespace overwatch::nodes {

// Connect, bind, send or receive failed (path too long, no listener, peer gone, timeout).
class SocketError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Big enough for a 1920x1080 RGB frame plus its header.
inline constexpr std::uint32_t kMaxFrameBytes = 8u << 20;

// Owns one connected socket descriptor; closes it on destruction. Move-only.
class UnixSocket {
 public:
  // Throws SocketError when nobody listens at path or path exceeds sockaddr_un's limit.
  static UnixSocket Connect(const std::string& path);
  explicit UnixSocket(int fd) : fd_(fd) {}
  ~UnixSocket();
  UnixSocket(UnixSocket&& other) noexcept;
  UnixSocket& operator=(UnixSocket&& other) noexcept;
  UnixSocket(const UnixSocket&) = delete;
  UnixSocket& operator=(const UnixSocket&) = delete;

  int fd() const { return fd_; }
  // Writes one whole frame (blocking). Throws SocketError when the peer is gone.
  void SendFrame(const wire::Bytes& payload);
  // Reads one whole frame, waiting at most `timeout` for each chunk. Returns nullopt when the
  // peer closed the connection cleanly between frames. Throws SocketError on a timeout, an
  // oversized length or a connection lost mid-frame.
  std::optional<wire::Bytes> ReceiveFrame(std::chrono::milliseconds timeout);
  // The same into `buffer`, which only grows (a caller that reuses it allocates and clears no
  // memory per frame): returns the payload's length (its first bytes in buffer), nullopt on a
  // clean close between frames.
  std::optional<std::size_t> ReceiveFrameInto(wire::Bytes& buffer,
                                              std::chrono::milliseconds timeout);

 private:
  // false: clean end of stream before the first byte.
  bool ReadExact(std::uint8_t* out, std::size_t size, std::chrono::milliseconds timeout,
                 bool eof_ok);
  int fd_ = -1;
};

// A listening socket bound at a filesystem path. The constructor removes a stale socket file
// left at that path; the destructor removes the file it created.
class UnixListener {
 public:
  // Throws SocketError when the path is too long, is not a socket, or cannot be bound.
  explicit UnixListener(std::string path);
  ~UnixListener();
  UnixListener(const UnixListener&) = delete;
  UnixListener& operator=(const UnixListener&) = delete;

  int fd() const { return fd_; }
  const std::string& path() const { return path_; }
  // Non-blocking: the next pending connection, or nullopt when none is waiting.
  std::optional<UnixSocket> Accept();

 private:
  std::string path_;
  int fd_ = -1;
};

}  // namespace overwatch::nodes

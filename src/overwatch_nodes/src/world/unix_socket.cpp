#include "overwatch/nodes/world/unix_socket.hpp"

#include <fcntl.h>
#include <poll.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/uio.h>
#include <sys/un.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <utility>

namespace overwatch::nodes {
namespace {

std::string Errno(const std::string& what) { return what + ": " + std::strerror(errno); }

sockaddr_un AddressOf(const std::string& path) {
  sockaddr_un addr{};
  addr.sun_family = AF_UNIX;
  if (path.empty() || path.size() >= sizeof addr.sun_path) {
    throw SocketError("socket path '" + path + "' must have 1 to " +
                      std::to_string(sizeof addr.sun_path - 1) + " characters");
  }
  std::memcpy(addr.sun_path, path.c_str(), path.size() + 1);
  return addr;
}

int NewSocket() {
  const int fd = ::socket(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (fd < 0) throw SocketError(Errno("socket"));
  return fd;
}

// Waits until fd is readable; false on timeout.
bool WaitReadable(int fd, std::chrono::milliseconds timeout) {
  pollfd p{fd, POLLIN, 0};
  for (;;) {
    const int n = ::poll(&p, 1, static_cast<int>(timeout.count()));
    if (n >= 0) return n > 0;
    if (errno != EINTR) throw SocketError(Errno("poll"));
  }
}

}  // namespace

UnixSocket UnixSocket::Connect(const std::string& path) {
  const sockaddr_un addr = AddressOf(path);
  UnixSocket socket(NewSocket());
  if (::connect(socket.fd_, reinterpret_cast<const sockaddr*>(&addr), sizeof addr) != 0) {
    throw SocketError(Errno("connect to world socket '" + path + "'"));
  }
  return socket;
}

UnixSocket::~UnixSocket() {
  if (fd_ >= 0) ::close(fd_);
}

UnixSocket::UnixSocket(UnixSocket&& other) noexcept : fd_(std::exchange(other.fd_, -1)) {}

UnixSocket& UnixSocket::operator=(UnixSocket&& other) noexcept {
  if (this != &other) {
    if (fd_ >= 0) ::close(fd_);
    fd_ = std::exchange(other.fd_, -1);
  }
  return *this;
}

void UnixSocket::SendFrame(const wire::Bytes& payload) {
  if (payload.size() > kMaxFrameBytes) {
    throw SocketError("frame of " + std::to_string(payload.size()) + " bytes exceeds the limit");
  }
  // The length and the payload in one sendmsg, from where they are: no copy of the payload.
  const auto length = static_cast<std::uint32_t>(payload.size());
  const std::size_t total = sizeof length + payload.size();
  std::size_t sent = 0;
  while (sent < total) {
    iovec parts[2];
    int count = 0;
    if (sent < sizeof length) {
      parts[count++] = {reinterpret_cast<std::uint8_t*>(const_cast<std::uint32_t*>(&length)) + sent,
                        sizeof length - sent};
    }
    const std::size_t body = sent < sizeof length ? 0 : sent - sizeof length;
    if (body < payload.size()) {
      parts[count++] = {const_cast<std::uint8_t*>(payload.data()) + body, payload.size() - body};
    }
    msghdr message{};
    message.msg_iov = parts;
    message.msg_iovlen = static_cast<std::size_t>(count);
    const ssize_t n = ::sendmsg(fd_, &message, MSG_NOSIGNAL);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw SocketError(Errno("send"));
    sent += static_cast<std::size_t>(n);
  }
}

bool UnixSocket::ReadExact(std::uint8_t* out, std::size_t size, std::chrono::milliseconds timeout,
                           bool eof_ok) {
  std::size_t got = 0;
  while (got < size) {
    if (!WaitReadable(fd_, timeout)) throw SocketError("receive timed out");
    const ssize_t n = ::recv(fd_, out + got, size - got, 0);
    if (n < 0 && (errno == EINTR || errno == EAGAIN)) continue;
    if (n < 0) throw SocketError(Errno("recv"));
    if (n == 0) {
      if (eof_ok && got == 0) return false;
      throw SocketError("connection closed mid-frame");
    }
    got += static_cast<std::size_t>(n);
  }
  return true;
}

std::optional<std::size_t> UnixSocket::ReceiveFrameInto(wire::Bytes& buffer,
                                                        std::chrono::milliseconds timeout) {
  std::uint32_t length = 0;
  if (!ReadExact(reinterpret_cast<std::uint8_t*>(&length), sizeof length, timeout, true)) {
    return std::nullopt;
  }
  if (length > kMaxFrameBytes) {
    throw SocketError("frame length " + std::to_string(length) + " exceeds the limit");
  }
  if (buffer.size() < length) buffer.resize(length);
  ReadExact(buffer.data(), length, timeout, false);
  return length;
}

std::optional<wire::Bytes> UnixSocket::ReceiveFrame(std::chrono::milliseconds timeout) {
  wire::Bytes payload;
  const std::optional<std::size_t> length = ReceiveFrameInto(payload, timeout);
  if (!length) return std::nullopt;
  payload.resize(*length);
  return payload;
}

UnixListener::UnixListener(std::string path) : path_(std::move(path)) {
  const sockaddr_un addr = AddressOf(path_);
  struct stat st {};
  if (::lstat(path_.c_str(), &st) == 0) {
    if (!S_ISSOCK(st.st_mode)) throw SocketError("'" + path_ + "' exists and is not a socket");
    ::unlink(path_.c_str());
  }
  fd_ = ::socket(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC | SOCK_NONBLOCK, 0);
  if (fd_ < 0) throw SocketError(Errno("socket"));
  if (::bind(fd_, reinterpret_cast<const sockaddr*>(&addr), sizeof addr) != 0 ||
      ::listen(fd_, 4) != 0) {
    const std::string reason = Errno("bind/listen on '" + path_ + "'");
    ::close(fd_);
    throw SocketError(reason);
  }
}

UnixListener::~UnixListener() {
  ::close(fd_);
  ::unlink(path_.c_str());
}

std::optional<UnixSocket> UnixListener::Accept() {
  const int fd = ::accept4(fd_, nullptr, nullptr, SOCK_CLOEXEC);
  if (fd >= 0) return UnixSocket(fd);
  if (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR) return std::nullopt;
  throw SocketError(Errno("accept on '" + path_ + "'"));
}

}  // namespace overwatch::nodes

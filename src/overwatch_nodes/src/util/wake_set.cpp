#include "overwatch/nodes/util/wake_set.hpp"

#include <poll.h>
#include <sys/eventfd.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>

namespace overwatch::nodes {

WakeSet::WakeSet() : event_fd_(::eventfd(0, EFD_CLOEXEC | EFD_NONBLOCK)) {
  if (event_fd_ < 0) throw std::runtime_error(std::string("eventfd: ") + std::strerror(errno));
}

WakeSet::~WakeSet() { ::close(event_fd_); }

void WakeSet::Notify() {
  const std::uint64_t one = 1;
  // EAGAIN only when the counter is saturated: the waiter is woken anyway.
  [[maybe_unused]] const ssize_t n = ::write(event_fd_, &one, sizeof one);
}

bool WakeSet::Wait(std::chrono::nanoseconds timeout, int fd) {
  pollfd fds[2] = {{event_fd_, POLLIN, 0}, {fd, POLLIN, 0}};
  const nfds_t count = fd >= 0 ? 2 : 1;
  const std::int64_t ns = std::max<std::int64_t>(0, timeout.count());
  // Rounded up to whole milliseconds: poll() never returns before the deadline it was given.
  const int ms = static_cast<int>(std::min<std::int64_t>((ns + 999999) / 1000000, 1 << 30));
  const int n = ::poll(fds, count, ms);
  if (n < 0 && errno != EINTR) throw std::runtime_error(std::string("poll: ") + std::strerror(errno));
  if (n <= 0) return false;
  if (fds[0].revents & POLLIN) {
    std::uint64_t seen = 0;
    [[maybe_unused]] const ssize_t r = ::read(event_fd_, &seen, sizeof seen);
  }
  return count == 2 && (fds[1].revents & POLLIN) != 0;
}

}  // namespace overwatch::nodes

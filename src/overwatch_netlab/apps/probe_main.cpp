// overwatch_netlab_probe: numbered, timestamped UDP packets across a lab link, to measure the
// delay, loss, order and rate that the link applies (docs/network.md, "Measurements").
//
//   overwatch_netlab_probe sink --port P --count N [--timeout-s T] [--idle-ms I]
//   overwatch_netlab_probe source --to ADDR:PORT --count N [--interval-us I] [--size B]
//
// The source stamps each packet with CLOCK_MONOTONIC just before sending it, the sink when
// recv() returns it: every network namespace of a host shares that clock, so the sink measures
// one-way delay up to the receiving socket. (Not the kernel's SO_TIMESTAMPNS: it is taken when
// the frame reaches the interface, before the INPUT hook where a down link's delay is applied.)
// Both run at real-time priority when allowed, so that a busy host adds little to the figures. The sink prints "ready" once bound, then one JSON
// line (ProbeSummary) when N distinct packets arrived, or nothing arrived for --idle-ms after
// the first one, or --timeout-s passed. Exit codes: 0 done (sink: at least one packet), 1 network
// error or nothing received, 2 bad arguments.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sched.h>
#include <sys/socket.h>
#include <time.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "overwatch/netlab/probe_stats.hpp"
#include "overwatch/log/log.hpp"

namespace {

constexpr std::uint32_t kMagic = 0x4f57504bu;  // "OWPK"

struct Header {
  std::uint32_t magic;
  std::uint32_t seq;
  std::int64_t send_ns;
};

struct Args {
  std::string role;
  int port = 0;
  std::string to;
  int count = 100;
  double timeout_s = 30;
  int idle_ms = 2000;
  int interval_us = 1000;
  int size = 64;
};

std::int64_t NowNs() {
  timespec t{};
  clock_gettime(CLOCK_MONOTONIC, &t);
  return static_cast<std::int64_t>(t.tv_sec) * 1000000000 + t.tv_nsec;
}

// SCHED_FIFO when allowed (root); the probes only sleep between packets.
void RealTime() {
  sched_param rt{};
  rt.sched_priority = 5;
  sched_setscheduler(0, SCHED_FIFO, &rt);
}

int Fail(const std::string& what) {
  std::cerr << "overwatch_netlab_probe: " << what << ": " << std::strerror(errno) << std::endl;
  return 1;
}

int Sink(const Args& a) {
  const int fd = socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  const int rcvbuf = 4 << 20;
  setsockopt(fd, SOL_SOCKET, SO_RCVBUF, &rcvbuf, sizeof rcvbuf);

  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_port = htons(static_cast<std::uint16_t>(a.port));
  addr.sin_addr.s_addr = htonl(INADDR_ANY);
  if (bind(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr) < 0) return Fail("bind");
  std::cout << "ready" << std::endl;
  overwatch::netlab::ProbeStats stats;
  const std::int64_t deadline = NowNs() + static_cast<std::int64_t>(a.timeout_s * 1e9);
  std::int64_t last = -1;
  std::vector<char> buffer(65536);
  while (stats.received() < a.count) {
    const std::int64_t now = NowNs();
    std::int64_t until = deadline;
    if (last >= 0) until = std::min(until, last + std::int64_t{a.idle_ms} * 1000000);
    if (now >= until) break;
    pollfd p{fd, POLLIN, 0};
    if (poll(&p, 1, static_cast<int>((until - now) / 1000000) + 1) <= 0) continue;
    const ssize_t n = recv(fd, buffer.data(), buffer.size(), 0);
    const std::int64_t arrival = NowNs();
    Header h{};
    if (n < static_cast<ssize_t>(sizeof h)) continue;
    std::memcpy(&h, buffer.data(), sizeof h);
    if (h.magic != kMagic || h.seq >= static_cast<std::uint32_t>(a.count)) continue;
    stats.Add(h.seq, arrival - h.send_ns, static_cast<std::size_t>(n), arrival);
    last = arrival;
  }
  close(fd);
  std::cout << stats.Summarize(a.count).ToJson().dump() << std::endl;
  return stats.received() > 0 ? 0 : 1;
}

int Source(const Args& a) {
  const auto colon = a.to.rfind(':');
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  int port = 0;
  try {
    port = colon == std::string::npos ? -1 : std::stoi(a.to.substr(colon + 1));
  } catch (const std::exception&) {
    port = -1;
  }
  if (port <= 0 || port > 65535 || inet_pton(AF_INET, a.to.substr(0, colon).c_str(), &addr.sin_addr) != 1) {
    std::cerr << "overwatch_netlab_probe: --to '" << a.to << "': expected IPV4:PORT" << std::endl;
    return 2;
  }
  addr.sin_port = htons(static_cast<std::uint16_t>(port));
  const int fd = socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  std::vector<char> packet(static_cast<std::size_t>(a.size), 0);
  timespec next{};
  clock_gettime(CLOCK_MONOTONIC, &next);
  int errors = 0;
  for (int i = 0; i < a.count; ++i) {
    const Header h{kMagic, static_cast<std::uint32_t>(i), NowNs()};
    std::memcpy(packet.data(), &h, sizeof h);
    if (sendto(fd, packet.data(), packet.size(), 0, reinterpret_cast<sockaddr*>(&addr), sizeof addr) < 0) {
      if (errno == ENETUNREACH || errno == EHOSTUNREACH) return Fail("send to " + a.to);
      ++errors;
    }
    next.tv_nsec += a.interval_us * 1000L;
    while (next.tv_nsec >= 1000000000L) {
      next.tv_nsec -= 1000000000L;
      ++next.tv_sec;
    }
    clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &next, nullptr);  // pacing the packets
  }
  close(fd);
  std::cout << "sent " << a.count << " errors " << errors << std::endl;
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  Args a;
  CLI::App app{"overwatch_netlab_probe: UDP probes across a lab link"};
  app.require_subcommand(1);
  CLI::App* sink = app.add_subcommand("sink", "receive and summarise");
  sink->add_option("--port", a.port, "UDP port")->required()->check(CLI::Range(1, 65535));
  sink->add_option("--count", a.count, "packets expected")->check(CLI::Range(1, 10000000));
  sink->add_option("--timeout-s", a.timeout_s, "give up after")->check(CLI::Range(0.1, 3600.0));
  sink->add_option("--idle-ms", a.idle_ms, "end after this long without a packet")
      ->check(CLI::Range(1, 3600000));
  CLI::App* source = app.add_subcommand("source", "send");
  source->add_option("--to", a.to, "IPV4:PORT")->required();
  source->add_option("--count", a.count, "packets")->check(CLI::Range(1, 10000000));
  source->add_option("--interval-us", a.interval_us, "between packets")->check(CLI::Range(0, 10000000));
  source->add_option("--size", a.size, "UDP payload bytes")->check(CLI::Range(16, 65000));
  std::string log_level;
  overwatch::log::AddLogLevelOption(app, log_level);
  if (const auto code = overwatch::log::ParseAndInit(app, argc, argv, "overwatch_netlab_probe", log_level)) {
    return *code;
  }
  RealTime();
  return sink->parsed() ? Sink(a) : Source(a);
}

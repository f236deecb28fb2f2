// overwatch_netlab_delayer: holds every packet of one netfilter queue for a delay (plus seeded
// jitter) and then lets it go: one link direction of the network lab (docs/network.md).
//
//   overwatch_netlab_delayer --queue N --delay-us D [--jitter-us J] [--order keep|reorder]
//                            [--seed S] [--maxlen L]
//
// Run inside the namespace whose iptables rules send packets to queue N (deploy/lib_netns.sh).
// Prints "overwatch_netlab_delayer: ready ..." once the queue is bound, and on SIGTERM/SIGINT
// one line of counters before it exits 0. Exit codes: 0 stopped by a signal, 1 queue error
// (not root, queue taken), 2 bad arguments.
#include <poll.h>
#include <sched.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/signalfd.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <iostream>
#include <stdexcept>
#include <string>

#include <CLI/CLI.hpp>

#include "nfqueue.hpp"
#include "overwatch/netlab/release_schedule.hpp"
#include "overwatch/log/log.hpp"

namespace {

namespace nl = overwatch::netlab;

struct Args {
  int queue = 0;
  std::int64_t delay_us = 0;
  std::int64_t jitter_us = 0;
  std::string order = "keep";
  std::uint64_t seed = 1;
  std::uint32_t maxlen = 10000;
};

std::int64_t NowNs() {
  timespec t{};
  clock_gettime(CLOCK_MONOTONIC, &t);
  return static_cast<std::int64_t>(t.tv_sec) * 1000000000 + t.tv_nsec;
}

struct Totals {
  std::int64_t delayed = 0;
  std::size_t max_held = 0;
};

int Run(const Args& a) {
  sigset_t stop;
  sigemptyset(&stop);
  sigaddset(&stop, SIGTERM);
  sigaddset(&stop, SIGINT);
  sigprocmask(SIG_BLOCK, &stop, nullptr);
  const int signal_fd = signalfd(-1, &stop, SFD_CLOEXEC);
  prctl(PR_SET_TIMERSLACK, 1UL);  // wake-ups within microseconds of the release time
  // Real-time priority when allowed (root): a busy host must not delay the releases. The loop
  // only sleeps in ppoll between releases, so it cannot starve anything.
  sched_param rt{};
  rt.sched_priority = 10;
  const bool realtime = sched_setscheduler(0, SCHED_FIFO, &rt) == 0;

  nl::ReleaseSchedule schedule(a.delay_us * 1000, a.jitter_us * 1000,
                               a.order == "keep" ? nl::Order::kKeep : nl::Order::kReorder, a.seed);
  nl::HeldPackets held;
  Totals totals;
  nl::NfQueue* queue_ptr = nullptr;
  nl::NfQueue queue(static_cast<std::uint16_t>(a.queue), a.maxlen, [&](std::uint32_t id) {
    const std::int64_t now = NowNs();
    const std::int64_t release = schedule.Next(now);
    ++totals.delayed;
    if (release <= now) {
      queue_ptr->Accept(id);
      return;
    }
    held.Hold(id, release);
    totals.max_held = std::max(totals.max_held, held.size());
  });
  queue_ptr = &queue;
  std::cout << "overwatch_netlab_delayer: ready queue " << a.queue << " delay_us " << a.delay_us
            << " jitter_us " << a.jitter_us << " order " << a.order << " seed " << a.seed
            << (realtime ? " sched fifo" : " sched other") << std::endl;

  for (;;) {
    for (const std::uint32_t id : held.TakeDue(NowNs())) queue.Accept(id);
    timespec timeout{};
    timespec* wait = nullptr;  // nothing held: wait for a packet or a signal
    if (!held.empty()) {
      const std::int64_t left = std::max<std::int64_t>(0, held.next_release_ns() - NowNs());
      timeout.tv_sec = left / 1000000000;
      timeout.tv_nsec = left % 1000000000;
      wait = &timeout;
    }
    pollfd fds[2] = {{queue.fd(), POLLIN, 0}, {signal_fd, POLLIN, 0}};
    if (ppoll(fds, 2, wait, nullptr) < 0 && errno != EINTR) throw nl::NfQueueError("ppoll");
    if (fds[1].revents & POLLIN) break;
    if (fds[0].revents & POLLIN) queue.Drain();
  }
  const nl::QueueKernelCounters k = queue.KernelCounters();
  std::cout << "overwatch_netlab_delayer: stopped queue " << a.queue << " delayed="
            << totals.delayed << " max_held=" << totals.max_held << " held_at_exit="
            << held.size() << " queue_dropped=" << k.queue_dropped << " user_dropped="
            << k.user_dropped << std::endl;
  close(signal_fd);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  Args a;
  CLI::App app{"overwatch_netlab_delayer: delays the packets of one netfilter queue"};
  app.add_option("--queue", a.queue, "netfilter queue number")->required()->check(CLI::Range(0, 65535));
  app.add_option("--delay-us", a.delay_us, "mean delay, wall microseconds")
      ->required()->check(CLI::Range(std::int64_t{0}, std::int64_t{3600} * 1000000));
  app.add_option("--jitter-us", a.jitter_us, "delays uniform in [delay - jitter, delay + jitter]")
      ->check(CLI::Range(std::int64_t{0}, std::int64_t{3600} * 1000000));
  app.add_option("--order", a.order, "keep: never overtake; reorder: may overtake")
      ->check(CLI::IsMember({"keep", "reorder"}));
  app.add_option("--seed", a.seed, "seed of the jitter draws");
  app.add_option("--maxlen", a.maxlen, "packets the kernel queue holds")->check(CLI::Range(1u, 1000000u));
  std::string log_level;
  overwatch::log::AddLogLevelOption(app, log_level);
  if (const auto code = overwatch::log::ParseAndInit(app, argc, argv, "overwatch_netlab_delayer",
                                                     log_level)) {
    return *code;
  }
  if (a.jitter_us > a.delay_us) {
    std::cerr << "overwatch_netlab_delayer: --jitter-us: " << a.jitter_us << " exceeds --delay-us "
              << a.delay_us << std::endl;
    return 2;
  }
  try {
    return Run(a);
  } catch (const overwatch::netlab::NfQueueError& e) {
    std::cerr << "overwatch_netlab_delayer: " << e.what() << std::endl;
    return 1;
  }
}

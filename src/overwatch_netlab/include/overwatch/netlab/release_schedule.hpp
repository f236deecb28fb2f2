#pragma once
// When the delayer lets each held packet go (docs/network.md, "Delay and jitter"). Pure: times
// are nanoseconds on any monotonic clock, passed in.
#include <cstdint>
#include <functional>
#include <limits>
#include <queue>
#include <random>
#include <tuple>
#include <vector>

#include "overwatch/netlab/link_params.hpp"

namespace overwatch::netlab {

// Each packet's delay is drawn uniform in [delay - jitter, delay + jitter] (jitter <= delay, so
// never negative). The n-th draw depends only on the seed: the same in every run.
// Order::kKeep: a packet is never released before the one that arrived ahead of it (its release
// is max(arrival + draw, previous release)): a FIFO link, as a radio's queue is; under jitter
// this adds delay when packets come closer together than the jitter span.
// Order::kReorder: release = arrival + draw; later packets may overtake earlier ones.
class ReleaseSchedule {
 public:
  ReleaseSchedule(std::int64_t delay_ns, std::int64_t jitter_ns, Order order, std::uint64_t seed);

  // The release time of a packet that arrives at arrival_ns (arrivals in nondecreasing order).
  std::int64_t Next(std::int64_t arrival_ns);

 private:
  std::int64_t Draw();

  std::int64_t delay_ns_;
  std::int64_t jitter_ns_;
  Order order_;
  std::mt19937_64 rng_;
  std::int64_t last_release_ns_ = std::numeric_limits<std::int64_t>::min();
};

// Packets held for release (by the kernel queue's packet id), earliest release first, ties in
// the order they were held.
class HeldPackets {
 public:
  void Hold(std::uint32_t id, std::int64_t release_ns);
  bool empty() const { return heap_.empty(); }
  std::size_t size() const { return heap_.size(); }
  // Precondition: !empty().
  std::int64_t next_release_ns() const { return std::get<0>(heap_.top()); }
  // Removes and returns the ids whose release time is <= now_ns, in release order.
  std::vector<std::uint32_t> TakeDue(std::int64_t now_ns);

 private:
  using Entry = std::tuple<std::int64_t, std::uint64_t, std::uint32_t>;  // release, seq, id
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> heap_;
  std::uint64_t seq_ = 0;
};

}  // namespace overwatch::netlab

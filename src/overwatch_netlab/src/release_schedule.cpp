#include "overwatch/netlab/release_schedule.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace overwatch::netlab {

ReleaseSchedule::ReleaseSchedule(std::int64_t delay_ns, std::int64_t jitter_ns, Order order,
                                 std::uint64_t seed)
    : delay_ns_(delay_ns), jitter_ns_(jitter_ns), order_(order), rng_(seed) {
  assert(delay_ns >= 0 && jitter_ns >= 0 && jitter_ns <= delay_ns);
}

std::int64_t ReleaseSchedule::Draw() {
  if (jitter_ns_ == 0) return delay_ns_;
  // 53 random bits -> u in [0, 1); by hand, not std::uniform_real_distribution, whose output is
  // not specified across standard libraries.
  const double u = static_cast<double>(rng_() >> 11) * 0x1p-53;
  return delay_ns_ + std::llround((2.0 * u - 1.0) * static_cast<double>(jitter_ns_));
}

std::int64_t ReleaseSchedule::Next(std::int64_t arrival_ns) {
  std::int64_t release = arrival_ns + Draw();
  if (order_ == Order::kKeep) release = std::max(release, last_release_ns_);
  last_release_ns_ = release;
  return release;
}

void HeldPackets::Hold(std::uint32_t id, std::int64_t release_ns) {
  heap_.emplace(release_ns, seq_++, id);
}

std::vector<std::uint32_t> HeldPackets::TakeDue(std::int64_t now_ns) {
  std::vector<std::uint32_t> due;
  while (!heap_.empty() && std::get<0>(heap_.top()) <= now_ns) {
    due.push_back(std::get<2>(heap_.top()));
    heap_.pop();
  }
  return due;
}

}  // namespace overwatch::netlab

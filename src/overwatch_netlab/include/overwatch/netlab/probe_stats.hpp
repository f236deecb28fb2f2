#pragma once
// What a UDP probe sink saw (overwatch_netlab_probe sink): one-way delay, loss, order and
// throughput of numbered probe packets. Pure; times in nanoseconds of one monotonic clock shared
// by sender and receiver (CLOCK_MONOTONIC is one clock for every network namespace of a host).
#include <cstddef>
#include <cstdint>
#include <set>
#include <vector>

#include <nlohmann/json.hpp>

namespace overwatch::netlab {

// Bytes a probe packet occupies on the veth beyond its UDP payload (Ethernet 14, IPv4 20, UDP 8):
// what tc's rate shaping counts.
inline constexpr std::size_t kWireOverheadBytes = 42;

struct ProbeSummary {
  int expected = 0;
  int received = 0;     // distinct sequence numbers
  int duplicates = 0;
  int reordered = 0;    // arrived after a higher sequence number
  double loss = 0;      // 1 - received / expected
  double delay_min_ms = 0, delay_p05_ms = 0, delay_median_ms = 0, delay_mean_ms = 0,
         delay_p95_ms = 0, delay_max_ms = 0;
  double throughput_kbit = 0;  // wire bytes after the first packet / (last - first arrival)

  nlohmann::json ToJson() const;
};

class ProbeStats {
 public:
  // One packet: its sequence number (< expected), one-way delay, UDP payload size, arrival.
  void Add(std::uint32_t seq, std::int64_t delay_ns, std::size_t payload_bytes,
           std::int64_t arrival_ns);
  ProbeSummary Summarize(int expected) const;
  int received() const { return static_cast<int>(seen_.size()); }

 private:
  std::set<std::uint32_t> seen_;
  std::vector<std::int64_t> delays_ns_;  // of first arrivals
  int duplicates_ = 0;
  int reordered_ = 0;
  std::int64_t max_seq_ = -1;
  std::int64_t first_arrival_ns_ = -1, last_arrival_ns_ = -1;
  std::size_t bytes_after_first_ = 0;
};

// The q-quantile (0..1) of values by linear interpolation between order statistics; 0 if empty.
double Quantile(std::vector<double> values, double q);

}  // namespace overwatch::netlab

#include "overwatch/netlab/probe_stats.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace overwatch::netlab {

double Quantile(std::vector<double> values, double q) {
  if (values.empty()) return 0;
  std::sort(values.begin(), values.end());
  const double pos = q * static_cast<double>(values.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(pos));
  const std::size_t hi = std::min(lo + 1, values.size() - 1);
  return values[lo] + (pos - static_cast<double>(lo)) * (values[hi] - values[lo]);
}

void ProbeStats::Add(std::uint32_t seq, std::int64_t delay_ns, std::size_t payload_bytes,
                     std::int64_t arrival_ns) {
  if (first_arrival_ns_ < 0) {
    first_arrival_ns_ = arrival_ns;
  } else {
    bytes_after_first_ += payload_bytes + kWireOverheadBytes;
  }
  last_arrival_ns_ = arrival_ns;
  if (!seen_.insert(seq).second) {
    ++duplicates_;
    return;
  }
  if (static_cast<std::int64_t>(seq) < max_seq_) ++reordered_;
  max_seq_ = std::max<std::int64_t>(max_seq_, seq);
  delays_ns_.push_back(delay_ns);
}

ProbeSummary ProbeStats::Summarize(int expected) const {
  ProbeSummary s;
  s.expected = expected;
  s.received = static_cast<int>(seen_.size());
  s.duplicates = duplicates_;
  s.reordered = reordered_;
  s.loss = expected > 0 ? 1.0 - static_cast<double>(s.received) / expected : 0;
  std::vector<double> ms;
  ms.reserve(delays_ns_.size());
  for (const std::int64_t d : delays_ns_) ms.push_back(static_cast<double>(d) / 1e6);
  if (!ms.empty()) {
    s.delay_min_ms = *std::min_element(ms.begin(), ms.end());
    s.delay_max_ms = *std::max_element(ms.begin(), ms.end());
    s.delay_mean_ms = std::accumulate(ms.begin(), ms.end(), 0.0) / static_cast<double>(ms.size());
    s.delay_p05_ms = Quantile(ms, 0.05);
    s.delay_median_ms = Quantile(ms, 0.5);
    s.delay_p95_ms = Quantile(ms, 0.95);
  }
  const std::int64_t span = last_arrival_ns_ - first_arrival_ns_;
  if (span > 0) s.throughput_kbit = static_cast<double>(bytes_after_first_) * 8.0 / (span / 1e9) / 1000.0;
  return s;
}

nlohmann::json ProbeSummary::ToJson() const {
  return {{"expected", expected}, {"received", received}, {"duplicates", duplicates},
          {"reordered", reordered}, {"loss", loss},
          {"delay_ms", {{"min", delay_min_ms}, {"p05", delay_p05_ms}, {"median", delay_median_ms},
                        {"mean", delay_mean_ms}, {"p95", delay_p95_ms}, {"max", delay_max_ms}}},
          {"throughput_kbit", throughput_kbit}};
}

}  // namespace overwatch::netlab

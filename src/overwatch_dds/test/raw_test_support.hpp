#pragma once
// Shared by the raw-entity and discovery tests: their domain ids (210-214, given to this work;
// the bench's 200-219 block overlaps, but the bench is not run with the tests) and exchanges that
// wait on conditions with deadlines.
#include <chrono>
#include <vector>

#include "overwatch/dds/raw.hpp"
#include "overwatch/dds/reader.hpp"
#include "overwatch/dds/writer.hpp"
#include "test_support.hpp"

namespace overwatch::dds::test {

enum RawTestDomain : int {
  kRawFastToCycloneAndBack = 210,
  kRawCycloneToFastAndBack = 211,
  kDiscoveryBase = 212,  // + vendor index (0 Fast DDS, 1 Cyclone)
  kDiscoveryIncompatible = 214,
};

using Clock = std::chrono::steady_clock;

// Writes `sample` with the typed writer every 200 ms until the raw reader has a sample; returns
// the first one received (empty data when the deadline passed).
template <class T>
RawSample WriteUntilRawReceived(Writer<T>& writer, RawReader& reader, const T& sample) {
  const auto deadline = Clock::now() + kDataTimeout;
  while (Clock::now() < deadline) {
    writer.Write(sample);
    if (reader.WaitForData(milliseconds(200))) {
      auto got = reader.Take();
      if (!got.empty()) return got.front();
    }
  }
  return {};
}

// Writes `bytes` with the raw writer every 200 ms until the typed reader has a sample.
template <class T>
std::vector<T> RawWriteUntilReceived(RawWriter& writer, Reader<T>& reader,
                                     const std::vector<std::uint8_t>& bytes) {
  const auto deadline = Clock::now() + kDataTimeout;
  while (Clock::now() < deadline) {
    writer.Write(bytes);
    if (reader.WaitForData(milliseconds(200))) {
      auto got = reader.Take();
      if (!got.empty()) return got;
    }
  }
  return {};
}

}  // namespace overwatch::dds::test

#pragma once
// Shared by the overwatch_dds integration tests: participants on the shipped loopback configs,
// the domain-id plan, seeded samples of every topic type, and exchanges that wait on
// conditions with deadlines (never bare sleeps).
//
// Domain ids: the tests own the block 100-199 (docs/dds.md).
//   100-151  type matrix: 100 + 4 * type index + vendor pair (TypeMatrix)
//   160-199  one per named test (TestDomain below)
// Each gtest TEST runs in its own process under ctest and may run in parallel with others.
#include <chrono>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "overwatch/dds/detail/topic_types.hpp"
#include "overwatch/dds/participant.hpp"
#include "overwatch/dds/reader.hpp"
#include "overwatch/dds/writer.hpp"
#include "overwatch/msgs/all.hpp"

namespace overwatch::dds::test {

inline constexpr int kMatrixDomainBase = 100;

enum TestDomain : int {
  kImageBestEffortFastToCyclone = 160,
  kImageBestEffortCycloneToFast = 161,
  kImageReliableFastToCyclone = 162,
  kImageReliableCycloneToFast = 163,
  kQosMismatchFastFast = 164,
  kQosMismatchCycloneCyclone = 165,
  kQosMismatchFastToCyclone = 166,
  kQosMismatchCycloneToFast = 167,
  kLateJoinerFast = 168,
  kLateJoinerCyclone = 169,
  kLateJoinerFastToCyclone = 170,
  kLateJoinerCycloneToFast = 171,
  kDeadlineFast = 172,
  kDeadlineCyclone = 173,
  kDeadlineCross = 174,
  kLivelinessFast = 175,
  kLivelinessCyclone = 176,
  kPeerFastToCyclone = 178,
  kPeerCycloneToFast = 179,
  kPeerNoLeaks = 180,
  kBadConfig = 181,
  kSameProcessTwoParticipants = 183,
  // Entity tests: base + vendor index (0 Fast DDS, 1 Cyclone).
  kEntityInvalidSample = 186,
  kEntityTypeClash = 188,
  kEntityInvalidQos = 190,
};

using std::chrono::milliseconds;
using std::chrono::seconds;

// Discovery on a loaded 2-core machine can take a few seconds.
inline constexpr Duration kMatchTimeout = seconds(10);
inline constexpr Duration kDataTimeout = seconds(10);

std::string ConfigFile(Vendor vendor);  // the shipped loopback file in the source tree
ParticipantOptions Options(Vendor vendor, int domain_id, const std::string& name);

// Seeded, non-trivial samples (every field set) of each topic type.
template <class T>
T MakeSample(std::mt19937& rng);

#define OVERWATCH_DDS_TEST_DECLARE_SAMPLE(T) \
  template <>                                \
  T MakeSample<T>(std::mt19937 & rng);
OVERWATCH_DDS_FOR_EACH_TOPIC_TYPE(OVERWATCH_DDS_TEST_DECLARE_SAMPLE)
#undef OVERWATCH_DDS_TEST_DECLARE_SAMPLE

// An rgb8 image of the given size with seeded content.
msgs::Image MakeImage(std::mt19937& rng, std::uint32_t width, std::uint32_t height);

// Appends to `received` what the reader has, skipping a repeat of the last sample appended.
template <class T>
void TakeInto(Reader<T>& reader, std::vector<T>& received) {
  for (auto& s : reader.Take()) {
    if (!received.empty() && received.back() == s) continue;
    received.push_back(std::move(s));
  }
}

// Waits until writer and reader have matched each other, then writes `samples` and returns
// what the reader received, in order, once it has them all or kDataTimeout passed.
// Reliable: each sample is written once. Best effort: each sample is rewritten every 200 ms
// until it arrives (one may be dropped right after matching); repeats are skipped.
template <class T>
std::vector<T> Exchange(Writer<T>& writer, Reader<T>& reader, const std::vector<T>& samples,
                        Reliability reliability) {
  std::vector<T> received;
  if (!writer.WaitForReaders(1, kMatchTimeout) || !reader.WaitForWriters(1, kMatchTimeout)) {
    return received;
  }
  const auto deadline = std::chrono::steady_clock::now() + kDataTimeout;
  const auto timed_out = [&] { return std::chrono::steady_clock::now() > deadline; };
  if (reliability == Reliability::kReliable) {
    for (const auto& s : samples) writer.Write(s);
    while (received.size() < samples.size() && !timed_out()) {
      if (reader.WaitForData(milliseconds(100))) TakeInto(reader, received);
    }
    return received;
  }
  for (const auto& s : samples) {
    while ((received.empty() || !(received.back() == s)) && !timed_out()) {
      writer.Write(s);
      if (reader.WaitForData(milliseconds(200))) TakeInto(reader, received);
    }
  }
  return received;
}

}  // namespace overwatch::dds::test

#pragma once
// Shared by the overwatch_dds integration tests: participants on the shipped loopback configs,
// the domain-id plan, seeded samples of every type (generated from the IDL), and exchanges that
// wait on conditions with deadlines (never bare sleeps).
//
// Domain ids: the tests own the block 100-199 and 200-204 (docs/dds.md).
//   100-159  type matrix: 100 + 4 * type index + vendor pair (TypeMatrix; 15 topic types at most)
//   160-199  one per named test (TestDomain below)
//   200-204  the test IDL's types (test_idl_exchange_test.cpp)
// Each gtest TEST runs in its own process under ctest and may run in parallel with others.
#include <chrono>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "overwatch/dds/participant.hpp"
#include "overwatch/dds/reader.hpp"
#include "overwatch/dds/writer.hpp"
#include "overwatch/msgs/all.hpp"
#include "overwatch/msgs/samples.hpp"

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
  kLivelinessFastToCyclone = 184,
  kLivelinessCycloneToFast = 185,
  // Entity tests: base + vendor index (0 Fast DDS, 1 Cyclone).
  kEntityInvalidSample = 186,
  kEntityTypeClash = 188,
  kEntityInvalidQos = 190,
  // The test IDL's types (test/idl).
  kTestIdlFastToCyclone = 200,
  kTestIdlCycloneToFast = 201,
  kTestIdlBoundsFast = 202,
  kTestIdlBoundsCyclone = 203,
};

using std::chrono::milliseconds;
using std::chrono::seconds;

// Discovery on a loaded 2-core machine can take a few seconds.
inline constexpr Duration kMatchTimeout = seconds(10);
inline constexpr Duration kDataTimeout = seconds(10);

std::string ConfigFile(Vendor vendor);  // the shipped loopback file in the source tree
ParticipantOptions Options(Vendor vendor, int domain_id, const std::string& name);

// A seeded sample of any generated struct with every member set to a non-default value
// (FillSample, generated from the IDL: samples.hpp).
template <class T>
T MakeSample(std::mt19937& rng) {
  T sample;
  FillSample(rng, sample);
  return sample;
}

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

// Writes `sample` every 200 ms until the reader has it (appended to received, repeats
// skipped) or the deadline passes; true when it arrived. Across vendors a reader may skip what
// was written before it synchronised with the writer, even when reliable (Cyclone treats it as
// history a volatile reader does not get); resending until one sample arrives establishes that.
template <class T>
bool WriteUntilReceived(Writer<T>& writer, Reader<T>& reader, const T& sample,
                        std::vector<T>& received, std::chrono::steady_clock::time_point deadline) {
  while (std::chrono::steady_clock::now() < deadline) {
    writer.Write(sample);
    if (reader.WaitForData(milliseconds(200))) TakeInto(reader, received);
    if (!received.empty() && received.back() == sample) return true;
  }
  return false;
}

// Waits until writer and reader have matched each other, then sends `samples` and returns what
// the reader received, in order, once it has them all or kDataTimeout passed.
// Reliable: the first sample is resent until it arrives (see WriteUntilReceived), every later
// one is written exactly once and must arrive. Best effort: every sample is resent until it
// arrives. Repeats are skipped.
template <class T>
std::vector<T> Exchange(Writer<T>& writer, Reader<T>& reader, const std::vector<T>& samples,
                        Reliability reliability) {
  std::vector<T> received;
  if (!writer.WaitForReaders(1, kMatchTimeout) || !reader.WaitForWriters(1, kMatchTimeout)) {
    return received;
  }
  const auto deadline = std::chrono::steady_clock::now() + kDataTimeout;
  if (samples.empty() || !WriteUntilReceived(writer, reader, samples[0], received, deadline)) {
    return received;
  }
  for (std::size_t i = 1; i < samples.size(); ++i) {
    if (reliability == Reliability::kReliable) {
      writer.Write(samples[i]);
    } else if (!WriteUntilReceived(writer, reader, samples[i], received, deadline)) {
      return received;
    }
  }
  while (received.size() < samples.size() && std::chrono::steady_clock::now() < deadline) {
    if (reader.WaitForData(milliseconds(100))) TakeInto(reader, received);
  }
  return received;
}

}  // namespace overwatch::dds::test

#pragma once
// The overwatch_dds side of the bench: pinger, echo, image sink and image source.
#include <atomic>
#include <string>

#include "bench_roles.hpp"
#include "overwatch/dds/participant.hpp"
#include "overwatch/dds/qos.hpp"

namespace overwatch::dds::bench {

inline constexpr const char* kImageTopic = "rt/bench/camera/left/image_raw";

// Reliable, keep-last 10, volatile: the raw baselines use exactly these settings.
QosProfile LatencyQos();

std::unique_ptr<Pinger> MakeDdsPinger(const ParticipantOptions& options);
void RunDdsEcho(const ParticipantOptions& options, const std::atomic<bool>& stop);

// Counts frames whose header.frame_id is "bench"; prints "ready", then "matched" once a writer
// matched, and at stop "received <n> <frames per second between first and last> missing
// <up to 10 missing frame numbers>".
void RunImageSink(const ParticipantOptions& options, const QosProfile& qos,
                  const std::atomic<bool>& stop);

struct ImageRunResult {
  int sent = 0;
  double seconds = 0;  // from first to last write
};

// Sends `frames` 640x480 rgb8 frames ("bench", numbered by header.stamp.nanosec) at rate_hz,
// after 10 "warmup" frames, once the writer matched a reader.
ImageRunResult SendImages(const Participant& participant, const QosProfile& qos, int frames,
                          double rate_hz);

}  // namespace overwatch::dds::bench

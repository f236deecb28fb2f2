#include "dds_roles.hpp"

#include <iostream>
#include <mutex>
#include <random>
#include <set>
#include <thread>

#include "overwatch/dds/reader.hpp"
#include "overwatch/dds/writer.hpp"

namespace overwatch::dds::bench {

namespace {

using msgs::RobotMessage;
using std::chrono::milliseconds;
using std::chrono::steady_clock;

class DdsPinger : public Pinger {
 public:
  explicit DdsPinger(const ParticipantOptions& options)
      : participant_(options),
        ping_(participant_, kPingTopic, LatencyQos()),
        pong_(participant_, kPongTopic, LatencyQos()) {}

  bool WaitForMatch(Duration timeout) override {
    return ping_.WaitForReaders(1, timeout) && pong_.WaitForWriters(1, timeout);
  }

  std::optional<Duration> RoundTrip(std::uint32_t number, Duration timeout) override {
    const auto start = steady_clock::now();
    ping_.Write(RobotMessage{"bench", "PING", 0, number});
    while (steady_clock::now() - start < timeout) {
      pong_.WaitForData(milliseconds(10));
      for (const auto& m : pong_.Take()) {
        if (m.number == number) return steady_clock::now() - start;
      }
    }
    return std::nullopt;
  }

 private:
  Participant participant_;
  Writer<RobotMessage> ping_;
  Reader<RobotMessage> pong_;
};

msgs::Image BenchFrame() {
  msgs::Image image;
  image.width = 640;
  image.height = 480;
  image.encoding = "rgb8";
  image.step = 3 * 640;
  image.data.resize(640 * 480 * 3);
  std::mt19937 rng(42);
  for (auto& b : image.data) b = static_cast<std::uint8_t>(rng());
  return image;
}

}  // namespace

QosProfile LatencyQos() {
  return QosProfile::Messages().WithReliability(Reliability::kReliable);
}

std::unique_ptr<Pinger> MakeDdsPinger(const ParticipantOptions& options) {
  return std::make_unique<DdsPinger>(options);
}

void RunDdsEcho(const ParticipantOptions& options, const std::atomic<bool>& stop) {
  const Participant participant(options);
  Writer<RobotMessage> pong(participant, kPongTopic, LatencyQos());
  Reader<RobotMessage>* ping_reader = nullptr;
  std::mutex mutex;  // the callback may run before ping_reader is set
  EventCallbacks callbacks;
  callbacks.on_data = [&] {
    std::lock_guard<std::mutex> lock(mutex);
    if (ping_reader == nullptr) return;
    for (const auto& m : ping_reader->Take()) pong.Write(m);
  };
  Reader<RobotMessage> ping(participant, kPingTopic, LatencyQos(), callbacks);
  {
    std::lock_guard<std::mutex> lock(mutex);
    ping_reader = &ping;
  }
  std::cout << "ready" << std::endl;
  while (!stop) std::this_thread::sleep_for(milliseconds(50));  // idle until told
  std::lock_guard<std::mutex> lock(mutex);
  ping_reader = nullptr;
}

void RunImageSink(const ParticipantOptions& options, const QosProfile& qos,
                  const std::atomic<bool>& stop) {
  const Participant participant(options);
  Reader<msgs::Image> reader(participant, kImageTopic, qos);
  std::cout << "ready" << std::endl;
  bool matched = false;
  std::set<std::uint32_t> frames;
  steady_clock::time_point first;
  steady_clock::time_point last;
  while (!stop) {
    if (!matched && reader.events().counts().matched > 0) {
      matched = true;
      std::cout << "matched" << std::endl;
    }
    if (!reader.WaitForData(milliseconds(50))) continue;
    for (const auto& image : reader.Take()) {
      if (image.header.frame_id != "bench") continue;
      last = steady_clock::now();
      if (frames.empty()) first = last;
      frames.insert(image.header.stamp.nanosec);
    }
  }
  const double seconds = std::chrono::duration<double>(last - first).count();
  const double rate = seconds > 0 ? (frames.size() - 1) / seconds : 0;
  std::cout << "received " << frames.size() << " " << rate << " missing";
  const std::uint32_t end = frames.empty() ? 0 : *frames.rbegin();
  int shown = 0;
  for (std::uint32_t i = 0; i <= end && shown < 10; ++i) {
    if (frames.count(i) == 0) {
      std::cout << " " << i;
      ++shown;
    }
  }
  std::cout << std::endl;
}

ImageRunResult SendImages(const Participant& participant, const QosProfile& qos, int frames,
                          double rate_hz) {
  Writer<msgs::Image> writer(participant, kImageTopic, qos);
  writer.WaitForReaders(1, std::chrono::seconds(10));
  msgs::Image image = BenchFrame();
  image.header.frame_id = "warmup";
  for (int i = 0; i < 10; ++i) {
    writer.Write(image);
    std::this_thread::sleep_for(milliseconds(33));
  }
  image.header.frame_id = "bench";
  const auto period = std::chrono::duration_cast<steady_clock::duration>(
      std::chrono::duration<double>(1.0 / rate_hz));
  const auto start = steady_clock::now();
  auto next = start;
  for (int i = 0; i < frames; ++i) {
    image.header.stamp.nanosec = static_cast<std::uint32_t>(i);
    writer.Write(image);
    next += period;
    std::this_thread::sleep_until(next);  // pacing at rate_hz
  }
  const double seconds = std::chrono::duration<double>(steady_clock::now() - start).count();
  std::this_thread::sleep_for(std::chrono::seconds(1));  // let the last frames land
  return ImageRunResult{frames, seconds};
}

}  // namespace overwatch::dds::bench

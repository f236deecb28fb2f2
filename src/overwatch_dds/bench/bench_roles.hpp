#pragma once
// overwatch_dds_bench's parts: a round-trip client ("pinger") and the echo that answers it,
// each over overwatch_dds or over one vendor's raw API (the baseline), and the child process
// that runs the echo / image sink. Vendor-neutral header: the raw implementations live in
// raw_fastdds.cpp and raw_cyclone.cpp, each compiled against its own generated tree.
#include <sys/types.h>

#include <atomic>
#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace overwatch::dds::bench {

using Duration = std::chrono::nanoseconds;

inline constexpr const char* kPingTopic = "rt/bench/ping";
inline constexpr const char* kPongTopic = "rt/bench/pong";

// Sends RobotMessage `number` on kPingTopic and waits for the same number on kPongTopic.
class Pinger {
 public:
  virtual ~Pinger() = default;
  virtual bool WaitForMatch(Duration timeout) = 0;  // ping matched a reader, pong a writer
  virtual std::optional<Duration> RoundTrip(std::uint32_t number, Duration timeout) = 0;
};

// Raw vendor API baselines: same QoS as the overwatch_dds side (reliable, keep-last 10,
// volatile, XCDR1; Fast DDS: no data sharing, synchronous), same shape (listener wakes the
// waiting thread, which takes; the echo answers from its listener).
std::unique_ptr<Pinger> MakeRawFastDdsPinger(int domain, const std::string& config_file);
std::unique_ptr<Pinger> MakeRawCyclonePinger(int domain, const std::string& config_file);
// Answer pings until stop is set. Print "ready" once matched entities exist.
void RunRawFastDdsEcho(int domain, const std::string& config_file, const std::atomic<bool>& stop);
void RunRawCycloneEcho(int domain, const std::string& config_file, const std::atomic<bool>& stop);

// This executable again, as a child with args; stopped by PID (SIGTERM) when destroyed.
class Child {
 public:
  explicit Child(const std::vector<std::string>& args);
  ~Child();
  Child(const Child&) = delete;
  Child& operator=(const Child&) = delete;
  // The next stdout line; nullopt on timeout or end of output.
  std::optional<std::string> ReadLine(Duration timeout);
  // Sends SIGTERM, waits for exit; returns the exit code (-1 if killed).
  int Stop();

 private:
  pid_t pid_ = -1;
  int stdout_fd_ = -1;
  std::string buffer_;
  bool stopped_ = false;
};

struct Stats {
  std::size_t count = 0;
  double median_us = 0;
  double p90_us = 0;
  double p99_us = 0;
  double mean_us = 0;
};
Stats Summarize(std::vector<Duration> samples);

}  // namespace overwatch::dds::bench

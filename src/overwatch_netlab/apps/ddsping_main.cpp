// overwatch_netlab_ddsping: DDS round trips to an echo (overwatch_dds_peer echo), to show what a
// lab link does to DDS traffic (docs/network.md, "DDS across the lab").
//
//   overwatch_netlab_ddsping --domain D [--count N] [--interval-ms I] [--timeout-s T]
//                            [--topic rt/netlab/ping] [--reply rt/netlab/pong]
//
// Vendor from OVERWATCH_DDS, config from OVERWATCH_DDS_CONFIG (as every overwatch process).
// RobotMessages, reliable (the echo's QoS), one in flight: each ping waits for its own reply.
// Prints one JSON line: vendor, count, received, rtt_ms {min, median, p95, max}.
// Exit codes: 0 every reply came, 1 some did not (or no echo matched), 2 setup failure.
#include <chrono>
#include <iostream>
#include <stdexcept>
#include <string>
#include <thread>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "overwatch/dds/errors.hpp"
#include "overwatch/dds/participant.hpp"
#include "overwatch/dds/reader.hpp"
#include "overwatch/dds/stop_signal.hpp"
#include "overwatch/dds/writer.hpp"
#include "overwatch/netlab/probe_stats.hpp"
#include "overwatch/log/log.hpp"

namespace {

namespace dds = overwatch::dds;
using overwatch::msgs::RobotMessage;
using Clock = std::chrono::steady_clock;
using std::chrono::milliseconds;

struct Args {
  int domain = 0;
  int count = 20;
  int interval_ms = 50;
  double timeout_s = 60;
  std::string topic = "rt/netlab/ping";
  std::string reply = "rt/netlab/pong";
};

// Waits for the reply numbered `number`; true when it came before `until`.
bool AwaitReply(dds::Reader<RobotMessage>& reader, std::uint32_t number, Clock::time_point until,
                const std::atomic<bool>& stop) {
  while (Clock::now() < until && !stop) {
    if (!reader.WaitForData(milliseconds(20))) continue;
    for (const RobotMessage& m : reader.Take()) {
      if (m.number == number) return true;
    }
  }
  return false;
}

int Run(const Args& a, const std::atomic<bool>& stop) {
  dds::ParticipantOptions options = dds::ParticipantOptions::FromEnvironment(a.domain, "overwatch_netlab_ddsping");
  options.qos = {};  // the probe's own QoS is part of what it measures: no OVERWATCH_QOS_FILE
  const dds::Participant p(options);
  const dds::QosProfile qos = dds::QosProfile::Messages().WithReliability(dds::Reliability::kReliable);
  dds::Writer<RobotMessage> writer(p, a.topic, qos);
  dds::Reader<RobotMessage> reader(p, a.reply, qos);
  const auto deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                           std::chrono::duration<double>(a.timeout_s));
  nlohmann::json out{{"vendor", dds::to_string(p.vendor())}, {"count", a.count}, {"received", 0}};
  while (!stop && Clock::now() < deadline &&
         !(writer.WaitForReaders(1, milliseconds(50)) && reader.WaitForWriters(1, milliseconds(50)))) {
  }
  // Warm-up: repeat ping 0 until one reply (both directions matched end to end).
  std::uint32_t warm = 0;
  bool warmed = false;
  while (!warmed && !stop && Clock::now() < deadline) {
    writer.Write(RobotMessage{"ping", "warm-up", 0, warm});
    warmed = AwaitReply(reader, warm, std::min(deadline, Clock::now() + milliseconds(1000)), stop);
  }
  std::vector<double> rtt_ms;
  for (int i = 1; warmed && i <= a.count && !stop && Clock::now() < deadline; ++i) {
    const auto sent = Clock::now();
    writer.Write(RobotMessage{"ping", "ping", 0, static_cast<std::uint32_t>(1000 + i)});
    if (AwaitReply(reader, static_cast<std::uint32_t>(1000 + i), deadline, stop)) {
      rtt_ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - sent).count());
    }
    std::this_thread::sleep_for(milliseconds(a.interval_ms));  // pacing between pings
  }
  namespace nl = overwatch::netlab;
  out["received"] = rtt_ms.size();
  if (!rtt_ms.empty()) {
    out["rtt_ms"] = {{"min", nl::Quantile(rtt_ms, 0)}, {"median", nl::Quantile(rtt_ms, 0.5)},
                     {"p95", nl::Quantile(rtt_ms, 0.95)}, {"max", nl::Quantile(rtt_ms, 1)}};
  }
  std::cout << out.dump() << std::endl;
  return static_cast<int>(rtt_ms.size()) == a.count ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  Args a;
  CLI::App app{"overwatch_netlab_ddsping: DDS round trips to an echo"};
  app.add_option("--domain", a.domain, "DDS domain id")->check(CLI::Range(0, dds::kMaxDomainId));
  app.add_option("--count", a.count, "round trips")->check(CLI::Range(1, 100000));
  app.add_option("--interval-ms", a.interval_ms, "pause between round trips")->check(CLI::Range(0, 60000));
  app.add_option("--timeout-s", a.timeout_s, "give up after")->check(CLI::Range(0.1, 3600.0));
  app.add_option("--topic", a.topic, "ping topic (the echo's --topic)");
  app.add_option("--reply", a.reply, "reply topic (the echo's --reply)");
  std::string log_level;
  overwatch::log::AddLogLevelOption(app, log_level);
  if (const auto code = overwatch::log::ParseAndInit(app, argc, argv, "overwatch_netlab_ddsping", log_level)) {
    return *code;
  }
  const dds::StopSignal stop_signal;
  try {
    return Run(a, stop_signal.flag());
  } catch (const dds::DdsError& e) {
    std::cerr << "overwatch_netlab_ddsping: " << e.what() << std::endl;
    return 2;
  }
}

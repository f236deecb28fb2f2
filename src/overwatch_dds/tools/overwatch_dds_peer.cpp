// overwatch_dds_peer: one side of a DDS exchange in its own process, on the vendor that
// OVERWATCH_DDS names. Used by the tests (cross-process, cross-vendor, exit codes) and by hand.
//
//   overwatch_dds_peer check     --domain D                     create a participant, exit
//   overwatch_dds_peer publish   --domain D --topic T --count N RobotMessages 1..N, 20 ms apart,
//                                                                after a reader matched
//                                                                (reliable, transient-local)
//   overwatch_dds_peer subscribe --domain D --topic T --count N until N distinct numbers arrived
//   overwatch_dds_peer echo      --domain D --topic T --reply R  republish each one on R
//
// Prints "ready" once its entities exist and one line per event of interest. Exit codes: 0 done,
// 1 timeout, 2 setup failure (unknown vendor, bad config, bad arguments: one line on stderr).
// SIGTERM or SIGINT ends it cleanly (entities deleted, shared memory released).
#include <pthread.h>
#include <signal.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <set>
#include <stdexcept>
#include <string>
#include <thread>

#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include "overwatch/dds/errors.hpp"
#include "overwatch/dds/stop_signal.hpp"
#include "overwatch/dds/participant.hpp"
#include "overwatch/dds/reader.hpp"
#include "overwatch/dds/writer.hpp"
#include "overwatch/log/log.hpp"

namespace {

using overwatch::dds::Duration;
using overwatch::dds::Participant;
using overwatch::dds::ParticipantOptions;
using overwatch::dds::QosProfile;
using overwatch::dds::Reader;
using overwatch::dds::Writer;
using overwatch::msgs::RobotMessage;
using std::chrono::milliseconds;

struct Args {
  std::string role;
  int domain = 0;
  std::string topic = "rt/peer/message";
  std::string reply;
  int count = 10;
  double timeout_s = 30;
};

// Ends when the stop flag is set (by the signal thread) or the deadline passes.
class Run {
 public:
  Run(const std::atomic<bool>& stop, double timeout_s)
      : stop_(stop), deadline_(std::chrono::steady_clock::now() +
                               std::chrono::duration_cast<Duration>(
                                   std::chrono::duration<double>(timeout_s))) {}
  bool Going() const { return !stop_ && std::chrono::steady_clock::now() < deadline_; }
  bool Stopped() const { return stop_; }

 private:
  const std::atomic<bool>& stop_;
  std::chrono::steady_clock::time_point deadline_;
};

// Reliable and transient-local, keeping all `count` messages: a reader that synchronises with
// the writer only after the first messages went out still gets them.
int Publish(const Participant& p, const Args& a, const Run& run) {
  const QosProfile qos = QosProfile::Messages()
                             .WithReliability(overwatch::dds::Reliability::kReliable)
                             .WithDurability(overwatch::dds::Durability::kTransientLocal)
                             .WithHistory(overwatch::dds::History::kKeepLast, a.count);
  Writer<RobotMessage> writer(p, a.topic, qos);
  std::cout << "ready" << std::endl;
  while (run.Going() && !writer.WaitForReaders(1, milliseconds(100))) {
  }
  auto next = std::chrono::steady_clock::now();
  for (int i = 1; i <= a.count && run.Going(); ++i) {
    writer.Write(RobotMessage{"peer", "MOVING " + std::to_string(i), 0,
                              static_cast<std::uint32_t>(i)});
    next += milliseconds(20);
    std::this_thread::sleep_until(next);  // pacing, not waiting for a condition
  }
  return run.Going() || run.Stopped() ? 0 : 1;
}

int Subscribe(const Participant& p, const Args& a, const Run& run) {
  Reader<RobotMessage> reader(p, a.topic, QosProfile::Messages().WithReliability(
                                              overwatch::dds::Reliability::kReliable));
  std::cout << "ready" << std::endl;
  std::set<std::uint32_t> numbers;  // distinct message numbers: a resent message counts once
  while (static_cast<int>(numbers.size()) < a.count && run.Going()) {
    if (!reader.WaitForData(milliseconds(100))) continue;
    for (const auto& m : reader.Take()) {
      std::cout << "received " << m.number << " " << m.text << std::endl;
      numbers.insert(m.number);
    }
  }
  return static_cast<int>(numbers.size()) >= a.count ? 0 : 1;
}

int Echo(const Participant& p, const Args& a, const Run& run) {
  const QosProfile qos =
      QosProfile::Messages().WithReliability(overwatch::dds::Reliability::kReliable);
  Reader<RobotMessage> reader(p, a.topic, qos);
  Writer<RobotMessage> writer(p, a.reply, qos);
  std::cout << "ready" << std::endl;
  while (run.Going()) {
    if (!reader.WaitForData(milliseconds(100))) continue;
    for (const auto& m : reader.Take()) writer.Write(m);
  }
  return 0;
}

int Dispatch(const Args& a, const std::atomic<bool>& stop) {
  const Participant participant(ParticipantOptions::FromEnvironment(a.domain, "overwatch_dds_peer"));
  const Run run(stop, a.timeout_s);
  if (a.role == "check") {
    std::cout << "ready " << overwatch::dds::to_string(participant.vendor()) << std::endl;
    return 0;
  }
  if (a.role == "publish") return Publish(participant, a, run);
  if (a.role == "subscribe") return Subscribe(participant, a, run);
  return Echo(participant, a, run);
}

}  // namespace

int main(int argc, char** argv) {
  Args a;
  CLI::App app("overwatch_dds_peer: one side of a DDS exchange (vendor from OVERWATCH_DDS)");
  app.add_option("role", a.role, "check | publish | subscribe | echo")
      ->required()
      ->check(CLI::IsMember({"check", "publish", "subscribe", "echo"}));
  app.add_option("--domain", a.domain, "DDS domain id")
      ->check(CLI::Range(0, overwatch::dds::kMaxDomainId));
  app.add_option("--topic", a.topic, "topic of RobotMessages");
  app.add_option("--reply", a.reply, "echo: topic to republish on");
  app.add_option("--count", a.count, "publish/subscribe: messages")->check(CLI::PositiveNumber);
  app.add_option("--timeout", a.timeout_s, "seconds before giving up")->check(CLI::PositiveNumber);
  std::string log_level;
  overwatch::log::AddLogLevelOption(app, log_level);
  if (const auto code = overwatch::log::ParseAndInit(app, argc, argv, "overwatch_dds_peer", log_level)) {
    return *code;
  }
  if (a.role == "echo" && a.reply.empty()) {
    std::cerr << "overwatch_dds_peer: --reply: required" << std::endl;
    return overwatch::dds::kSetupExitCode;
  }

  const overwatch::dds::StopSignal stop_signal;
  const std::atomic<bool>& stop = stop_signal.flag();
  int code = 0;
  try {
    code = Dispatch(a, stop);
  } catch (const overwatch::dds::IoError& e) {
    std::cerr << "overwatch_dds_peer: " << e.what() << std::endl;
    code = 1;
  } catch (const overwatch::dds::DdsError& e) {  // unknown vendor, bad config, entity setup
    std::cerr << "overwatch_dds_peer: " << e.what() << std::endl;
    code = overwatch::dds::kSetupExitCode;
  } catch (const std::invalid_argument& e) {
    std::cerr << "overwatch_dds_peer: " << e.what() << std::endl;
    code = overwatch::dds::kSetupExitCode;
  }
  return code;
}

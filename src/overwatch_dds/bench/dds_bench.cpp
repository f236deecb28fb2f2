// overwatch_dds_bench: figures for docs/dds.md (not a test).
//  1. Round-trip latency of a RobotMessage to an echo process and back, over overwatch_dds and
//     over the same vendor's raw API, interleaved in rounds within one run, per vendor; and
//     over overwatch_dds across vendors.
//  1b. With --secure KEYSTORE: the same round trip with DDS-Security on (enclaves /bench/ping,
//     /bench/echo of KEYSTORE; bench/bench_permissions.tsv) against plain, interleaved in
//     rounds, per vendor, with the CPU time each side spent per round trip.
//  2. 640x480 RGB images at 30 Hz (best-effort images profile, and reliable) and at a higher
//     "headroom" rate (best-effort), to a sink process, per vendor pair: frames received, lost
//     (and the first lost frame numbers), frames per second at the sink.
// Loopback only (the shipped configs). Domains 200-219. Children are this executable
// (--role ...), started and stopped by PID.
#include <signal.h>
#include <sys/resource.h>
#include <time.h>

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>

#include <CLI/CLI.hpp>

#include "bench_roles.hpp"
#include "dds_roles.hpp"
#include "overwatch/dds/errors.hpp"
#include "overwatch/dds/stop_signal.hpp"
#include "overwatch/log/log.hpp"

namespace {

using namespace std::chrono_literals;
using overwatch::dds::DefaultConfigFile;
using overwatch::dds::ParticipantOptions;
using overwatch::dds::Participant;
using overwatch::dds::QosProfile;
using overwatch::dds::Reliability;
using overwatch::dds::Vendor;
namespace bench = overwatch::dds::bench;

struct Args {
  std::string role;  // empty: the bench itself
  std::string vendor = "fastdds";
  std::string impl = "dds";  // echo: dds | raw
  int domain = 200;
  bool reliable = false;     // image sink
  int samples = 2000;
  int warmup = 200;
  int rounds = 3;
  int frames = 300;
  std::string config_dir;
  bool skip_latency = false;
  bool skip_images = false;
  int only_pair = -1;         // images: 0 F->F, 1 C->C, 2 F->C, 3 C->F; -1 all
  double headroom_hz = 90;    // images: the third run's rate
  std::string secure;         // keystore of the secure latency rows; empty: none
  std::string enclave;        // internal: the child's enclave; empty: plain
};

std::string ConfigFile(const Args& a, Vendor v) {
  if (a.config_dir.empty()) return DefaultConfigFile(v).string();
  const char* name = v == Vendor::kFastDds ? "fastdds_loopback.xml" : "cyclonedds_loopback.xml";
  return std::filesystem::absolute(std::filesystem::path(a.config_dir) / name).string();
}

ParticipantOptions Options(const Args& a, Vendor v, int domain, const char* name) {
  ParticipantOptions o;
  o.vendor = v;
  o.domain_id = domain;
  o.name = name;
  o.config_file = ConfigFile(a, v);
  if (!a.enclave.empty()) {
    o.security = overwatch::dds::SecurityOptions::ForEnclave(a.secure, a.enclave);
  }
  return o;
}

Vendor ParseVendorArg(const std::string& name) {
  if (auto v = overwatch::dds::ParseVendor(name)) return *v;
  throw overwatch::dds::UnknownVendorError("--vendor " + name + ": fastdds or cyclonedds");
}

std::vector<std::string> ChildArgs(const Args& a, const std::string& role, Vendor v, int domain,
                                   const std::vector<std::string>& more = {}) {
  std::vector<std::string> args{"--role", role, "--vendor", std::string(to_string(v)),
                                "--domain", std::to_string(domain)};
  if (!a.config_dir.empty()) args.insert(args.end(), {"--config-dir", a.config_dir});
  if (!a.secure.empty()) args.insert(args.end(), {"--secure", a.secure});
  args.insert(args.end(), more.begin(), more.end());
  return args;
}

// Warm-up then `samples` round trips; appends the timings. False if nothing matched.
bool Measure(bench::Pinger& pinger, const Args& a, std::vector<bench::Duration>& out) {
  if (!pinger.WaitForMatch(15s)) return false;
  std::uint32_t number = 1;
  for (int i = 0; i < a.warmup; ++i) pinger.RoundTrip(number++, 1s);
  for (int i = 0; i < a.samples; ++i) {
    if (auto rtt = pinger.RoundTrip(number++, 1s)) out.push_back(*rtt);
  }
  return true;
}

void Row(const std::string& what, const bench::Stats& s, int expected) {
  std::printf("| %s | %zu/%d | %.1f | %.1f | %.1f | %.1f |\n", what.c_str(), s.count, expected,
              s.median_us, s.p90_us, s.p99_us, s.mean_us);
}

void LatencyVendor(const Args& a, Vendor v, int domain) {
  std::vector<bench::Duration> dds;
  std::vector<bench::Duration> raw;
  const std::string config = ConfigFile(a, v);
  for (int round = 0; round < a.rounds; ++round) {
    for (const std::string impl : {"dds", "raw"}) {
      const int d = domain + (impl == "raw" ? 1 : 0);
      bench::Child echo(ChildArgs(a, "echo", v, d, {"--impl", impl}));
      if (echo.ReadLine(20s) != std::optional<std::string>("ready")) continue;
      std::unique_ptr<bench::Pinger> pinger =
          impl == "raw" ? (v == Vendor::kFastDds ? bench::MakeRawFastDdsPinger(d, config)
                                                 : bench::MakeRawCyclonePinger(d, config))
                        : bench::MakeDdsPinger(Options(a, v, d, "bench_ping"));
      Measure(*pinger, a, impl == "raw" ? raw : dds);
    }
  }
  const auto sd = bench::Summarize(dds);
  const auto sr = bench::Summarize(raw);
  const std::string name(to_string(v));
  Row(name + " overwatch_dds", sd, a.samples * a.rounds);
  Row(name + " raw API", sr, a.samples * a.rounds);
  if (sr.median_us > 0) {
    std::printf("| %s overhead (median) | | %+.1f %% | | | |\n", name.c_str(),
                100.0 * (sd.median_us / sr.median_us - 1.0));
  }
}

void LatencyCross(const Args& a, Vendor ping, Vendor echo_vendor, int domain) {
  std::vector<bench::Duration> out;
  for (int round = 0; round < a.rounds; ++round) {
    bench::Child echo(ChildArgs(a, "echo", echo_vendor, domain, {"--impl", "dds"}));
    if (echo.ReadLine(20s) != std::optional<std::string>("ready")) continue;
    auto pinger = bench::MakeDdsPinger(Options(a, ping, domain, "bench_ping"));
    Measure(*pinger, a, out);
  }
  Row(std::string(to_string(ping)) + " -> " + std::string(to_string(echo_vendor)) +
          " overwatch_dds",
      bench::Summarize(out), a.samples * a.rounds);
}

double ProcessCpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// The echo child's last line: "cpu_s <user + system seconds of its whole life>".
double ChildCpuSeconds(bench::Child& child) {
  child.Stop();
  double cpu = 0;
  while (auto line = child.ReadLine(2s)) {
    if (line->rfind("cpu_s ", 0) == 0) cpu = std::stod(line->substr(6));
  }
  return cpu;
}

// Plain and secure overwatch_dds round trips of one vendor, interleaved in rounds, with the
// CPU time per round trip of the pinger (its timed loop) and of the echo (its whole life, so
// the secure handshake is in it, spread over the round trips).
void LatencySecure(const Args& a, Vendor v, int domain) {
  struct Side { std::vector<bench::Duration> rtt; double ping_cpu_s = 0, echo_cpu_s = 0; };
  Side plain, secure;
  for (int round = 0; round < a.rounds; ++round) {
    for (const bool on : {false, true}) {
      Args child = a;
      if (!on) child.secure.clear();
      const int d = domain + (on ? 1 : 0);
      bench::Child echo(ChildArgs(child, "echo", v, d,
                                  on ? std::vector<std::string>{"--enclave", "/bench/echo"}
                                     : std::vector<std::string>{}));
      if (echo.ReadLine(30s) != std::optional<std::string>("ready")) continue;
      Args ping = child;
      if (on) ping.enclave = "/bench/ping";
      auto pinger = bench::MakeDdsPinger(Options(ping, v, d, "bench_ping"));
      Side& side = on ? secure : plain;
      const std::size_t before = side.rtt.size();
      const double cpu0 = ProcessCpuSeconds();
      Measure(*pinger, a, side.rtt);
      side.ping_cpu_s += ProcessCpuSeconds() - cpu0;
      side.echo_cpu_s += ChildCpuSeconds(echo);
      if (side.rtt.size() == before) std::fprintf(stderr, "secure bench: no round trip\n");
    }
  }
  const std::string name(to_string(v));
  for (const auto* side : {&plain, &secure}) {
    const auto s = bench::Summarize(side->rtt);
    const double n = std::max<double>(1.0, static_cast<double>(s.count));
    std::printf("| %s %s | %zu/%d | %.1f | %.1f | %.1f | %.1f | %.1f | %.1f |\n", name.c_str(),
                side == &plain ? "plain" : "secure", s.count, a.samples * a.rounds, s.median_us,
                s.p90_us, s.p99_us, s.mean_us, 1e6 * side->ping_cpu_s / n,
                1e6 * side->echo_cpu_s / n);
  }
  const auto sp = bench::Summarize(plain.rtt);
  const auto ss = bench::Summarize(secure.rtt);
  if (sp.median_us > 0 && ss.median_us > 0) {
    std::printf("| %s secure / plain (median) | | x%.2f | | | | | |\n", name.c_str(),
                ss.median_us / sp.median_us);
  }
  std::fflush(stdout);
}

void Images(const Args& a, Vendor from, Vendor to, int domain, bool reliable, double rate_hz) {
  const QosProfile qos =
      QosProfile::Images().WithReliability(reliable ? Reliability::kReliable : Reliability::kBestEffort);
  bench::Child sink(ChildArgs(a, "image-sink", to, domain,
                              reliable ? std::vector<std::string>{"--reliable"}
                                       : std::vector<std::string>{}));
  const Participant camera(Options(a, from, domain, "bench_camera"));
  std::optional<std::string> line;
  while ((line = sink.ReadLine(20s)) && *line != "matched") {
  }
  const auto run = bench::SendImages(camera, qos, a.frames, rate_hz);
  sink.Stop();
  int received = 0;
  double rate = 0;
  std::string missing;
  while ((line = sink.ReadLine(2s))) {
    std::istringstream in(*line);
    std::string word;
    if (in >> word && word == "received") {
      in >> received >> rate >> word;  // word: "missing"
      std::getline(in, missing);
    }
  }
  std::printf("| %s -> %s | %s | %.0f Hz | %d | %d | %d | %.1f | %.1f |%s |\n",
              std::string(to_string(from)).c_str(), std::string(to_string(to)).c_str(),
              reliable ? "reliable" : "best_effort", rate_hz, run.sent, received,
              run.sent - received, run.sent / run.seconds, rate, missing.c_str());
  std::fflush(stdout);
}

int RunChild(const Args& a, const std::atomic<bool>& stop) {
  const Vendor v = ParseVendorArg(a.vendor);
  if (a.role == "echo" && a.impl == "raw") {
    const std::string config = ConfigFile(a, v);
    if (v == Vendor::kFastDds) bench::RunRawFastDdsEcho(a.domain, config, stop);
    if (v == Vendor::kCycloneDds) bench::RunRawCycloneEcho(a.domain, config, stop);
  } else if (a.role == "echo") {
    bench::RunDdsEcho(Options(a, v, a.domain, "bench_echo"), stop);
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    const auto s = usage.ru_utime.tv_sec + usage.ru_stime.tv_sec;
    const auto us = usage.ru_utime.tv_usec + usage.ru_stime.tv_usec;
    std::printf("cpu_s %.6f\n", static_cast<double>(s) + 1e-6 * static_cast<double>(us));
    std::fflush(stdout);
  } else {
    const QosProfile qos = QosProfile::Images().WithReliability(
        a.reliable ? Reliability::kReliable : Reliability::kBestEffort);
    bench::RunImageSink(Options(a, v, a.domain, "bench_sink"), qos, stop);
  }
  return 0;
}

void RunBench(const Args& a) {
  const Vendor f = Vendor::kFastDds;
  const Vendor c = Vendor::kCycloneDds;
  if (!a.skip_latency) {
    std::printf("\n| round trip, RobotMessage | samples | median us | p90 us | p99 us | mean us |\n");
    std::printf("|---|---|---|---|---|---|\n");
    LatencyVendor(a, f, 200);
    LatencyVendor(a, c, 202);
    LatencyCross(a, f, c, 204);
    LatencyCross(a, c, f, 205);
  }
  if (!a.secure.empty()) {
    std::printf("\n| round trip, RobotMessage, DDS-Security | samples | median us | p90 us |"
                " p99 us | mean us | ping CPU us/rt | echo CPU us/rt |\n");
    std::printf("|---|---|---|---|---|---|---|---|\n");
    LatencySecure(a, f, 218);  // 218 plain, 219 secure
    LatencySecure(a, c, 218);
  }
  if (!a.skip_images) {
    std::printf("\n| 640x480 rgb8 | QoS | rate | sent | received | lost | sent/s | received/s |"
                " first lost |\n");
    std::printf("|---|---|---|---|---|---|---|---|---|\n");
    int domain = 206;
    for (auto [from, to] : {std::pair{f, f}, {c, c}, {f, c}, {c, f}}) {
      if (a.only_pair >= 0 && domain != 206 + 3 * a.only_pair) {
        domain += 3;
        continue;
      }
      Images(a, from, to, domain++, false, 30);
      Images(a, from, to, domain++, true, 30);
      Images(a, from, to, domain++, false, a.headroom_hz);
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  Args a;
  CLI::App app("overwatch_dds_bench: round-trip latency and image throughput (loopback)");
  app.add_option("--samples", a.samples, "timed round trips per round and implementation");
  app.add_option("--warmup", a.warmup, "untimed round trips first");
  app.add_option("--rounds", a.rounds, "rounds, alternating overwatch_dds and raw API");
  app.add_option("--frames", a.frames, "images per image run (30 Hz: 10 s for 300)");
  app.add_option("--config-dir", a.config_dir, "directory of the vendor configs");
  app.add_flag("--skip-latency", a.skip_latency);
  app.add_flag("--skip-images", a.skip_images);
  app.add_option("--only-pair", a.only_pair, "images: 0 F->F, 1 C->C, 2 F->C, 3 C->F");
  app.add_option("--headroom-hz", a.headroom_hz, "images: rate of the best-effort headroom run");
  app.add_option("--secure", a.secure,
                 "keystore with enclaves /bench/ping, /bench/echo: adds plain vs secure rows")
      ->check(CLI::ExistingDirectory);
  app.add_option("--enclave", a.enclave, "internal: the child's enclave");
  app.add_option("--role", a.role, "internal: echo | image-sink")
      ->check(CLI::IsMember({"echo", "image-sink"}));
  app.add_option("--vendor", a.vendor, "internal: the child's vendor");
  app.add_option("--impl", a.impl, "internal: echo over dds | raw")->check(CLI::IsMember({"dds", "raw"}));
  app.add_option("--domain", a.domain, "internal: the child's domain");
  app.add_flag("--reliable", a.reliable, "internal: reliable image sink");
  std::string log_level;
  overwatch::log::AddLogLevelOption(app, log_level);
  if (const auto code = overwatch::log::ParseAndInit(app, argc, argv, "overwatch_dds_bench", log_level)) {
    return *code;
  }

  const overwatch::dds::StopSignal stop_signal;
  const std::atomic<bool>& stop = stop_signal.flag();
  int code = 0;
  try {
    if (a.role.empty()) {
      RunBench(a);
    } else {
      code = RunChild(a, stop);
    }
  } catch (const std::exception& e) {
    std::cerr << "overwatch_dds_bench: " << e.what() << std::endl;
    code = overwatch::dds::kSetupExitCode;
  }
  return code;
}

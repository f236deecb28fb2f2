// The dispatcher: CLI11 subcommands, the environment, error to exit code in one place.
#include "overwatch/cli/ros_cli.hpp"

#include <CLI/CLI.hpp>

#include <cstdlib>
#include <string>

#include "commands.hpp"
#include "overwatch/dds/errors.hpp"
#include "overwatch/dds/stop_signal.hpp"

namespace overwatch::cli {

namespace {

constexpr int kBadInput = 2;

// The first line of CLI11's message, which may span several.
std::string FirstLine(const std::string& s) { return s.substr(0, s.find('\n')); }

}  // namespace

bool IsRosVerb(std::string_view verb) { return verb == "topic" || verb == "node" || verb == "bag"; }

int DomainFromEnvironment() {
  const char* v = std::getenv("ROS_DOMAIN_ID");
  if (v == nullptr || *v == '\0') return 0;
  char* end = nullptr;
  const long id = std::strtol(v, &end, 10);
  if (*end != '\0' || id < 0 || id > dds::kMaxDomainId) {
    throw UsageError(std::string("ROS_DOMAIN_ID: \"") + v + "\": must be an integer in [0, " +
                     std::to_string(dds::kMaxDomainId) + "]");
  }
  return static_cast<int>(id);
}

int RunRosCli(int argc, char** argv, std::ostream& out, std::ostream& err) {
  const std::string verb = argc >= 2 ? argv[1] : "";
  CLI::App app{"overwatch " + verb + ": ROS 2-style graph tools on plain DDS"};
  app.name("overwatch " + verb);
  app.require_subcommand(1);
  app.fallthrough();  // --spin-time after the subcommand's arguments too (inherited)
  double spin_s = 2.0;
  app.add_option("--spin-time", spin_s, "seconds given to discovery")->check(CLI::Range(0.1, 60.0));
  TopicListOptions list;
  RateOptions rate;
  std::string name;
  bool verbose = false;
  EchoOptions echo;
  PubOptions pub;
  BagRecordOptions record;
  BagPlayOptions play;
  std::function<void(const Context&)> run;
  if (verb == "topic") {
    auto* l = app.add_subcommand("list", "topics with their types and endpoint counts");
    l->add_flag("-t,--show-types", list.types);
    l->add_flag("-v,--verbose", list.verbose);
    l->callback([&] { run = [&](const Context& c) { TopicList(c, list); }; });
    auto* i = app.add_subcommand("info", "a topic's type and endpoints (-v: with node, vendor, QoS)");
    i->add_option("topic", name)->required();
    i->add_flag("-v,--verbose", verbose);
    i->callback([&] { run = [&](const Context& c) { TopicInfo(c, name, verbose); }; });
    auto* e = app.add_subcommand("echo", "a topic's samples as YAML (every type of the IDL)");
    e->add_option("topic", echo.topic)->required();
    e->add_flag("--once", echo.once, "the first sample, then exit");
    e->add_flag("--csv", echo.csv, "one comma-separated line of values per sample");
    e->callback([&] { run = [&](const Context& c) { TopicEcho(c, echo); }; });
    auto* p = app.add_subcommand("pub", "publish a message given as YAML");
    p->add_option("topic", pub.topic)->required();
    p->add_option("type", pub.type, "e.g. geometry_msgs/msg/Twist")->required();
    p->add_option("values", pub.yaml, "the message as YAML (default {}: every field 0)");
    p->add_option("-r,--rate", pub.rate_hz, "Hz (default 1)")->check(CLI::Range(0.001, 10000.0));
    p->add_flag("-1,--once", pub.once, "one message after a subscriber matched, then exit");
    p->add_option("-t,--times", pub.times, "this many messages, then exit")->check(CLI::Range(1, 1000000000));
    p->callback([&] { run = [&](const Context& c) { TopicPub(c, pub); }; });
    for (const char* sub : {"hz", "bw"}) {
      auto* r = app.add_subcommand(sub, std::string(sub) == "hz" ? "publication rate" : "bandwidth");
      r->add_option("topic", rate.topic)->required();
      r->add_option("--duration", rate.duration_s, "seconds, then exit (default: until Ctrl-C)")
          ->check(CLI::Range(0.0, 86400.0));
      r->add_option("-w,--window", rate.window, "samples in the statistics")->check(CLI::Range(2, 1000000));
      const bool hz = std::string(sub) == "hz";
      r->callback([&, hz] { run = [&, hz](const Context& c) { hz ? TopicHz(c, rate) : TopicBw(c, rate); }; });
    }
  } else if (verb == "bag") {
    auto* r = app.add_subcommand("record", "record topics into an MCAP bag (Ctrl-C ends it)");
    r->add_option("-o,--output", record.output, "FILE.mcap (must not exist)")->required();
    r->add_flag("-a,--all", record.all, "every ROS 2 topic, including ones that appear later");
    r->add_option("topics", record.topics, "topics to record");
    r->add_option("-x,--exclude", record.exclude,
                  "REGEX: leave out the topics whose ROS name it matches (e.g. image)");
    r->add_option("--duration", record.duration_s, "seconds, then stop (default: until Ctrl-C)")
        ->check(CLI::Range(0.0, 1e7));
    r->add_option("--compression", record.compression, "none, zstd (default) or lz4");
    r->add_option("--progress", record.progress_s, "seconds between progress lines (default 5)")
        ->check(CLI::Range(0.1, 3600.0));
    r->callback([&] { run = [&](const Context& c) { BagRecord(c, record); }; });
    auto* p = app.add_subcommand("play", "republish a bag with its recorded QoS and timing");
    p->add_option("file", play.file)->required();
    p->add_option("-r,--rate", play.rate, "speed factor (default 1)")->check(CLI::Range(0.001, 1000.0));
    p->add_flag("-l,--loop", play.loop, "start again at the end, until Ctrl-C");
    p->add_option("--topics", play.topics, "play only these topics (default: all)");
    p->add_option("--delay", play.delay_s, "seconds for discovery before the first message (default 1)")
        ->check(CLI::Range(0.0, 60.0));
    p->callback([&] { run = [&](const Context& c) { BagPlay(c, play); }; });
    auto* i = app.add_subcommand("info", "a bag's topics, counts, times (as ros2 bag info)");
    i->add_option("file", name)->required();
    i->callback([&] { run = [&](const Context& c) { BagInfo(c, name); }; });
  } else if (verb == "node") {
    app.add_subcommand("list", "nodes, from ros_discovery_info")
        ->callback([&] { run = [&](const Context& c) { NodeList(c); }; });
    auto* i = app.add_subcommand("info", "a node's publishers and subscribers");
    i->add_option("node", name)->required();
    i->callback([&] { run = [&](const Context& c) { NodeInfo(c, name); }; });
  }
  try {
    app.parse(argc - 1, argv + 1);
  } catch (const CLI::CallForHelp& e) {
    out << app.help();
    return 0;
  } catch (const CLI::ParseError& e) {
    err << "overwatch " << verb << ": " << FirstLine(e.what()) << "\n";
    return kBadInput;
  }
  try {
    const dds::StopSignal stop;
    Context c;
    c.participant = dds::ParticipantOptions::FromEnvironment(DomainFromEnvironment(), "overwatch_cli");
    c.spin = std::chrono::duration_cast<dds::Duration>(std::chrono::duration<double>(spin_s));
    c.out = &out;
    c.err = &err;
    c.stop = &stop.flag();
    run(c);
    return 0;
  } catch (const UsageError& e) {
    err << "overwatch " << verb << ": " << e.what() << "\n";
    return kBadInput;
  } catch (const dds::ConfigError& e) {  // a bad config, QoS file or OVERWATCH_ROS_DISTRO
    err << "overwatch " << verb << ": " << e.what() << "\n";
    return kBadInput;
  } catch (const dds::UnknownVendorError& e) {
    err << "overwatch " << verb << ": " << e.what() << "\n";
    return kBadInput;
  } catch (const std::invalid_argument& e) {  // a bad option value found below the CLI
    err << "overwatch " << verb << ": " << e.what() << "\n";
    return kBadInput;
  } catch (const dds::DdsError& e) {
    err << "overwatch " << verb << ": " << e.what() << "\n";
    return 1;
  } catch (const std::runtime_error& e) {  // writing a bag failed (BagIoError: disk full, ...)
    err << "overwatch " << verb << ": " << e.what() << "\n";
    return 1;
  }
}

}  // namespace overwatch::cli

// The lab itself (deploy/netns.sh, deploy/lib_netns.sh): it comes up isolated from the host and
// the outside, parallel labs never collide, and going down leaves nothing behind (namespaces,
// veths, bridge, rules, queues, delayer processes, state), also when its owner died.
#include <sys/stat.h>

#include <regex>

#include "lab_support.hpp"

namespace overwatch::netlab::testing {
namespace {

bool Contains(const std::string& text, const std::string& what) {
  return text.find(what) != std::string::npos;
}

// What the host itself has: links, addresses, routes, firewall rules, queues, namespaces.
struct HostState {
  std::string links, addresses, routes, rules, qdiscs;
  static HostState Now() {
    return {RunCommand({"ip", "-o", "link", "show"}).output, RunCommand({"ip", "-o", "addr", "show"}).output,
            RunCommand({"ip", "route", "show", "table", "all"}).output, RunCommand({"iptables-save"}).output,
            RunCommand({"tc", "qdisc", "show"}).output};
  }
};

std::string Netns() { return RunCommand({"ip", "netns", "list"}).output; }

std::vector<pid_t> DelayerPids(const Lab& lab) {
  std::vector<pid_t> pids;
  std::istringstream in(Slurp(lab.dir() + "/delayers"));
  for (std::string line; std::getline(in, line);) pids.push_back(std::stoi(line));
  return pids;
}

// Running (a zombie waiting for its new parent to reap it has exited: not alive).
bool Alive(pid_t pid) {
  const std::string stat = Slurp("/proc/" + std::to_string(pid) + "/stat");
  const auto paren = stat.rfind(')');
  return paren != std::string::npos && paren + 2 < stat.size() && stat[paren + 2] != 'Z';
}

// The host's first IPv4 address that is not loopback (an address outside the lab).
std::string HostAddress() {
  std::istringstream in(RunCommand({"ip", "-o", "-4", "addr", "show"}).output);
  for (std::string line; std::getline(in, line);) {
    std::istringstream w(line);
    std::string idx, dev, family, cidr;
    w >> idx >> dev >> family >> cidr;
    if (dev != "lo") return cidr.substr(0, cidr.find('/'));
  }
  return "";
}

const std::vector<std::string> kImpaired{
    "--robots", "r4,r5", "--link-delay-ms", "5", "--link-loss", "0.1", "--link-rate-kbit", "2000"};

TEST(Lab, ComesUpIsolatedAndGoesDownLeavingNothing) {
  SKIP_UNLESS_ROOT();
  const HostState before = HostState::Now();
  std::vector<pid_t> delayers;
  std::string tag;
  {
    Lab lab(kImpaired);
    ASSERT_TRUE(lab.ok()) << lab.error();
    tag = lab.tag();
    delayers = DelayerPids(lab);
    EXPECT_EQ(delayers.size(), 4u) << "one per robot link direction";
    for (const pid_t p : delayers) EXPECT_TRUE(Alive(p));
    for (const char* n : {"base", "r4", "r5"}) EXPECT_TRUE(Contains(Netns(), lab.node(n).netns)) << n;
    // Nothing of the lab on the host: no interface, address, route, rule or queue (checked by
    // content: other work on the host may change its tables meanwhile).
    const HostState during = HostState::Now();
    const std::string prefix = lab.subnet().substr(0, lab.subnet().size() - 4);  // "10.231.N."
    for (const std::string& text : {during.links, during.qdiscs}) {
      EXPECT_FALSE(Contains(text, " ow0") || Contains(text, " vr0") || Contains(text, " vr1")) << text;
    }
    EXPECT_FALSE(Contains(during.addresses, prefix)) << during.addresses;
    EXPECT_FALSE(Contains(during.routes, prefix)) << during.routes;
    EXPECT_FALSE(Contains(during.rules, "NFQUEUE") || Contains(during.rules, "ow0")) << during.rules;
    EXPECT_FALSE(Contains(during.qdiscs, "tbf")) << during.qdiscs;
    for (const char* n : {"base", "r4"}) {
      const Result routes = RunCommand(Cat(lab.In(n), {"ip", "-4", "route", "show", "table", "all"}));
      EXPECT_FALSE(Contains(routes.output, "default")) << n << ": " << routes.output;
      // An outside address fails at once (no route), a documentation address and the host's own.
      for (const std::string& outside : {std::string("198.51.100.7"), HostAddress()}) {
        const auto start = SteadyClock::now();
        const Result r = RunCommand(Cat(lab.In(n), {Tool("overwatch_netlab_probe"), "source", "--to",
                                             outside + ":9", "--count", "1"}));
        EXPECT_EQ(r.code, 1) << n << " -> " << outside << ": " << r.output;
        EXPECT_TRUE(Contains(r.output, "Network is unreachable")) << r.output;
        EXPECT_LT(SteadyClock::now() - start, std::chrono::seconds(3));
      }
    }
    // The rendered DDS configs name only the lab's own addresses; Fast DDS has no shared memory.
    const std::string prefix_re = "10\\.231\\." + std::to_string(std::stoi(lab.tag().substr(5))) + "\\.";
    for (const char* vendor : {"fastdds", "cyclonedds"}) {
      const std::string xml = Slurp(lab.dir() + "/dds/r4/" + vendor + ".xml");
      const std::string body = std::regex_replace(xml, std::regex("<!--[\\s\\S]*?-->"), "");
      int addresses = 0;
      const std::regex address(R"(\d+\.\d+\.\d+\.\d+)");
      for (auto it = std::sregex_iterator(body.begin(), body.end(), address); it != std::sregex_iterator(); ++it) {
        EXPECT_TRUE(std::regex_search(it->str(), std::regex("^" + prefix_re))) << vendor << ": " << it->str();
        ++addresses;
      }
      EXPECT_GE(addresses, 3) << vendor << ": every lab address is a discovery peer";
      EXPECT_FALSE(Contains(body, "@SELF@") || Contains(body, "@PEER@")) << vendor;
    }
    const std::string fastdds = Slurp(lab.dir() + "/dds/r4/fastdds.xml");
    EXPECT_FALSE(Contains(fastdds, "<type>SHM</type>"));
    EXPECT_TRUE(Contains(fastdds, "<useBuiltinTransports>false</useBuiltinTransports>"));
    EXPECT_TRUE(Contains(Slurp(lab.dir() + "/dds/r4/cyclonedds.xml"), "name=\"ow0\""));
    // Inside the lab, the nodes reach each other.
    const nlohmann::json j = Probe(lab, "r4", "r5", 50, 1000);
    ASSERT_FALSE(j.empty());
    EXPECT_GT(j.at("received").get<int>(), 25);
    EXPECT_TRUE(lab.Down().output.empty());
  }
  EXPECT_FALSE(Contains(Netns(), tag + "-"));
  for (const pid_t p : delayers) EXPECT_FALSE(Alive(p)) << p;
  struct stat st{};
  EXPECT_NE(stat(("/run/overwatch_netlab/" + tag).c_str(), &st), 0);
  const HostState after = HostState::Now();
  EXPECT_FALSE(Contains(after.links, " ow0") || Contains(after.links, " vr0")) << after.links;
  EXPECT_EQ(after.rules, before.rules);
}

TEST(Lab, ParallelLabsHaveTheirOwnNamesAndSubnetsAndCannotReachEachOther) {
  SKIP_UNLESS_ROOT();
  Lab a({"--robots", "r4,r5"});
  Lab b({"--robots", "r4,r5"});
  ASSERT_TRUE(a.ok()) << a.error();
  ASSERT_TRUE(b.ok()) << b.error();
  EXPECT_NE(a.tag(), b.tag());
  EXPECT_NE(a.subnet(), b.subnet());
  EXPECT_NE(a.node("r4").netns, b.node("r4").netns);
  const Result r = RunCommand(Cat(a.In("r4"), {Tool("overwatch_netlab_probe"), "source", "--to",
                                        b.node("base").address + ":9", "--count", "1"}));
  EXPECT_EQ(r.code, 1) << r.output;
  EXPECT_TRUE(Contains(r.output, "Network is unreachable")) << r.output;
}

TEST(Lab, ALabWhoseOwnerDiedIsRemovedByTheNextOne) {
  SKIP_UNLESS_ROOT();
  Process owner({"sleep", "60"});
  const Result up = RunCommand({"/bin/bash", NetnsSh(), "up", "--owner", std::to_string(owner.pid()),
                         "--robots", "r4", "--link-delay-ms", "5"});
  ASSERT_EQ(up.code, 0) << up.output;
  const std::string tag = up.output.substr(4, up.output.find(' ', 4) - 4);
  ASSERT_TRUE(Contains(Netns(), tag + "-r4"));
  const Result gc_alive = RunCommand({"/bin/bash", NetnsSh(), "gc"});
  EXPECT_TRUE(Contains(Netns(), tag + "-r4")) << "removed while its owner lives: " << gc_alive.output;
  owner.Stop();
  const Result gc = RunCommand({"/bin/bash", NetnsSh(), "gc"});
  EXPECT_EQ(gc.code, 0);
  EXPECT_TRUE(Contains(gc.output, "removing lab " + tag)) << gc.output;
  EXPECT_FALSE(Contains(Netns(), tag + "-"));
}

TEST(Lab, ADeadDelayerFailsClosedAndTheRestOfTheLabStillWorks) {
  SKIP_UNLESS_ROOT();
  Lab lab({"--robots", "r4,r5", "--link", "r4.up:delay_ms=5"});
  ASSERT_TRUE(lab.ok()) << lab.error();
  const std::vector<pid_t> delayers = DelayerPids(lab);
  ASSERT_EQ(delayers.size(), 1u);
  kill(delayers[0], SIGKILL);
  Process sink(Cat(lab.In("base"), {Tool("overwatch_netlab_probe"), "sink", "--port", "9501",
                                    "--count", "20", "--timeout-s", "2"}));
  ASSERT_TRUE(sink.WaitFor("ready", milliseconds(10000))) << sink.Output();
  RunCommand(Cat(lab.In("r4"), {Tool("overwatch_netlab_probe"), "source", "--to",
                         lab.node("base").address + ":9501", "--count", "20"}));
  EXPECT_EQ(sink.Wait(milliseconds(10000)), 1) << "r4's uplink without its delayer must drop all: "
                                                << sink.Output();
  EXPECT_GT(Probe(lab, "r5", "base", 20, 1000).value("received", 0), 15);
}

TEST(Lab, BadOptionsExit2WithOneLineAndLeaveNoLab) {
  SKIP_UNLESS_ROOT();
  const std::string before = RunCommand({"/bin/bash", NetnsSh(), "list"}).output;
  for (const std::vector<std::string>& bad :
       {std::vector<std::string>{"--robots", "r4", "--link", "r9:delay_ms=5"},
        {"--robots", "r4", "--link-loss", "2"},
        {"--robots", "r4", "--link-jitter-ms", "9", "--link-delay-ms", "3"}}) {
    const Result r = RunCommand(Cat({"/bin/bash", NetnsSh(), "up"}, bad));
    EXPECT_EQ(r.code, 2) << r.output;
    EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
  }
  EXPECT_EQ(RunCommand({"/bin/bash", NetnsSh(), "list"}).output, before);
}

}  // namespace
}  // namespace overwatch::netlab::testing

// DDS across the lab, both vendors, with the lab's rendered configs: the round trip between two
// robots' namespaces rises by twice the one-way delay put on one robot's link (so the traffic
// crosses the link: Fast DDS's shared memory does not carry it), while the round trip between
// two processes of one robot's namespace does not (on-robot traffic stays inside it).
// Domains 205 (Fast DDS) and 206 (Cyclone DDS).
#include <set>

#include "lab_support.hpp"

namespace overwatch::netlab::testing {
namespace {

struct VendorCase {
  std::string vendor;
  int domain;
};
void PrintTo(const VendorCase& v, std::ostream* os) { *os << v.vendor << " on domain " << v.domain; }

struct RoundTrip {
  double min_ms, median_ms;
};

// DDS round trips from `from` to an echo in `to` (nullopt and a failure on error).
std::optional<RoundTrip> RoundTripMs(const Lab& lab, const VendorCase& v, const std::string& from,
                                  const std::string& to, const std::string& topic) {
  Process echo(Cat(lab.In(to, v.vendor), {OVERWATCH_DDS_PEER, "echo", "--domain",
                                          std::to_string(v.domain), "--topic", topic + "/ping",
                                          "--reply", topic + "/pong", "--timeout", "120"}));
  if (!echo.WaitFor("ready", milliseconds(20000))) {
    ADD_FAILURE() << "echo did not start: " << echo.Output();
    return std::nullopt;
  }
  const Result ping = RunCommand(Cat(lab.In(from, v.vendor),
                              {Tool("overwatch_netlab_ddsping"), "--domain", std::to_string(v.domain),
                               "--count", "15", "--interval-ms", "20", "--timeout-s", "60",
                               "--topic", topic + "/ping", "--reply", topic + "/pong"}),
                          milliseconds(90000));
  const auto brace = ping.output.find('{');
  if (ping.code != 0 || brace == std::string::npos) {
    ADD_FAILURE() << v.vendor << " " << from << " -> " << to << ": " << ping.output
                  << "\necho: " << echo.Output();
    return std::nullopt;
  }
  const nlohmann::json j = nlohmann::json::parse(ping.output.substr(brace));
  EXPECT_EQ(j.at("vendor"), v.vendor);
  return RoundTrip{j.at("rtt_ms").at("min").get<double>(), j.at("rtt_ms").at("median").get<double>()};
}

// Fast DDS files in /dev/shm that appeared during the test and no process holds are removed.
class ShmLeftovers {
 public:
  ShmLeftovers() : before_(List()) {}
  ~ShmLeftovers() {
    for (const std::string& f : List()) {
      const bool fast_dds = f.rfind("fastrtps_", 0) == 0 || f.rfind("sem.fastrtps_", 0) == 0 ||
                            f.rfind("fast_datasharing_", 0) == 0;
      if (before_.count(f) || !fast_dds) continue;
      if (RunCommand({"fuser", "-s", "/dev/shm/" + f}).code != 0) std::filesystem::remove("/dev/shm/" + f);
    }
  }

 private:
  static std::set<std::string> List() {
    std::set<std::string> out;
    for (const auto& e : std::filesystem::directory_iterator("/dev/shm")) out.insert(e.path().filename());
    return out;
  }
  std::set<std::string> before_;
};

class DdsAcrossTheLab : public ::testing::TestWithParam<VendorCase> {};

TEST_P(DdsAcrossTheLab, RoundTripRisesByTwiceTheDelayOnTheLinkAndNotOnTheRobot) {
  SKIP_UNLESS_ROOT();
  const VendorCase& v = GetParam();
  ShmLeftovers shm;
  RoundTrip plain{};
  {
    Lab lab({"--robots", "r4,r5"});
    ASSERT_TRUE(lab.ok()) << lab.error();
    const auto rtt = RoundTripMs(lab, v, "r4", "r5", "rt/netlab");
    ASSERT_TRUE(rtt);
    plain = *rtt;
  }
  constexpr double kDelayMs = 50;  // on r5's link, both ways: r4 <-> r5 crosses it twice
  Lab lab({"--robots", "r4,r5", "--link", "r5:delay_ms=50"});
  ASSERT_TRUE(lab.ok()) << lab.error();
  const auto across = RoundTripMs(lab, v, "r4", "r5", "rt/netlab");
  const auto on_robot = RoundTripMs(lab, v, "r5", "r5", "rt/netlab_local");
  ASSERT_TRUE(across && on_robot);
  // The path's latency is the fastest round trip; the others add the DDS processes' scheduling
  // on a busy host (measured up to +40 ms at load 18 on 2 cores), which is not the link's.
  EXPECT_NEAR(across->min_ms - plain.min_ms, 2 * kDelayMs, 5.0)
      << "fastest round trip: plain " << plain.min_ms << " ms, delayed " << across->min_ms;
  EXPECT_GE(across->median_ms, 2 * kDelayMs);
  EXPECT_LT(on_robot->min_ms, plain.min_ms + 5.0) << "on-robot round trip " << on_robot->min_ms;
  EXPECT_LT(on_robot->median_ms, 2 * kDelayMs) << "on-robot round trips must not cross the link";
  for (const auto& [name, rt] : {std::pair{"plain", plain}, {"delayed", *across}, {"on_robot", *on_robot}}) {
    ::testing::Test::RecordProperty(std::string("rtt_") + name + "_min_ms", std::to_string(rt.min_ms));
    ::testing::Test::RecordProperty(std::string("rtt_") + name + "_median_ms", std::to_string(rt.median_ms));
  }
}

INSTANTIATE_TEST_SUITE_P(Vendors, DdsAcrossTheLab,
                         ::testing::Values(VendorCase{"fastdds", 205}, VendorCase{"cyclonedds", 206}),
                         [](const auto& info) { return info.param.vendor; });

}  // namespace
}  // namespace overwatch::netlab::testing

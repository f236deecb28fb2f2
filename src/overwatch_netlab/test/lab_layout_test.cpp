// Lab names, subnet and addresses; the report's network block; the counters file.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>

#include "overwatch/netlab/lab_layout.hpp"

namespace overwatch::netlab {
namespace {

TEST(LabLayout, NamesAndAddressesFromTheIndex) {
  const LabLayout l = MakeLayout(7, {"r4", "r5"});
  EXPECT_EQ(l.tag, "owlab7");
  EXPECT_EQ(l.subnet, "10.231.7.0/24");
  ASSERT_EQ(l.nodes.size(), 3u);
  EXPECT_EQ(l.nodes[0].name, "base");
  EXPECT_EQ(l.nodes[0].netns, "owlab7-base");
  EXPECT_EQ(l.nodes[0].address, "10.231.7.1");
  EXPECT_EQ(l.nodes[2].netns, "owlab7-r5");
  EXPECT_EQ(l.nodes[2].address, "10.231.7.11");
  EXPECT_THROW(MakeLayout(256, {"r4"}), LinkSpecError);
  EXPECT_THROW(MakeLayout(0, {}), LinkSpecError);
  EXPECT_THROW(MakeLayout(0, {"base"}), LinkSpecError);
  EXPECT_THROW(MakeLayout(0, std::vector<std::string>(201, "r")), LinkSpecError);
}

TEST(NetworkJson, RecordsSimAndWallUnitsSeedsAndMeasuredCounters) {
  LinkParams all;
  all.delay_ms = 200;
  all.loss = 0.2;
  const LinkPlan plan({"r4", "r5"}, LinkOptions{all, {"r5.down:rate_kbit=100"}});
  const std::string path = ::testing::TempDir() + "/counters.txt";
  std::ofstream(path) << "r4 up packets=1000 dropped=198 delayed=1000 max_held=12 queue_dropped=0\n"
                      << "\n" << "r4 down packets=50 dropped=9 unknown=3\n";
  const nlohmann::json j = NetworkJson(MakeLayout(3, {"r4", "r5"}), plan, 2.0, 1, ReadCounters(path));
  std::remove(path.c_str());
  EXPECT_EQ(j.at("mode"), "netns");
  EXPECT_EQ(j.at("lab"), "owlab3");
  EXPECT_EQ(j.at("nodes").at("r4").at("netns"), "owlab3-r4");
  const auto& up = j.at("links").at("r4").at("up");
  EXPECT_EQ(up.at("sim").at("delay_ms"), 200);
  EXPECT_EQ(up.at("wall").at("delay_ms"), 100);
  EXPECT_EQ(up.at("seed"), LinkSeed(1, "r4", Direction::kUp));
  EXPECT_NEAR(up.at("measured").at("loss").get<double>(), 0.198, 1e-12);
  EXPECT_EQ(up.at("measured").at("max_held"), 12);
  EXPECT_FALSE(j.at("links").at("r4").at("down").at("measured").contains("delayed"));
  EXPECT_FALSE(j.at("links").at("r5").at("up").contains("measured"));
  EXPECT_EQ(j.at("links").at("r5").at("down").at("wall").at("rate_kbit"), 200);
}

TEST(ReadCounters, NamesFileAndLineOfAMalformedLine) {
  const std::string path = ::testing::TempDir() + "/bad_counters.txt";
  std::ofstream(path) << "r4 up packets=1\nr4 sideways packets=1\n";
  try {
    ReadCounters(path);
    ADD_FAILURE();
  } catch (const LinkSpecError& e) {
    EXPECT_NE(std::string(e.what()).find(path + ":2"), std::string::npos) << e.what();
  }
  std::ofstream(path) << "r4 up packets=many\n";
  EXPECT_THROW(ReadCounters(path), LinkSpecError);
  std::remove(path.c_str());
  EXPECT_THROW(ReadCounters(path), LinkSpecError);
}

}  // namespace
}  // namespace overwatch::netlab

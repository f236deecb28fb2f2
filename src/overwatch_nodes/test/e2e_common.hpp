#pragma once
// Shared pieces of the DDS end-to-end tests: paths, a world + bridges rig, a test participant.
// Every test uses its own DDS domain id in [220, 229] (overwatch_dds's bench uses 200-219), the
// shipped loopback-only configs, and stops what it started by PID.
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "overwatch/dds/participant.hpp"
#include "overwatch/dds/vendor.hpp"
#include "process_harness.hpp"
#include "temp_dir.hpp"

namespace overwatch::nodes::testing {

inline std::string Bin(const std::string& name) { return std::string(OVERWATCH_NODES_BIN_DIR) + "/" + name; }
inline std::string SourceRoot() { return OVERWATCH_SOURCE_ROOT; }
inline std::string Lab() { return SourceRoot() + "/config/arenas/lab.yaml"; }

inline std::map<std::string, std::string> VendorEnv(const std::string& vendor) {
  return {{"OVERWATCH_DDS", vendor}};
}

inline dds::Participant TestParticipant(int domain, dds::Vendor vendor = dds::Vendor::kFastDds) {
  dds::ParticipantOptions o;
  o.vendor = vendor;
  o.domain_id = domain;
  o.name = "e2e_test";
  return dds::Participant(o);
}

// The world process and one bridge per robot, each robot on its own vendor.
class WorldRig {
 public:
  WorldRig(const TempDir& dir, int domain, const std::map<std::string, std::string>& vendors,
           double rtf = 1.0)
      : dir_(dir) {
    world_ = std::make_unique<Child>(
        std::vector<std::string>{Bin("overwatch_world"), "--arena", Lab(), "--domain",
                                 std::to_string(domain), "--socket-dir", dir.path(), "--rtf",
                                 std::to_string(rtf), "--truth-log", dir / "truth.csv",
                                 "--summary", dir / "world_summary.json"},
        VendorEnv("fastdds"), dir / "world.log");
    for (const auto& [robot, vendor] : vendors) {
      const std::string socket = dir / (robot + ".sock");
      EXPECT_TRUE(WaitUntil([&] { return std::filesystem::exists(socket); },
                            std::chrono::milliseconds(20000)))
          << world_->Log();
      bridges_[robot] = std::make_unique<Child>(
          std::vector<std::string>{Bin("overwatch_bridge"), "--robot", robot, "--world-socket",
                                   socket, "--domain", std::to_string(domain)},
          VendorEnv(vendor), dir / (robot + "_bridge.log"));
    }
  }
  Child& world() { return *world_; }
  Child& bridge(const std::string& robot) { return *bridges_.at(robot); }
  std::string socket(const std::string& robot) const { return dir_ / (robot + ".sock"); }

 private:
  const TempDir& dir_;
  std::unique_ptr<Child> world_;
  std::map<std::string, std::unique_ptr<Child>> bridges_;
};

}  // namespace overwatch::nodes::testing

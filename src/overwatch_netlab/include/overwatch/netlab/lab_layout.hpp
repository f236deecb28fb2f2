#pragma once
// The lab of one run (docs/network.md, "Topology"): its tag, subnet, namespaces and addresses,
// and the `network` block of the run's report.
//
// Lab index N (0..255, claimed by deploy/lib_netns.sh, one per live lab on the host) gives the
// tag "owlabN", the subnet 10.231.N.0/24 that exists only inside the lab's namespaces, the
// namespaces "owlabN-base" (world, map server; holds the bridge, address .1) and
// "owlabN-ROBOT" (the robot's bridge and behavior; address .10 + its index in the run).
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "overwatch/netlab/link_plan.hpp"

namespace overwatch::netlab {

inline constexpr int kMaxLabIndex = 255;
inline constexpr int kMaxRobots = 200;
inline constexpr const char* kBaseNode = "base";

struct LabNode {
  std::string name;     // "base" or the robot
  std::string netns;    // owlabN-<name>
  std::string address;  // 10.231.N.x
};

struct LabLayout {
  int index = 0;
  std::string tag;     // owlabN
  std::string subnet;  // 10.231.N.0/24
  std::vector<LabNode> nodes;  // base first, then the robots in run order
};

// Throws LinkSpecError for an index outside [0, kMaxLabIndex] or more than kMaxRobots robots.
LabLayout MakeLayout(int index, const std::vector<std::string>& robots);

// What was measured on one link direction at the end of a run (deploy/lib_netns.sh counters).
struct LinkCounters {
  std::int64_t packets = -1;         // that reached the link (-1: not counted)
  std::int64_t dropped = -1;         // by the loss rule
  std::int64_t delayed = -1;         // held by the delayer (-1: no delayer)
  std::int64_t max_held = -1;        // most packets the delayer held at once
  std::int64_t queue_dropped = -1;   // dropped by the kernel queue (full, or no delayer)
};

// Lines "ROBOT up|down key=value..." (keys as in LinkCounters); unknown keys are ignored.
// Throws LinkSpecError naming the file and line of a malformed line.
std::map<std::string, LinkCounters> ReadCounters(const std::string& path);

// The report's `network` block for a run in namespaces: mode, lab, rtf, nodes, and per robot
// and direction the link as asked (sim), as applied (wall), its seed and what was measured.
nlohmann::json NetworkJson(const LabLayout& layout, const LinkPlan& plan, double rtf,
                           std::uint64_t run_seed,
                           const std::map<std::string, LinkCounters>& counters = {});

// Key of `counters`: "r4 up".
std::string CounterKey(const std::string& robot, Direction d);

}  // namespace overwatch::netlab

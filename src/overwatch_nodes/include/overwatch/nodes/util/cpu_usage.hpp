#pragma once
// CPU time this process has used so far (user + system, all threads), seconds; and its peak
// resident set size, MiB. For the nodes' exit lines and the deployment benchmark.
#include <string>

namespace overwatch::nodes {

struct CpuUsage {
  double user_s = 0;
  double system_s = 0;
  double peak_rss_mib = 0;
  double total_s() const { return user_s + system_s; }
};

CpuUsage ProcessCpuUsage();

// "cpu_s=<user+system> peak_rss_mib=<peak RSS>" for this process now: the fields every node
// prints on its exit line and deploy/launch_bench.sh collects.
std::string CpuUsageFields();

}  // namespace overwatch::nodes

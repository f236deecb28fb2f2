#pragma once
// CPU time this process has used so far (user + system, all threads), seconds; and its peak
// resident set size, MiB. For the nodes' exit lines and the deployment benchmark.
namespace overwatch::nodes {

struct CpuUsage {
  double user_s = 0;
  double system_s = 0;
  double peak_rss_mib = 0;
  double total_s() const { return user_s + system_s; }
};

CpuUsage ProcessCpuUsage();

}  // namespace overwatch::nodes

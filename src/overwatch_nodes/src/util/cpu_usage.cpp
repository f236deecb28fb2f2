#include "overwatch/nodes/util/cpu_usage.hpp"

#include <sys/resource.h>

#include <sstream>

namespace overwatch::nodes {

CpuUsage ProcessCpuUsage() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  CpuUsage c;
  c.user_s = static_cast<double>(u.ru_utime.tv_sec) + static_cast<double>(u.ru_utime.tv_usec) * 1e-6;
  c.system_s = static_cast<double>(u.ru_stime.tv_sec) + static_cast<double>(u.ru_stime.tv_usec) * 1e-6;
  c.peak_rss_mib = static_cast<double>(u.ru_maxrss) / 1024.0;  // ru_maxrss is in KiB on Linux
  return c;
}

std::string CpuUsageFields() {
  const CpuUsage c = ProcessCpuUsage();
  std::ostringstream out;
  out << "cpu_s=" << c.total_s() << " peak_rss_mib=" << c.peak_rss_mib;
  return out.str();
}

}  // namespace overwatch::nodes

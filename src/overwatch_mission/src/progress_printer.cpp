#include "overwatch/mission/progress_printer.hpp"

#include <cstdio>
#include <ostream>
#include <string>

namespace overwatch::mission {

ProgressPrinter::ProgressPrinter(std::ostream& out, bool interactive, double line_every_wall_s)
    : out_(&out), interactive_(interactive), every_s_(interactive ? 0.1 : line_every_wall_s) {}

std::string ProgressPrinter::Format(const Progress& p) {
  std::string line;
  char buffer[96];
  std::snprintf(buffer, sizeof buffer, "t=%7.1f s", p.sim_time_s);
  line += buffer;
  for (const auto& [name, state] : p.states) {
    line += "  " + name + " " + std::string(behavior::to_string(state));
  }
  const double rate = p.wall_time_s > 0 ? p.sim_time_s / p.wall_time_s : 0.0;
  std::snprintf(buffer, sizeof buffer, "  msgs %llu  x%.0f realtime",
                static_cast<unsigned long long>(p.messages_sent), rate);
  return line + buffer;
}

void ProgressPrinter::operator()(const Progress& p) {
  if (!p.final && p.wall_time_s < next_wall_s_) return;
  next_wall_s_ = p.wall_time_s + every_s_;
  if (interactive_) {
    *out_ << '\r' << Format(p) << "\x1b[K" << (p.final ? "\n" : "") << std::flush;
  } else {
    *out_ << Format(p) << '\n' << std::flush;
  }
}

}  // namespace overwatch::mission

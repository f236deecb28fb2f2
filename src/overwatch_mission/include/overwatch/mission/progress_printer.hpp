#pragma once
// The progress line of `overwatch mission` on stderr: sim time, every robot's state, messages
// and speed (sim seconds per wall second). On a terminal one line is rewritten in place
// (\r) about ten times a second; otherwise a full line is printed every few wall seconds.
// The final call always prints and ends the line.
#include <iosfwd>

#include "overwatch/mission/mission_runner.hpp"

namespace overwatch::mission {

class ProgressPrinter {
 public:
  // out must outlive the printer. interactive: out is a terminal.
  ProgressPrinter(std::ostream& out, bool interactive, double line_every_wall_s = 5.0);
  void operator()(const Progress& p);

  // The text of one progress line (without \r or \n).
  static std::string Format(const Progress& p);

 private:
  std::ostream* out_;
  bool interactive_;
  double every_s_;
  double next_wall_s_ = 0;
};

}  // namespace overwatch::mission

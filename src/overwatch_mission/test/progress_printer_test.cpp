#include "overwatch/mission/progress_printer.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <sstream>

namespace overwatch::mission {
namespace {

Progress At(double sim_s, double wall_s, bool final = false) {
  Progress p;
  p.sim_time_s = sim_s;
  p.wall_time_s = wall_s;
  p.states = {{"r4", behavior::State::kBoundForward}, {"r5", behavior::State::kWatch}};
  p.messages_sent = 42;
  p.final = final;
  return p;
}

TEST(ProgressPrinter, FormatsTimeStatesMessagesAndRate) {
  const std::string line = ProgressPrinter::Format(At(120.0, 0.6));
  EXPECT_NE(line.find("120.0 s"), std::string::npos) << line;
  EXPECT_NE(line.find("r4 BOUND"), std::string::npos) << line;
  EXPECT_NE(line.find("r5 WATCH"), std::string::npos) << line;
  EXPECT_NE(line.find("msgs 42"), std::string::npos) << line;
  EXPECT_NE(line.find("x200"), std::string::npos) << line;
}

TEST(ProgressPrinter, PlainOutputPrintsPeriodicLinesAndTheFinalOne) {
  std::ostringstream out;
  ProgressPrinter printer(out, false, 5.0);
  printer(At(1, 0.0));
  printer(At(2, 1.0));   // within 5 s of wall time: skipped
  printer(At(50, 6.0));
  printer(At(51, 6.5, true));
  const std::string text = out.str();
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 3);
  EXPECT_EQ(text.find('\r'), std::string::npos);
}

TEST(ProgressPrinter, TerminalOutputRewritesOneLine) {
  std::ostringstream out;
  ProgressPrinter printer(out, true);
  printer(At(1, 0.0));
  printer(At(2, 0.5));
  printer(At(3, 0.6, true));
  const std::string text = out.str();
  EXPECT_EQ(std::count(text.begin(), text.end(), '\r'), 3);
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 1);
}

}  // namespace
}  // namespace overwatch::mission

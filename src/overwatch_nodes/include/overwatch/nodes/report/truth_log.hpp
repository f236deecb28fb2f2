#pragma once
// The world process's ground-truth track, for the deployment's report and pictures: a CSV file
// with a header line and one row per robot per sample,
//   t_s,robot,x_m,y_m,yaw_rad,linear_mps,angular_radps,distance_m,collisions
// in sim seconds, world frame (REP-103), metres, radians.
#include <fstream>
#include <string>
#include <vector>

#include "overwatch/nodes/world/protocol.hpp"

namespace overwatch::nodes::report {

struct TruthRow {
  double t_s = 0;
  std::string robot;
  world::Truth truth;
};

// Appends rows as they come; flushes on destruction. Throws std::runtime_error when the file
// cannot be opened.
class TruthLogWriter {
 public:
  explicit TruthLogWriter(const std::string& path);
  void Add(const TruthRow& row);
  void Flush() { out_.flush(); }

 private:
  std::ofstream out_;
};

// Reads a whole log. Throws std::runtime_error naming the file and line of a malformed row.
std::vector<TruthRow> ReadTruthLog(const std::string& path);

}  // namespace overwatch::nodes::report

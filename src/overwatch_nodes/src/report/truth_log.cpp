#include "overwatch/nodes/report/truth_log.hpp"

#include <iomanip>
#include <sstream>
#include <stdexcept>

namespace overwatch::nodes::report {
namespace {

constexpr const char* kHeader =
    "t_s,robot,x_m,y_m,yaw_rad,linear_mps,angular_radps,distance_m,collisions";

TruthRow ParseRow(const std::string& line) {
  std::istringstream in(line);
  TruthRow row;
  std::string field;
  auto next = [&]() -> std::string {
    if (!std::getline(in, field, ',')) throw std::invalid_argument("too few fields");
    return field;
  };
  row.t_s = std::stod(next());
  row.robot = next();
  if (row.robot.empty()) throw std::invalid_argument("empty robot");
  row.truth.pose.x_m = std::stod(next());
  row.truth.pose.y_m = std::stod(next());
  row.truth.pose.yaw_rad = std::stod(next());
  row.truth.velocity.linear_mps = std::stod(next());
  row.truth.velocity.angular_radps = std::stod(next());
  row.truth.distance_m = std::stod(next());
  row.truth.collisions = std::stoi(next());
  if (std::getline(in, field, ',')) throw std::invalid_argument("too many fields");
  return row;
}

}  // namespace

TruthLogWriter::TruthLogWriter(const std::string& path) : out_(path) {
  if (!out_) throw std::runtime_error("cannot write truth log '" + path + "'");
  out_ << kHeader << '\n' << std::setprecision(9);
}

void TruthLogWriter::Add(const TruthRow& row) {
  const world::Truth& t = row.truth;
  out_ << row.t_s << ',' << row.robot << ',' << t.pose.x_m << ',' << t.pose.y_m << ','
       << t.pose.yaw_rad << ',' << t.velocity.linear_mps << ',' << t.velocity.angular_radps << ','
       << t.distance_m << ',' << t.collisions << '\n';
}

std::vector<TruthRow> ReadTruthLog(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read truth log '" + path + "'");
  std::string line;
  if (!std::getline(in, line) || line != kHeader) {
    throw std::runtime_error(path + ":1: not a truth log (header)");
  }
  std::vector<TruthRow> rows;
  for (int number = 2; std::getline(in, line); ++number) {
    if (line.empty()) continue;
    try {
      rows.push_back(ParseRow(line));
    } catch (const std::exception& e) {
      throw std::runtime_error(path + ":" + std::to_string(number) + ": " + e.what());
    }
  }
  return rows;
}

}  // namespace overwatch::nodes::report

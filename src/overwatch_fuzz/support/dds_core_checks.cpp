#include "dds_core_checks.hpp"

#include <climits>
#include <cmath>
#include <cstring>
#include <string>

#include "fuzz_check.hpp"
#include "overwatch/core/map/shared_map.hpp"
#include "overwatch/core/protocol/robot_message.hpp"
#include "overwatch/dds/conversions.hpp"
#include "overwatch/robot/robot_config.hpp"

namespace overwatch::fuzz {
namespace {

// The same number, NaN included (a conversion must not invent or lose a NaN).
bool Same(double a, double b) { return (std::isnan(a) && std::isnan(b)) || a == b; }

// The core's consumer of reports, with a small grid (the footprints are clipped to it) and the
// shipped robot's sonar ring (config/robots/atrv_jr.yaml), as the map server builds it.
map::SharedMap SmallMap() {
  static const robot::RobotConfig robot =
      robot::LoadRobotConfig(OVERWATCH_FUZZ_ROBOTS_DIR "/atrv_jr.yaml");
  map::SharedMapOptions o;
  o.sonar = map::SonarModel::Of(robot.sonar);
  o.grid.width_cells = 80;
  o.grid.height_cells = 80;
  o.grid.resolution_m = 0.25;
  return map::SharedMap(o);
}

}  // namespace

void CheckStamp(const msgs::Time& t) {
  const std::int64_t ns = dds::ToNanoseconds(t);
  if (t.nanosec < 1'000'000'000u) {
    const msgs::Time back = dds::ToTime(ns);
    OW_FUZZ_CHECK(back == t, std::to_string(t.sec) + " s " + std::to_string(t.nanosec) + " ns");
  }
}

void CheckToCore(const msgs::Image& image) {
  CheckStamp(image.header.stamp);
  const int channels = image.encoding == "mono8" ? 1
                       : image.encoding == "rgb8" || image.encoding == "bgr8" ? 3 : 0;
  const bool convertible =
      channels != 0 && image.width <= INT_MAX && image.height <= INT_MAX &&
      image.step >= static_cast<std::uint64_t>(image.width) * channels &&
      image.data.size() >= static_cast<std::uint64_t>(image.step) * image.height;
  std::optional<cv::Mat> rgb;
  try {
    rgb = dds::ToRgbMat(image);
  } catch (const std::exception& e) {
    Fail(std::string("ToRgbMat threw: ") + e.what());
  }
  const std::string what = image.encoding + " " + std::to_string(image.width) + "x" +
                           std::to_string(image.height) + " step " + std::to_string(image.step) +
                           ", " + std::to_string(image.data.size()) + " bytes";
  OW_FUZZ_CHECK(rgb.has_value() == convertible, what);
  if (!rgb) return;
  OW_FUZZ_CHECK(rgb->type() == CV_8UC3 && rgb->cols == static_cast<int>(image.width) &&
                    rgb->rows == static_cast<int>(image.height),
                what);
  if (rgb->empty()) return;
  // The last pixel of the last row, read from the message as its encoding says.
  const std::size_t r = image.height - 1;
  const std::size_t c = image.width - 1;
  const std::uint8_t* p = image.data.data() + r * image.step + c * channels;
  const cv::Vec3b got = rgb->at<cv::Vec3b>(static_cast<int>(r), static_cast<int>(c));
  const cv::Vec3b want = channels == 1              ? cv::Vec3b(p[0], p[0], p[0])
                         : image.encoding == "rgb8" ? cv::Vec3b(p[0], p[1], p[2])
                                                    : cv::Vec3b(p[2], p[1], p[0]);
  OW_FUZZ_CHECK(got == want, what);
}

void CheckToCore(const msgs::OccupancyGrid& grid) {
  CheckStamp(grid.header.stamp);
  const std::uint64_t cells = static_cast<std::uint64_t>(grid.info.width) * grid.info.height;
  const bool convertible =
      grid.info.width <= INT_MAX && grid.info.height <= INT_MAX && grid.data.size() == cells;
  std::optional<cv::Mat> mat;
  try {
    mat = dds::ToGridMat(grid);
  } catch (const std::exception& e) {
    Fail(std::string("ToGridMat threw: ") + e.what());
  }
  const std::string what = std::to_string(grid.info.width) + "x" +
                           std::to_string(grid.info.height) + ", " +
                           std::to_string(grid.data.size()) + " cells";
  OW_FUZZ_CHECK(mat.has_value() == convertible, what);
  if (!mat) return;
  OW_FUZZ_CHECK(mat->type() == CV_8SC1 && mat->cols == static_cast<int>(grid.info.width) &&
                    mat->rows == static_cast<int>(grid.info.height) && mat->isContinuous(),
                what);
  OW_FUZZ_CHECK(cells == 0 || std::memcmp(mat->data, grid.data.data(), cells) == 0, what);
}

void CheckToCore(const msgs::LaserScan& scan) {
  CheckStamp(scan.header.stamp);
  const robot::LadarScan core = dds::ToCore(scan);
  OW_FUZZ_CHECK(Same(core.angle_min_rad, scan.angle_min) &&
                    Same(core.angle_increment_rad, scan.angle_increment) &&
                    Same(core.range_max_m, scan.range_max) &&
                    core.ranges_m.size() == scan.ranges.size(),
                "LaserScan");
  for (std::size_t i = 0; i < scan.ranges.size(); ++i) {
    OW_FUZZ_CHECK(Same(core.ranges_m[i], scan.ranges[i]), "range " + std::to_string(i));
  }
}

void CheckToCore(const msgs::SonarRing& ring) {
  CheckStamp(ring.header.stamp);
  const robot::SonarRing core = dds::ToCore(ring);
  for (std::size_t i = 0; i < core.size(); ++i) {
    OW_FUZZ_CHECK(Same(core[i], ring.ranges[i]), "sonar " + std::to_string(i));
  }
}

void CheckToCore(const msgs::Odometry& odometry) {
  CheckStamp(odometry.header.stamp);
  const Odometry2D core = dds::ToCore(odometry);
  const msgs::Pose& pose = odometry.pose.pose;
  OW_FUZZ_CHECK(Same(core.pose.x_m, pose.position.x) && Same(core.pose.y_m, pose.position.y),
                "position");
  const msgs::Quaternion& q = pose.orientation;
  const double norm = std::sqrt(q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w);
  // A finite orientation near unit length has a finite yaw in [-pi, pi].
  if (std::isfinite(norm) && norm > 0.5 && norm < 2) {
    OW_FUZZ_CHECK(std::isfinite(core.pose.yaw_rad) && std::abs(core.pose.yaw_rad) <= M_PI,
                  std::to_string(core.pose.yaw_rad));
  }
  const msgs::Twist& twist = odometry.twist.twist;
  OW_FUZZ_CHECK(Same(core.velocity.linear_mps, twist.linear.x) &&
                    Same(core.velocity.angular_radps, twist.angular.z),
                "twist");
}

void CheckToCore(const msgs::Twist& twist) {
  const Twist2D core = dds::ToCore(twist);
  OW_FUZZ_CHECK(Same(core.linear_mps, twist.linear.x) && Same(core.angular_radps, twist.angular.z),
                "twist");
}

void CheckToCore(const msgs::PositionReport& report) {
  CheckStamp(report.header.stamp);
  const std::optional<map::PositionReport> core = dds::ToCore(report);
  const std::optional<map::PositionSource> source = dds::ToPositionSource(report.source);
  OW_FUZZ_CHECK(core.has_value() == source.has_value(), "source " + std::to_string(report.source));
  if (!core) return;
  OW_FUZZ_CHECK(core->robot == report.robot && core->source == *source &&
                    core->stamp_ns == dds::ToNanoseconds(report.header.stamp) &&
                    Same(core->pose.x_m, report.x) && Same(core->pose.y_m, report.y) &&
                    Same(core->pose.yaw_rad, report.yaw),
                "PositionReport");
  map::SharedMap shared = SmallMap();
  shared.Add(*core);  // its own checks: an empty robot or a non-finite pose is kInvalid
}

void CheckToCore(const msgs::ObstacleReport& report) {
  CheckStamp(report.header.stamp);
  const std::optional<dds::ObstacleReportVariant> core = dds::ToCore(report);
  namespace C = msgs::ObstacleReport_Constants;
  const bool known = report.sensor == C::SENSOR_SONAR || report.sensor == C::SENSOR_LADAR;
  OW_FUZZ_CHECK(core.has_value() == known, "sensor " + std::to_string(report.sensor));
  if (!core) return;
  map::SharedMap shared = SmallMap();
  // A position first, so that a report without a pose of its own is placed too.
  shared.Add(map::PositionReport{report.robot, map::PositionSource::kGps, 0, Pose2D{1, 2, 0.5}});
  if (const auto* sonar = std::get_if<map::SonarReport>(&*core)) {
    OW_FUZZ_CHECK(report.sensor == C::SENSOR_SONAR && sonar->robot == report.robot &&
                      sonar->pose.has_value() == report.has_pose,
                  "SonarReport");
    for (std::size_t i = 0; i < sonar->ranges_m.size(); ++i) {
      OW_FUZZ_CHECK(Same(sonar->ranges_m[i], report.sonar_ranges[i]), "sonar " + std::to_string(i));
    }
    shared.Add(*sonar);
  } else {
    const auto& ladar = std::get<map::LadarReport>(*core);
    OW_FUZZ_CHECK(report.sensor == C::SENSOR_LADAR && ladar.robot == report.robot &&
                      ladar.pose.has_value() == report.has_pose &&
                      ladar.scan.ranges_m.size() == report.scan.ranges.size(),
                  "LadarReport");
    shared.Add(ladar);
  }
}

void CheckToCore(const msgs::RobotMessage& message) {
  const protocol::RobotMessage core = dds::ToCore(message);
  OW_FUZZ_CHECK(core.sender == message.sender && core.text == message.text &&
                    core.stamp_ns == message.stamp_ns && core.number == message.number,
                "RobotMessage");
  protocol::ParseMessage(core.text);  // its own target checks what it returns
}

void CheckToCore(const msgs::Clock& clock) { CheckStamp(clock.clock); }
void CheckToCore(const msgs::CompassHeading& heading) { CheckStamp(heading.header.stamp); }
void CheckToCore(const msgs::PanTiltCommand& command) { CheckStamp(command.header.stamp); }
void CheckToCore(const msgs::PanTiltState& state) { CheckStamp(state.header.stamp); }

}  // namespace overwatch::fuzz

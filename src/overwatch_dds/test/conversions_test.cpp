// Message <-> core round trips (no DDS).
#include <cmath>
#include <random>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "overwatch/dds/conversions.hpp"

namespace overwatch::dds {
namespace {

constexpr double kPi = 3.14159265358979323846;

TEST(Conversions, TimeRoundTripsIncludingNegativeStamps) {
  for (std::int64_t ns : {0LL, 1LL, 999'999'999LL, 1'000'000'000LL, 1'234'567'890'123LL, -1LL,
                          -1'500'000'000LL}) {
    const msgs::Time t = ToTime(ns);
    EXPECT_LT(t.nanosec, 1'000'000'000u) << ns;
    EXPECT_EQ(ToNanoseconds(t), ns);
  }
  EXPECT_EQ(ToTime(-1).sec, -1);
  EXPECT_EQ(ToTime(-1).nanosec, 999'999'999u);
  EXPECT_EQ(ToNanoseconds(ToClock(42).clock), 42);
}

TEST(Conversions, Pose2DRoundTripsThroughAQuaternion) {
  for (double yaw : {0.0, 0.5, -0.5, 3.0, -3.0, kPi}) {
    const Pose2D pose{1.5, -2.25, yaw};
    const msgs::Pose msg = ToMsg(pose);
    EXPECT_NEAR(std::hypot(msg.orientation.z, msg.orientation.w), 1.0, 1e-12);
    const Pose2D back = ToCore(msg);
    EXPECT_DOUBLE_EQ(back.x_m, 1.5);
    EXPECT_DOUBLE_EQ(back.y_m, -2.25);
    EXPECT_NEAR(std::remainder(back.yaw_rad - yaw, 2 * kPi), 0.0, 1e-12) << yaw;
  }
}

TEST(Conversions, EigenRoundTrips) {
  const Eigen::Vector3d v(1, -2, 3.5);
  EXPECT_EQ(ToEigen(ToPointMsg(v)), v);
  EXPECT_EQ(ToEigen(ToVector3Msg(v)), v);
  const Eigen::Quaterniond q(Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized()));
  EXPECT_TRUE(ToEigen(ToQuaternionMsg(q)).isApprox(q));
  EXPECT_NEAR(QuaternionToYaw(YawToQuaternion(1.25)), 1.25, 1e-12);
}

TEST(Conversions, TwistUsesLinearXAndAngularZ) {
  const msgs::Twist msg = ToMsg(Twist2D{0.3, -0.2});
  EXPECT_EQ(msg.linear.x, 0.3);
  EXPECT_EQ(msg.angular.z, -0.2);
  EXPECT_EQ(msg.linear.y, 0.0);
  const Twist2D back = ToCore(msg);
  EXPECT_EQ(back.linear_mps, 0.3);
  EXPECT_EQ(back.angular_radps, -0.2);
}

TEST(Conversions, OdometryRoundTripsWithFrames) {
  const Odometry2D odom{Pose2D{3, 4, 0.7}, Twist2D{0.25, 0.1}};
  const msgs::Odometry msg = ToMsg(odom, MakeHeader(5'000'000'001, "r4/odom"), "r4/base_link");
  EXPECT_EQ(msg.header.frame_id, "r4/odom");
  EXPECT_EQ(msg.child_frame_id, "r4/base_link");
  EXPECT_EQ(ToNanoseconds(msg.header.stamp), 5'000'000'001);
  const Odometry2D back = ToCore(msg);
  EXPECT_DOUBLE_EQ(back.pose.x_m, 3);
  EXPECT_NEAR(back.pose.yaw_rad, 0.7, 1e-12);
  EXPECT_EQ(back.velocity.linear_mps, 0.25);
  EXPECT_EQ(back.velocity.angular_radps, 0.1);
}

cv::Mat RandomRgb(int rows, int cols, unsigned seed) {
  cv::Mat m(rows, cols, CV_8UC3);
  cv::RNG rng(seed);
  rng.fill(m, cv::RNG::UNIFORM, 0, 256);
  return m;
}

TEST(Conversions, ImageRoundTripsRgbPixelForPixel) {
  const cv::Mat rgb = RandomRgb(480, 640, 7);
  const msgs::Image msg = ToImageMsg(rgb, MakeHeader(1, "r4/camera_left"));
  EXPECT_EQ(msg.encoding, "rgb8");
  EXPECT_EQ(msg.step, 640u * 3);
  EXPECT_EQ(msg.data.size(), 640u * 480 * 3);
  const auto back = ToRgbMat(msg);
  ASSERT_TRUE(back.has_value());
  EXPECT_EQ(cv::norm(*back, rgb, cv::NORM_INF), 0.0);
}

TEST(Conversions, ImageFromANonContinuousRoiIsPacked) {
  const cv::Mat big = RandomRgb(100, 100, 8);
  const cv::Mat roi = big(cv::Rect(10, 20, 30, 40));
  ASSERT_FALSE(roi.isContinuous());
  const auto back = ToRgbMat(ToImageMsg(roi, {}));
  ASSERT_TRUE(back.has_value());
  EXPECT_EQ(cv::norm(*back, roi, cv::NORM_INF), 0.0);
}

TEST(Conversions, Bgr8AndMono8BecomeRgb) {
  const cv::Mat rgb = RandomRgb(4, 5, 9);
  msgs::Image bgr = ToImageMsg(rgb, {});
  cv::Mat bgr_mat;
  cv::cvtColor(rgb, bgr_mat, cv::COLOR_RGB2BGR);
  bgr.encoding = "bgr8";
  bgr.data.assign(bgr_mat.data, bgr_mat.data + bgr_mat.total() * 3);
  EXPECT_EQ(cv::norm(*ToRgbMat(bgr), rgb, cv::NORM_INF), 0.0);

  msgs::Image mono;
  mono.height = 2;
  mono.width = 3;
  mono.encoding = "mono8";
  mono.step = 3;
  mono.data = {1, 2, 3, 4, 5, 6};
  const auto mono_rgb = ToRgbMat(mono);
  ASSERT_TRUE(mono_rgb.has_value());
  EXPECT_EQ(mono_rgb->at<cv::Vec3b>(1, 2), cv::Vec3b(6, 6, 6));
}

TEST(Conversions, BadImagesGiveNulloptOrThrow) {
  msgs::Image msg = ToImageMsg(RandomRgb(4, 4, 1), {});
  msgs::Image short_data = msg;
  short_data.data.pop_back();
  EXPECT_FALSE(ToRgbMat(short_data).has_value());
  msgs::Image small_step = msg;
  small_step.step = 11;
  EXPECT_FALSE(ToRgbMat(small_step).has_value());
  msgs::Image yuv = msg;
  yuv.encoding = "yuv422";
  EXPECT_FALSE(ToRgbMat(yuv).has_value());
  EXPECT_THROW(ToImageMsg(cv::Mat(4, 4, CV_8UC1), {}), std::invalid_argument);
}

TEST(Conversions, SonarRingRoundTripsWithLayoutLimits) {
  robot::SonarRing ranges{};
  for (std::size_t i = 0; i < ranges.size(); ++i) ranges[i] = 0.25 * static_cast<double>(i);
  ranges[3] = std::numeric_limits<double>::infinity();
  robot::SonarLayout layout;  // only the cone and the echo interval reach the message
  layout.beam_width_rad = 0.4363;
  layout.min_range_m = 0.15;
  layout.max_range_m = 5.0;
  const msgs::SonarRing msg = ToMsg(ranges, layout, MakeHeader(0, "r4/base_link"));
  EXPECT_FLOAT_EQ(msg.max_range, 5.0f);
  EXPECT_FLOAT_EQ(msg.min_range, 0.15f);
  EXPECT_FLOAT_EQ(msg.field_of_view, 0.4363f);
  const robot::SonarRing back = ToCore(msg);
  for (std::size_t i = 0; i < ranges.size(); ++i) EXPECT_EQ(back[i], ranges[i]) << i;
}

TEST(Conversions, LadarScanRoundTrips) {
  const robot::LadarScan scan{-1.5, 0.01, 8.0, {1.0f, 2.5f, INFINITY, 0.5f}};
  const msgs::LaserScan msg = ToMsg(scan, {});
  EXPECT_NEAR(msg.angle_max, -1.5 + 3 * 0.01, 1e-6);
  const robot::LadarScan back = ToCore(msg);
  EXPECT_NEAR(back.angle_min_rad, -1.5, 1e-6);
  EXPECT_NEAR(back.angle_increment_rad, 0.01, 1e-6);
  EXPECT_EQ(back.range_max_m, 8.0);
  EXPECT_EQ(back.ranges_m, scan.ranges_m);
}

TEST(Conversions, RobotMessageRoundTripsAndEnforcesTheBounds) {
  const protocol::RobotMessage m{"r4", "BEARING 12.50", 123'456'789, 7};
  const protocol::RobotMessage back = ToCore(ToMsg(m));
  EXPECT_EQ(back.sender, m.sender);
  EXPECT_EQ(back.text, m.text);
  EXPECT_EQ(back.stamp_ns, m.stamp_ns);
  EXPECT_EQ(back.number, m.number);
  EXPECT_NO_THROW(ToMsg(protocol::RobotMessage{"r4", std::string(80, 'x'), 0, 1}));
  EXPECT_THROW(ToMsg(protocol::RobotMessage{"r4", std::string(81, 'x'), 0, 1}),
               std::invalid_argument);
  EXPECT_THROW(ToMsg(protocol::RobotMessage{std::string(33, 'r'), "READY", 0, 1}),
               std::invalid_argument);
}

TEST(Conversions, OccupancyGridRoundTripsRowMajorFromTheOrigin) {
  cv::Mat cells(3, 4, CV_8SC1);
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 4; ++c) cells.at<std::int8_t>(r, c) = static_cast<std::int8_t>(r * 10 + c - 1);
  }
  const msgs::OccupancyGrid msg = ToOccupancyGridMsg(cells, 0.05f, Pose2D{-10, -5, 0}, {});
  EXPECT_EQ(msg.info.width, 4u);
  EXPECT_EQ(msg.info.height, 3u);
  EXPECT_EQ(msg.data[1 + 2 * 4], 2 * 10 + 1 - 1);  // index = x + y * width
  EXPECT_EQ(msg.info.origin.position.x, -10);
  const auto back = ToGridMat(msg);
  ASSERT_TRUE(back.has_value());
  EXPECT_EQ(cv::countNonZero(*back != cells), 0);
  msgs::OccupancyGrid broken = msg;
  broken.data.pop_back();
  EXPECT_FALSE(ToGridMat(broken).has_value());
}

// Found by the dds_wire fuzz target: a side over INT_MAX with no cells (or bytes) made a
// cv::Mat with a negative side instead of nullopt.
TEST(Conversions, SidesOverIntMaxGiveNullopt) {
  msgs::OccupancyGrid grid;
  grid.info.width = 0x80000000u;
  grid.info.height = 0;
  EXPECT_FALSE(ToGridMat(grid).has_value());
  grid.info.width = 0;
  grid.info.height = 0x80000000u;
  EXPECT_FALSE(ToGridMat(grid).has_value());
  msgs::Image image;
  image.encoding = "mono8";
  image.width = 0x80000000u;
  image.step = 0x80000000u;
  EXPECT_FALSE(ToRgbMat(image).has_value());
  image.width = 0;
  image.step = 0;
  image.height = 0x80000000u;
  EXPECT_FALSE(ToRgbMat(image).has_value());
}

// Found by the dds_wire fuzz target: an empty grid came back as a 0x0 matrix of another type,
// and an empty bgr8 or mono8 image threw (cvtColor of an empty input).
TEST(Conversions, EmptyGridsAndImagesKeepTheirTypeAndSize) {
  msgs::OccupancyGrid grid;
  grid.info.width = 5;
  const auto cells = ToGridMat(grid);
  ASSERT_TRUE(cells.has_value());
  EXPECT_EQ(cells->type(), CV_8SC1);
  EXPECT_EQ(cells->cols, 5);
  EXPECT_EQ(cells->rows, 0);
  for (const char* encoding : {"rgb8", "bgr8", "mono8"}) {
    msgs::Image image;
    image.encoding = encoding;
    image.height = 3;
    const auto rgb = ToRgbMat(image);
    ASSERT_TRUE(rgb.has_value()) << encoding;
    EXPECT_EQ(rgb->type(), CV_8UC3) << encoding;
    EXPECT_EQ(rgb->rows, 3) << encoding;
    EXPECT_EQ(rgb->cols, 0) << encoding;
  }
}

}  // namespace
}  // namespace overwatch::dds

namespace overwatch::dds {
namespace {

TEST(MapConversions, PositionSourcesMapOneToOneOntoTableA1Numbers) {
  EXPECT_EQ(ToReportSource(map::PositionSource::kOdometry), 167);
  EXPECT_EQ(ToReportSource(map::PositionSource::kGps), 267);
  EXPECT_EQ(ToReportSource(map::PositionSource::kInu), 367);
  EXPECT_EQ(ToReportSource(map::PositionSource::kCompass), 467);
  for (auto s : {map::PositionSource::kOdometry, map::PositionSource::kGps,
                 map::PositionSource::kInu, map::PositionSource::kCompass}) {
    EXPECT_EQ(ToPositionSource(ToReportSource(s)), s);
  }
  EXPECT_FALSE(ToPositionSource(168).has_value());
}

TEST(MapConversions, PositionReportRoundTrips) {
  const map::PositionReport report{"r5", map::PositionSource::kGps, 7'000'000'123,
                                   Pose2D{1, 2, 0.5}};
  const msgs::PositionReport msg = ToMsg(report);
  EXPECT_EQ(msg.header.frame_id, "map");
  const auto back = ToCore(msg);
  ASSERT_TRUE(back.has_value());
  EXPECT_EQ(back->robot, "r5");
  EXPECT_EQ(back->source, map::PositionSource::kGps);
  EXPECT_EQ(back->stamp_ns, 7'000'000'123);
  EXPECT_EQ(back->pose.y_m, 2);
  msgs::PositionReport unknown = msg;
  unknown.source = 1;
  EXPECT_FALSE(ToCore(unknown).has_value());
}

TEST(MapConversions, SonarObstacleReportRoundTripsWithAndWithoutPose) {
  map::SonarReport sonar{"r4", 42, Pose2D{3, -1, 1.0}, {}};
  for (std::size_t i = 0; i < sonar.ranges_m.size(); ++i) sonar.ranges_m[i] = 0.5 + 0.25 * i;
  const msgs::ObstacleReport msg = ToMsg(sonar, map::PositionSource::kInu);
  EXPECT_EQ(msg.source, msgs::ReportSource_Constants::INU);
  EXPECT_TRUE(msg.has_pose);
  const auto back = ToCore(msg);
  ASSERT_TRUE(back.has_value());
  const auto& s = std::get<map::SonarReport>(*back);
  EXPECT_EQ(s.ranges_m, sonar.ranges_m);
  ASSERT_TRUE(s.pose.has_value());
  EXPECT_EQ(s.pose->x_m, 3);
  sonar.pose.reset();
  EXPECT_FALSE(std::get<map::SonarReport>(*ToCore(ToMsg(sonar, map::PositionSource::kOdometry)))
                   .pose.has_value());
}

TEST(MapConversions, LadarObstacleReportRoundTripsAndUnknownSensorIsNullopt) {
  const map::LadarReport ladar{"r4", 9, std::nullopt, robot::LadarScan{-1, 0.5, 8, {1, 2, 3, 4, 5}}};
  msgs::ObstacleReport msg = ToMsg(ladar, map::PositionSource::kOdometry);
  EXPECT_EQ(msg.sensor, msgs::ObstacleReport_Constants::SENSOR_LADAR);
  const auto back = ToCore(msg);
  ASSERT_TRUE(back.has_value());
  EXPECT_EQ(std::get<map::LadarReport>(*back).scan.ranges_m, ladar.scan.ranges_m);
  msg.sensor = 9;
  EXPECT_FALSE(ToCore(msg).has_value());
}

}  // namespace
}  // namespace overwatch::dds

#include "test_support.hpp"

namespace overwatch::dds::test {

namespace {

double Real(std::mt19937& rng) { return std::uniform_real_distribution<double>(-10, 10)(rng); }
float RealF(std::mt19937& rng) { return static_cast<float>(Real(rng)); }
std::uint32_t Int(std::mt19937& rng, std::uint32_t max) {
  return std::uniform_int_distribution<std::uint32_t>(0, max)(rng);
}

std::string Text(std::mt19937& rng, std::size_t length) {
  std::string s(length, ' ');
  for (auto& c : s) c = static_cast<char>('a' + Int(rng, 25));
  return s;
}

msgs::Header Header(std::mt19937& rng) {
  return msgs::Header{msgs::Time{static_cast<std::int32_t>(Int(rng, 1'000'000)), Int(rng, 999'999'999)},
                      "r4/" + Text(rng, 8)};
}

msgs::Pose Pose(std::mt19937& rng) {
  return msgs::Pose{msgs::Point{Real(rng), Real(rng), Real(rng)},
                    msgs::Quaternion{Real(rng), Real(rng), Real(rng), Real(rng)}};
}

msgs::Twist Twist(std::mt19937& rng) {
  return msgs::Twist{msgs::Vector3{Real(rng), Real(rng), Real(rng)},
                     msgs::Vector3{Real(rng), Real(rng), Real(rng)}};
}

msgs::Covariance6 Covariance(std::mt19937& rng) {
  msgs::Covariance6 c{};
  for (auto& v : c) v = Real(rng);
  return c;
}

std::vector<float> Floats(std::mt19937& rng, std::size_t n) {
  std::vector<float> v(n);
  for (auto& x : v) x = RealF(rng);
  return v;
}

}  // namespace

std::string ConfigFile(Vendor vendor) {
  const std::string dir = OVERWATCH_DDS_TEST_CONFIG_DIR;
  switch (vendor) {
    case Vendor::kFastDds: return dir + "/fastdds_loopback.xml";
    case Vendor::kCycloneDds: return dir + "/cyclonedds_loopback.xml";
  }
  return {};
}

ParticipantOptions Options(Vendor vendor, int domain_id, const std::string& name) {
  ParticipantOptions options;
  options.vendor = vendor;
  options.domain_id = domain_id;
  options.name = name;
  options.config_file = ConfigFile(vendor);
  return options;
}

msgs::Image MakeImage(std::mt19937& rng, std::uint32_t width, std::uint32_t height) {
  msgs::Image image;
  image.header = Header(rng);
  image.width = width;
  image.height = height;
  image.encoding = "rgb8";
  image.step = 3 * width;
  image.data.resize(static_cast<std::size_t>(image.step) * height);
  for (auto& b : image.data) b = static_cast<std::uint8_t>(Int(rng, 255));
  return image;
}

template <>
msgs::Image MakeSample<msgs::Image>(std::mt19937& rng) {
  return MakeImage(rng, 32, 24);
}

template <>
msgs::LaserScan MakeSample<msgs::LaserScan>(std::mt19937& rng) {
  return msgs::LaserScan{Header(rng), RealF(rng), RealF(rng), RealF(rng), RealF(rng), RealF(rng),
                         RealF(rng),  RealF(rng), Floats(rng, 181), Floats(rng, 7)};
}

template <>
msgs::Odometry MakeSample<msgs::Odometry>(std::mt19937& rng) {
  return msgs::Odometry{Header(rng), "r4/base_link", {Pose(rng), Covariance(rng)},
                        {Twist(rng), Covariance(rng)}};
}

template <>
msgs::OccupancyGrid MakeSample<msgs::OccupancyGrid>(std::mt19937& rng) {
  msgs::OccupancyGrid grid{Header(rng), {{3, 4}, 0.05f, 40, 30, Pose(rng)}, {}};
  grid.data.resize(40 * 30);
  for (auto& c : grid.data) c = static_cast<std::int8_t>(static_cast<int>(Int(rng, 101)) - 1);
  return grid;
}

template <>
msgs::Clock MakeSample<msgs::Clock>(std::mt19937& rng) {
  return msgs::Clock{Header(rng).stamp};
}

template <>
msgs::Twist MakeSample<msgs::Twist>(std::mt19937& rng) {
  return Twist(rng);
}

template <>
msgs::RobotMessage MakeSample<msgs::RobotMessage>(std::mt19937& rng) {
  return msgs::RobotMessage{"r" + std::to_string(Int(rng, 9)), "BEARING " + Text(rng, 72),
                            static_cast<std::int64_t>(Int(rng, 1u << 31)) * 1000, Int(rng, 1000)};
}

template <>
msgs::SonarRing MakeSample<msgs::SonarRing>(std::mt19937& rng) {
  msgs::SonarRing ring{Header(rng), 0.4363f, 0.15f, 5.0f, {}};
  for (auto& r : ring.ranges) r = RealF(rng);
  return ring;
}

template <>
msgs::CompassHeading MakeSample<msgs::CompassHeading>(std::mt19937& rng) {
  return msgs::CompassHeading{Header(rng), Real(rng), Real(rng)};
}

template <>
msgs::PanTiltState MakeSample<msgs::PanTiltState>(std::mt19937& rng) {
  return msgs::PanTiltState{Header(rng), Real(rng), Real(rng), Int(rng, 1) == 1};
}

template <>
msgs::PanTiltCommand MakeSample<msgs::PanTiltCommand>(std::mt19937& rng) {
  return msgs::PanTiltCommand{Header(rng), Real(rng), Real(rng)};
}

template <>
msgs::PositionReport MakeSample<msgs::PositionReport>(std::mt19937& rng) {
  return msgs::PositionReport{Header(rng), "r5", msgs::ReportSource::kGps,
                              Real(rng),   Real(rng), Real(rng)};
}

template <>
msgs::ObstacleReport MakeSample<msgs::ObstacleReport>(std::mt19937& rng) {
  msgs::ObstacleReport report;
  report.header = Header(rng);
  report.robot = "r4";
  report.has_pose = true;
  report.source = msgs::ReportSource::kInu;
  report.x = Real(rng);
  report.y = Real(rng);
  report.yaw = Real(rng);
  report.sensor = msgs::ObstacleSensor::kLadar;
  for (auto& r : report.sonar_ranges) r = RealF(rng);
  report.scan = MakeSample<msgs::LaserScan>(rng);
  return report;
}

}  // namespace overwatch::dds::test

// Writes the seed files of the dds_wire corpus (docs/fuzzing.md) into DIR: for every topic
// type, one sample from the generated FillSample as each vendor writes it (type byte, then the
// payload), and the cases the target is about, as Fast DDS writes them: images in each
// encoding with true and lying sizes, grids whose size disagrees with their cells, LADAR and
// sonar ranges with NaN and infinities, reports with unknown sources and sensors.
// Usage: dds_seeds DIR
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <random>
#include <string>
#include <tuple>
#include <utility>

#include "dds_codec.hpp"
#include "overwatch/msgs/samples.hpp"

namespace {

using namespace overwatch;
namespace fs = std::filesystem;
using Topics = msgs::TopicTypes<std::tuple>;

template <class T, std::size_t I = 0>
constexpr std::uint8_t IndexOf() {
  if constexpr (std::is_same_v<std::tuple_element_t<I, Topics>, T>) {
    return I;
  } else {
    return IndexOf<T, I + 1>();
  }
}

void Spit(const fs::path& p, std::uint8_t type, const fuzz::Payload& payload) {
  std::ofstream out(p, std::ios::binary);
  out.put(static_cast<char>(type));
  out.write(reinterpret_cast<const char*>(payload.data()),
            static_cast<std::streamsize>(payload.size()));
}

template <class T>
void Write(const fs::path& dir, const std::string& name, const T& sample) {
  Spit(dir / (name + "_fastdds"), IndexOf<T>(), fuzz::fastdds::Encode(sample));
  Spit(dir / (name + "_cyclone"), IndexOf<T>(), fuzz::cyclone::Encode(sample));
}

template <std::size_t... I>
void EveryType(const fs::path& dir, std::mt19937& rng, std::index_sequence<I...>) {
  (
      [&] {
        std::tuple_element_t<I, Topics> sample;
        msgs::FillSample(rng, sample);
        Write(dir, "type" + std::to_string(I), sample);
      }(),
      ...);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: dds_seeds DIR\n";
    return 2;
  }
  const fs::path dir = argv[1];
  fs::create_directories(dir);
  std::mt19937 rng(13);
  EveryType(dir, rng, std::make_index_sequence<std::tuple_size_v<Topics>>());

  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  msgs::Image image;
  image.width = 4;
  image.height = 3;
  for (const char* encoding : {"rgb8", "bgr8", "mono8", "yuv422"}) {
    image.encoding = encoding;
    image.step = image.encoding == "mono8" ? 4 : 12;
    image.data.assign(image.step * image.height, 7);
    Write(dir, std::string("image_") + encoding, image);
  }
  image.encoding = "rgb8";
  image.width = 0x80000000u;  // lying: more than an int
  image.height = 0;
  image.step = 0xffffffffu;
  Write(dir, "image_wide", image);
  image.width = 4;
  image.height = 1000;  // lying: more rows than bytes
  Write(dir, "image_tall", image);

  msgs::OccupancyGrid grid;
  grid.info.width = 3;
  grid.info.height = 2;
  grid.data = {-1, 0, 100, 50, 0, -1};
  Write(dir, "grid", grid);
  grid.info.width = 0x80000000u;
  grid.info.height = 0;
  grid.data.clear();
  Write(dir, "grid_wide", grid);

  msgs::LaserScan scan;
  scan.angle_min = -1.5f;
  scan.angle_increment = 0.01f;
  scan.range_max = 8;
  scan.ranges = {1.0f, nan, inf, -inf, -1.0f, 0.0f, 9.0f};
  Write(dir, "scan_nan", scan);
  msgs::SonarRing ring;
  for (std::size_t i = 0; i < ring.ranges.size(); ++i) ring.ranges[i] = i % 2 ? nan : inf;
  Write(dir, "sonar_nan", ring);

  msgs::ObstacleReport report;
  report.robot = "r4";
  report.has_pose = true;
  report.source = 1;
  report.x = std::nan("");
  report.sensor = msgs::ObstacleReport_Constants::SENSOR_LADAR;
  report.scan = scan;
  Write(dir, "obstacle_ladar_nan", report);
  report.sensor = msgs::ObstacleReport_Constants::SENSOR_SONAR;
  report.has_pose = false;
  for (std::size_t i = 0; i < report.sonar_ranges.size(); ++i) report.sonar_ranges[i] = 1.0f + i;
  Write(dir, "obstacle_sonar", report);
  report.sensor = 9;
  Write(dir, "obstacle_unknown_sensor", report);
  msgs::PositionReport position;
  position.robot = "r5";
  position.source = 77;
  Write(dir, "position_unknown_source", position);
  position.source = 2;
  position.yaw = std::numeric_limits<double>::infinity();
  Write(dir, "position_inf", position);
  return 0;
}

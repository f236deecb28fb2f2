// Image, sonar, compass, LADAR, robot message and occupancy grid conversions (conversions.hpp).
#include <climits>
#include <cstring>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

#include "overwatch/dds/conversions.hpp"

namespace overwatch::dds {

namespace {

// Copies a CV_8UCn matrix row by row into a tightly packed buffer (step = cols * n).
template <class E>
std::vector<E> Packed(const cv::Mat& m) {
  const std::size_t row_bytes = static_cast<std::size_t>(m.cols) * m.elemSize();
  std::vector<E> out(row_bytes * static_cast<std::size_t>(m.rows) / sizeof(E));
  auto* dst = reinterpret_cast<std::uint8_t*>(out.data());
  for (int r = 0; r < m.rows; ++r) std::memcpy(dst + r * row_bytes, m.ptr(r), row_bytes);
  return out;
}

// A width or height from the wire that a cv::Mat can have (found by fuzzing: 2^31 x 0 became
// a matrix with a negative width).
bool FitsMat(std::uint32_t side) { return side <= static_cast<std::uint32_t>(INT_MAX); }

int ChannelsOf(const std::string& encoding) {
  if (encoding == "rgb8" || encoding == "bgr8") return 3;
  if (encoding == "mono8") return 1;
  return 0;
}

}  // namespace

msgs::Image ToImageMsg(const cv::Mat& rgb, const msgs::Header& header) {
  if (rgb.type() != CV_8UC3) {
    throw std::invalid_argument("ToImageMsg: image must be CV_8UC3 RGB, got type " +
                                std::to_string(rgb.type()));
  }
  msgs::Image image;
  image.header = header;
  image.height = static_cast<std::uint32_t>(rgb.rows);
  image.width = static_cast<std::uint32_t>(rgb.cols);
  image.encoding = "rgb8";
  image.step = 3 * image.width;
  image.data = Packed<std::uint8_t>(rgb);
  return image;
}

std::optional<cv::Mat> ToRgbMat(const msgs::Image& image) {
  const int channels = ChannelsOf(image.encoding);
  const std::size_t min_step = static_cast<std::size_t>(image.width) * channels;
  if (channels == 0 || !FitsMat(image.width) || !FitsMat(image.height) || image.step < min_step ||
      image.data.size() < static_cast<std::size_t>(image.step) * image.height) {
    return std::nullopt;
  }
  // No pixels: an empty CV_8UC3 matrix of the message's size (found by fuzzing: clone() of an
  // empty view lost type and size, and cvtColor refuses an empty input with an exception).
  if (image.width == 0 || image.height == 0) {
    return cv::Mat(static_cast<int>(image.height), static_cast<int>(image.width), CV_8UC3);
  }
  // A view on the message's bytes, then one copy/convert into an owned RGB matrix.
  const cv::Mat view(static_cast<int>(image.height), static_cast<int>(image.width),
                     CV_8UC(channels), const_cast<std::uint8_t*>(image.data.data()), image.step);
  cv::Mat rgb;
  if (image.encoding == "rgb8") {
    rgb = view.clone();
  } else if (image.encoding == "bgr8") {
    cv::cvtColor(view, rgb, cv::COLOR_BGR2RGB);
  } else {
    cv::cvtColor(view, rgb, cv::COLOR_GRAY2RGB);
  }
  return rgb;
}

msgs::SonarRing ToMsg(const robot::SonarRing& ranges_m, const robot::SonarLayout& layout,
                      const msgs::Header& header) {
  msgs::SonarRing ring;
  ring.header = header;
  ring.field_of_view = static_cast<float>(layout.beam_width_rad);
  ring.min_range = static_cast<float>(layout.min_range_m);
  ring.max_range = static_cast<float>(layout.max_range_m);
  for (std::size_t i = 0; i < ranges_m.size(); ++i) ring.ranges[i] = static_cast<float>(ranges_m[i]);
  return ring;
}

robot::SonarRing ToCore(const msgs::SonarRing& ring) {
  robot::SonarRing ranges{};
  for (std::size_t i = 0; i < ranges.size(); ++i) ranges[i] = ring.ranges[i];
  return ranges;
}

msgs::CompassHeading ToCompassMsg(double yaw_rad, const msgs::Header& header, double variance) {
  return msgs::CompassHeading{header, yaw_rad, variance};
}

msgs::LaserScan ToMsg(const robot::LadarScan& scan, const msgs::Header& header) {
  msgs::LaserScan out;
  out.header = header;
  out.angle_min = static_cast<float>(scan.angle_min_rad);
  out.angle_increment = static_cast<float>(scan.angle_increment_rad);
  const double span = scan.ranges_m.empty() ? 0.0 : (scan.ranges_m.size() - 1.0);
  out.angle_max = static_cast<float>(scan.angle_min_rad + span * scan.angle_increment_rad);
  out.range_min = 0;
  out.range_max = static_cast<float>(scan.range_max_m);
  out.ranges = scan.ranges_m;
  return out;
}

robot::LadarScan ToCore(const msgs::LaserScan& scan) {
  return robot::LadarScan{scan.angle_min, scan.angle_increment, scan.range_max, scan.ranges};
}

msgs::RobotMessage ToMsg(const protocol::RobotMessage& message) {
  if (message.sender.size() > msgs::RobotMessage::kSenderMaxLength ||
      message.text.size() > msgs::RobotMessage::kTextMaxLength) {
    throw std::invalid_argument("RobotMessage from \"" + message.sender +
                                "\": sender must be at most 32 and text at most 80 characters");
  }
  return msgs::RobotMessage{message.sender, message.text, message.stamp_ns, message.number};
}

protocol::RobotMessage ToCore(const msgs::RobotMessage& message) {
  return protocol::RobotMessage{message.sender, message.text, message.stamp_ns, message.number};
}

msgs::OccupancyGrid ToOccupancyGridMsg(const cv::Mat& cells, float resolution_m,
                                       const Pose2D& origin, const msgs::Header& header) {
  if (cells.type() != CV_8SC1) {
    throw std::invalid_argument("ToOccupancyGridMsg: cells must be CV_8SC1, got type " +
                                std::to_string(cells.type()));
  }
  msgs::OccupancyGrid grid;
  grid.header = header;
  grid.info.map_load_time = header.stamp;
  grid.info.resolution = resolution_m;
  grid.info.width = static_cast<std::uint32_t>(cells.cols);
  grid.info.height = static_cast<std::uint32_t>(cells.rows);
  grid.info.origin = ToMsg(origin);
  grid.data = Packed<std::int8_t>(cells);
  return grid;
}

std::optional<cv::Mat> ToGridMat(const msgs::OccupancyGrid& grid) {
  const std::size_t cells = static_cast<std::size_t>(grid.info.width) * grid.info.height;
  if (!FitsMat(grid.info.width) || !FitsMat(grid.info.height) || grid.data.size() != cells) {
    return std::nullopt;
  }
  // Allocated, then copied: clone() of an empty view would lose the type and size.
  cv::Mat out(static_cast<int>(grid.info.height), static_cast<int>(grid.info.width), CV_8SC1);
  if (cells > 0) std::memcpy(out.data, grid.data.data(), cells);
  return out;
}

}  // namespace overwatch::dds

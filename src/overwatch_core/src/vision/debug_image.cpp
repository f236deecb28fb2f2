#include "overwatch/core/vision/debug_image.hpp"

#include <cmath>
#include <filesystem>
#include <iomanip>
#include <sstream>
#include <stdexcept>
#include <system_error>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "color_rules.hpp"
#include "overwatch/core/vision/detection.hpp"

namespace overwatch::vision {
namespace {

constexpr int kReferenceGridPx = 20;

void DrawGrid(cv::Mat& image) {
  const int step = ScalePx(kReferenceGridPx, image.size());
  for (int x = 0; x < image.cols; x += step) {
    cv::line(image, {x, 0}, {x, image.rows - 1}, kGridColor);
  }
  for (int y = 0; y < image.rows; y += step) {
    cv::line(image, {0, y}, {image.cols - 1, y}, kGridColor);
  }
}

void DrawColumn(cv::Mat& image, double x, const cv::Scalar& color) {
  if (!std::isfinite(x)) return;
  const long col = std::lround(x);
  if (col < 0 || col >= image.cols) return;
  const int c = static_cast<int>(col);
  cv::line(image, {c, 0}, {c, image.rows - 1}, color);
}

void DrawMarker(cv::Mat& image, cv::Point2d at, const cv::Scalar& color) {
  if (!std::isfinite(at.x) || !std::isfinite(at.y)) return;
  const cv::Point p(static_cast<int>(std::lround(at.x)), static_cast<int>(std::lround(at.y)));
  if (!cv::Rect(0, 0, image.cols, image.rows).contains(p)) return;
  const int half = ScalePx(1, image.size());
  cv::rectangle(image, cv::Rect(p.x - half, p.y - half, 2 * half + 1, 2 * half + 1), color,
                cv::FILLED);
}

void RequireNamePart(const std::string& part, const char* field) {
  if (part.empty() || part.find('/') != std::string::npos) {
    throw std::invalid_argument(std::string("DebugImageName.") + field + " = \"" + part +
                                "\": must be non-empty and contain no '/'");
  }
}

void RequireName(const DebugImageName& name) {
  RequireNamePart(name.robot, "robot");
  RequireNamePart(name.kind, "kind");
  if (name.camera < 0 || name.number < 0) {
    throw std::invalid_argument("DebugImageName: camera = " + std::to_string(name.camera) +
                                ", number = " + std::to_string(name.number) +
                                ": must be >= 0");
  }
}

void WriteOne(const std::string& path, const cv::Mat& bgr, const std::vector<int>& params) {
  bool ok = false;
  try {
    ok = cv::imwrite(path, bgr, params);
  } catch (const cv::Exception&) {
    ok = false;
  }
  if (!ok) throw std::runtime_error("WriteDebugImage: cannot write " + path);
}

}  // namespace

cv::Mat RenderWayPointImage(const cv::Mat& rgb, cv::Point2d whole, cv::Point2d best_bin,
                            double desired_x) {
  detail::RequireRgbImage(rgb, "RenderWayPointImage");
  cv::Mat out = rgb.clone();
  DrawGrid(out);
  DrawColumn(out, desired_x, kDesiredColor);
  DrawMarker(out, whole, kWholeEstimateColor);
  DrawMarker(out, best_bin, kBestBinColor);
  return out;
}

cv::Mat RenderYellowImage(const cv::Mat& rgb, int wall_x, int desired_wall_x, int lo_x, int hi_x,
                          const ColorOptions& color) {
  detail::RequireRgbImage(rgb, "RenderYellowImage");
  color.Validate();
  cv::Mat labels, yellow;
  detail::LabelImage(rgb, detail::MakeColorRules(color, color), labels);
  cv::bitwise_and(labels, cv::Scalar(detail::kYellowBit), yellow);
  cv::Mat out(rgb.size(), CV_8UC3, kNeutralPixelColor);
  out.setTo(kYellowPixelColor, yellow);
  DrawGrid(out);
  DrawColumn(out, lo_x, kRegionColor);
  DrawColumn(out, hi_x, kRegionColor);
  DrawColumn(out, desired_wall_x, kDesiredColor);
  DrawColumn(out, wall_x, kWallLineColor);
  return out;
}

std::string DebugImageName::Stem() const {
  std::ostringstream stem;
  stem << robot << "_cam" << camera << '_' << kind << '_' << std::setw(5) << std::setfill('0')
       << number;
  return stem.str();
}

std::vector<std::string> WriteDebugImage(const std::string& dir, const DebugImageName& name,
                                         const cv::Mat& rgb) {
  detail::RequireRgbImage(rgb, "WriteDebugImage");
  RequireName(name);
  std::error_code error;
  std::filesystem::create_directories(dir, error);
  if (error) {
    throw std::runtime_error("WriteDebugImage: cannot create " + dir + ": " + error.message());
  }
  cv::Mat bgr;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);  // imwrite expects BGR
  const std::filesystem::path stem = std::filesystem::path(dir) / name.Stem();
  const std::string ppm = stem.string() + ".ppm";
  const std::string png = stem.string() + ".png";
  WriteOne(ppm, bgr, {cv::IMWRITE_PXM_BINARY, 0});  // 0: ASCII, "P3"
  WriteOne(png, bgr, {});
  return {ppm, png};
}

}  // namespace overwatch::vision

#include "overwatch/core/map/map_legend.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

#include "overwatch/core/map/map_snapshot.hpp"

namespace overwatch::map {
namespace {

constexpr int kPanelWidth = 220;
constexpr int kMargin = 12;
constexpr int kLine = 22;  // px per legend row
constexpr double kFontScale = 0.45;
const cv::Scalar kInk(40, 40, 40);

void Text(cv::Mat& img, const std::string& s, cv::Point at) {
  cv::putText(img, s, at, cv::FONT_HERSHEY_SIMPLEX, kFontScale, kInk, 1, cv::LINE_AA);
}

// A swatch (filled square) and its label on row `row` of the panel starting at x0.
void Swatch(cv::Mat& img, int x0, int row, cv::Scalar colour, const std::string& label) {
  const int y = kMargin + row * kLine;
  cv::rectangle(img, cv::Rect(x0, y, 14, 14), colour, cv::FILLED);
  cv::rectangle(img, cv::Rect(x0, y, 14, 14), kInk, 1);
  Text(img, label, {x0 + 22, y + 12});
}

cv::Scalar Grey(int level) { return cv::Scalar(level, level, level); }

}  // namespace

cv::Mat AddMapLegend(const cv::Mat& map_rgb, const OccupancyGrid& grid,
                     const std::vector<RobotTrack>& tracks, int pixels_per_cell,
                     const std::string& caption, bool cover) {
  if (map_rgb.type() != CV_8UC3) throw std::invalid_argument("AddMapLegend: map_rgb must be CV_8UC3");
  if (pixels_per_cell < 1) throw std::invalid_argument("AddMapLegend: pixels_per_cell must be >= 1");
  // robots, 3 shades, scale, caption (+ 2 cover rows)
  const int rows = static_cast<int>(tracks.size()) + 7 + (cover ? 2 : 0);
  const int height = std::max(map_rgb.rows, 2 * kMargin + rows * kLine);
  cv::Mat out(height, map_rgb.cols + kPanelWidth, CV_8UC3, cv::Scalar(255, 255, 255));
  map_rgb.copyTo(out(cv::Rect(0, 0, map_rgb.cols, map_rgb.rows)));
  const int x0 = map_rgb.cols + kMargin;
  int row = 0;
  for (std::size_t i = 0; i < tracks.size(); ++i, ++row) {
    const cv::Vec3b c = TrackColour(i);
    Swatch(out, x0, row, cv::Scalar(c[0], c[1], c[2]), "robot " + tracks[i].robot + " track");
  }
  ++row;
  Swatch(out, x0, row++, cv::Scalar(kUnknownRgb[0], kUnknownRgb[1], kUnknownRgb[2]), "unknown");
  Swatch(out, x0, row++, Grey(255), "free");
  Swatch(out, x0, row++, Grey(0), "occupied");
  if (cover) {
    Swatch(out, x0, row++, cv::Scalar(kCoverRgb[0], kCoverRgb[1], kCoverRgb[2]), "cover (fused)");
    Text(out, "o  end cut: wall goes on", {x0 + 2, kMargin + (row++) * kLine + 12});
  }
  // 1 m at the map's scale.
  const int metre_px =
      std::max(1, static_cast<int>(std::lround(pixels_per_cell / grid.options().resolution_m)));
  const int y = kMargin + row * kLine + 7;
  cv::line(out, {x0, y}, {x0 + metre_px, y}, kInk, 2);
  for (int x : {x0, x0 + metre_px}) cv::line(out, {x, y - 5}, {x, y + 5}, kInk, 1);
  Text(out, "1 m", {x0 + metre_px + 8, y + 5});
  ++row;
  if (!caption.empty()) Text(out, caption, {x0, kMargin + row * kLine + 12});
  return out;
}

}  // namespace overwatch::map

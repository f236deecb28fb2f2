#include "synthetic_frames.hpp"

#include <cmath>

#include <opencv2/imgproc.hpp>

namespace overwatch::vision::testing {

cv::Vec3b Shade(const cv::Vec3b& base, double light) {
  return {cv::saturate_cast<std::uint8_t>(base[0] * light),
          cv::saturate_cast<std::uint8_t>(base[1] * light),
          cv::saturate_cast<std::uint8_t>(base[2] * light)};
}

cv::Mat ArenaBackground(cv::Size size, double light) {
  cv::Mat rgb(size, CV_8UC3, cv::Scalar::all(0));
  const int horizon = size.height / 2;
  FillRect(rgb, cv::Rect(0, 0, size.width, horizon), Shade(kWallGrey, light));
  FillRect(rgb, cv::Rect(0, horizon, size.width, size.height - horizon), Shade(kFloor, light));
  return rgb;
}

void DrawCheckerboard(cv::Mat& rgb, const cv::Rect& panel, int squares, double light) {
  const auto edge = [squares](int origin, int length, int i) {
    return origin + static_cast<int>(std::lround(static_cast<double>(i) * length / squares));
  };
  for (int j = 0; j < squares; ++j) {
    for (int i = 0; i < squares; ++i) {
      const cv::Rect square(cv::Point(edge(panel.x, panel.width, i), edge(panel.y, panel.height, j)),
                            cv::Point(edge(panel.x, panel.width, i + 1),
                                      edge(panel.y, panel.height, j + 1)));
      FillRect(rgb, square, Shade((i + j) % 2 == 0 ? kPanelRed : kPanelBlue, light));
    }
  }
}

void FillRect(cv::Mat& rgb, const cv::Rect& rect, const cv::Vec3b& colour) {
  cv::rectangle(rgb, rect, cv::Scalar(colour[0], colour[1], colour[2]), cv::FILLED);
}

void AddNoise(cv::Mat& rgb, double sigma, std::uint64_t seed) {
  cv::RNG rng(seed);
  cv::Mat noise(rgb.size(), CV_16SC3);
  rng.fill(noise, cv::RNG::NORMAL, 0.0, sigma);
  cv::Mat wide;
  rgb.convertTo(wide, CV_16SC3);
  wide += noise;
  wide.convertTo(rgb, CV_8UC3);  // saturating
}

cv::Mat ScaleBrightness(const cv::Mat& rgb, double gain) {
  cv::Mat out;
  rgb.convertTo(out, CV_8UC3, gain);
  return out;
}

cv::Point2d Centre(const cv::Rect& r) {
  return {r.x + (r.width - 1) / 2.0, r.y + (r.height - 1) / 2.0};
}

}  // namespace overwatch::vision::testing

// FindWayPoint's candidate rule against a brute-force evaluation of its cell contract: a red
// pixel is a candidate when the cells within radius_cells of its cell (clipped to the grid) hold
// at least min_support blue pixels, and vice versa. The images mix empty rows, colour only at
// the edges, sparse clusters and dense speckle, so that every shortcut of the cell sweep (rows
// without colour, spans of columns, the sliding window) is exercised.
#include <gtest/gtest.h>
#include <opencv2/core.hpp>

#include "overwatch/core/vision/waypoint.hpp"
#include "synthetic_frames.hpp"

namespace overwatch::vision {
namespace {

cv::Mat BruteForceCandidates(const cv::Mat& rgb, const WayPointOptions& options) {
  const ColorMasks masks = ClassifyImage(rgb, options.color);
  const int radius = ScalePx(options.checker_radius_px, rgb.size());
  const int support = ScaleCount(options.min_checker_support, rgb.size());
  int cell = 1;
  while (cell < 8 && cell * 2 <= radius / 3) cell *= 2;
  const int r = (radius + cell - 1) / cell;
  cv::Mat out(rgb.size(), CV_8UC1, cv::Scalar(0));
  for (int y = 0; y < rgb.rows; ++y) {
    for (int x = 0; x < rgb.cols; ++x) {
      const bool red = masks.red.at<std::uint8_t>(y, x) != 0;
      const bool blue = masks.blue.at<std::uint8_t>(y, x) != 0;
      if (!red && !blue) continue;
      const cv::Mat& other = red ? masks.blue : masks.red;
      const cv::Rect window((x / cell - r) * cell, (y / cell - r) * cell, (2 * r + 1) * cell,
                            (2 * r + 1) * cell);
      const int count = cv::countNonZero(other(window & cv::Rect(0, 0, rgb.cols, rgb.rows)));
      if (count >= support) out.at<std::uint8_t>(y, x) = 255;
    }
  }
  return out;
}

// Grey with: red/blue speckle of `density` in a band of rows, a few small red/blue clusters,
// and colour in the first and last columns of some rows.
cv::Mat Scene(cv::Size size, double density, std::uint64_t seed) {
  cv::Mat rgb(size, CV_8UC3, cv::Scalar(testing::kWallGrey));
  cv::RNG rng(seed);
  const auto colour = [&] { return rng.uniform(0, 2) == 0 ? testing::kPanelRed : testing::kPanelBlue; };
  for (int y = size.height / 3; y < size.height / 2; ++y) {
    for (int x = 0; x < size.width; ++x) {
      if (rng.uniform(0.0, 1.0) < density) rgb.at<cv::Vec3b>(y, x) = colour();
    }
  }
  for (int k = 0; k < 6; ++k) {
    const cv::Rect blob(rng.uniform(0, size.width - 6), rng.uniform(0, size.height - 6),
                        rng.uniform(1, 6), rng.uniform(1, 6));
    testing::FillRect(rgb, blob, colour());
  }
  for (int y = size.height * 3 / 4; y < size.height; y += 3) {
    rgb.at<cv::Vec3b>(y, 0) = colour();
    rgb.at<cv::Vec3b>(y, size.width - 1) = colour();
    rgb.at<cv::Vec3b>(y, size.width - 2) = colour();
  }
  return rgb;
}

TEST(CheckerSupportTest, CandidatesFollowTheCellContract) {
  int candidates = 0;
  for (const cv::Size size : {cv::Size(97, 61), cv::Size(200, 150), cv::Size(331, 243)}) {
    for (const double density : {0.0, 0.05, 0.5}) {
      for (const int support : {1, 8, 40}) {
        WayPointOptions options;
        options.min_checker_support = support;
        const cv::Mat rgb = Scene(size, density, 11);
        const cv::Mat expected = BruteForceCandidates(rgb, options);
        const cv::Mat mask = CheckerboardCandidates(rgb, options);
        ASSERT_EQ(cv::countNonZero(mask != expected), 0)
            << size << " density " << density << " support " << support;
        candidates += cv::countNonZero(expected);
      }
    }
  }
  EXPECT_GT(candidates, 1000);  // the comparison saw many candidates, not only empty masks
}

TEST(CheckerSupportTest, UniformNoiseFollowsTheCellContract) {
  cv::Mat rgb(cv::Size(160, 120), CV_8UC3);
  cv::RNG(5).fill(rgb, cv::RNG::UNIFORM, 0, 256);
  const WayPointOptions options;
  EXPECT_EQ(cv::countNonZero(CheckerboardCandidates(rgb, options) !=
                             BruteForceCandidates(rgb, options)),
            0);
}

}  // namespace
}  // namespace overwatch::vision

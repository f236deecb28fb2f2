#include "overwatch/core/vision/blob.hpp"

#include <optional>
#include <stdexcept>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "synthetic_frames.hpp"

namespace overwatch::vision {
namespace {

// The whole-frame reference: connected components of the red|blue mask, then the first label
// of strictly larger area met in a raster scan of the window.
class Reference {
 public:
  Reference(const cv::Mat& rgb, const ColorOptions& options) : size_(rgb.size()) {
    const ColorMasks masks = ClassifyImage(rgb, options);
    cv::connectedComponentsWithStats(masks.red | masks.blue, labels_, stats_, centroids_, 8,
                                     CV_32S);
  }
  std::optional<cv::Rect> Blob(const cv::Rect& window) const {
    const cv::Rect w = window & cv::Rect(cv::Point(0, 0), size_);
    int best = 0, best_area = 0;
    for (int y = w.y; y < w.y + w.height; ++y) {
      for (int x = w.x; x < w.x + w.width; ++x) {
        const int label = labels_.at<int>(y, x);
        if (label == 0 || Stat(label, cv::CC_STAT_AREA) <= best_area) continue;
        best = label;
        best_area = Stat(label, cv::CC_STAT_AREA);
      }
    }
    if (best == 0) return std::nullopt;
    return cv::Rect(Stat(best, cv::CC_STAT_LEFT), Stat(best, cv::CC_STAT_TOP),
                    Stat(best, cv::CC_STAT_WIDTH), Stat(best, cv::CC_STAT_HEIGHT));
  }

 private:
  int Stat(int label, int which) const { return stats_.at<int>(label, which); }
  cv::Size size_;
  cv::Mat labels_, stats_, centroids_;
};

// Pixels drawn at random from red, blue, grey and yellow, `coloured` of them red or blue: many
// small regions of every shape, with ties in area.
cv::Mat Speckle(cv::Size size, double coloured, std::uint64_t seed) {
  cv::Mat rgb(size, CV_8UC3);
  cv::RNG rng(seed);
  for (int y = 0; y < size.height; ++y) {
    for (int x = 0; x < size.width; ++x) {
      const double u = rng.uniform(0.0, 1.0);
      rgb.at<cv::Vec3b>(y, x) = u < coloured / 2 ? testing::kPanelRed
                                : u < coloured ? testing::kPanelBlue
                                : u < coloured + 0.1 ? testing::kCoverYellow
                                                     : testing::kWallGrey;
    }
  }
  return rgb;
}

TEST(BlobTest, MatchesConnectedComponentsOnRandomRegions) {
  const ColorOptions options;
  int found = 0;
  for (const double coloured : {0.2, 0.45, 0.6}) {
    const cv::Mat rgb = Speckle({97, 61}, coloured, 7);
    const Reference reference(rgb, options);
    for (int y = -6; y < rgb.rows + 6; y += 5) {
      for (int x = -6; x < rgb.cols + 6; x += 7) {
        for (const int half : {0, 1, 4, 12}) {
          const cv::Rect window(x - half, y - half, 2 * half + 1, 2 * half + 1);
          const auto expected = reference.Blob(window);
          ASSERT_EQ(RedBlueBlobNear(rgb, window, options), expected)
              << "window " << window << " coloured " << coloured;
          found += expected.has_value();
        }
      }
    }
  }
  EXPECT_GT(found, 500);  // the comparison covered many non-empty answers
}

TEST(BlobTest, FindsThePanelThroughNoise) {
  cv::Mat rgb = testing::ArenaBackground({320, 240}, 0.8);
  const cv::Rect panel(140, 60, 40, 40);
  testing::DrawCheckerboard(rgb, panel, 4, 0.8);
  testing::FillRect(rgb, {30, 60, 20, 60}, testing::Shade(testing::kPanelRed, 0.8));  // a distractor
  testing::AddNoise(rgb, 10.0, 3);
  const ColorOptions options;
  const cv::Rect window(150, 70, 41, 41);
  ASSERT_EQ(RedBlueBlobNear(rgb, window, options), Reference(rgb, options).Blob(window));
  const auto box = RedBlueBlobNear(rgb, window, options);
  ASSERT_TRUE(box.has_value());
  EXPECT_NEAR(box->x, panel.x, 1);
  EXPECT_NEAR(box->width, panel.width, 2);
  EXPECT_FALSE(RedBlueBlobNear(rgb, {250, 150, 20, 20}, options).has_value());  // grey only
  EXPECT_FALSE(RedBlueBlobNear(rgb, {-50, -50, 10, 10}, options).has_value());  // outside
}

TEST(BlobTest, RejectsBadInput) {
  EXPECT_THROW(RedBlueBlobNear(cv::Mat(), {0, 0, 1, 1}), std::invalid_argument);
  EXPECT_THROW(RedBlueBlobNear(cv::Mat(4, 4, CV_8UC1), {0, 0, 1, 1}), std::invalid_argument);
  ColorOptions bad;
  bad.min_value = 0;
  EXPECT_THROW(RedBlueBlobNear(cv::Mat(4, 4, CV_8UC3), {0, 0, 1, 1}, bad), std::invalid_argument);
}

}  // namespace
}  // namespace overwatch::vision

#include "overwatch/core/vision/debug_image.hpp"

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include <unistd.h>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "synthetic_frames.hpp"

namespace overwatch::vision {
namespace {

namespace fs = std::filesystem;

cv::Vec3b At(const cv::Mat& rgb, int x, int y) { return rgb.at<cv::Vec3b>(y, x); }
cv::Vec3b Rgb(const cv::Scalar& s) {
  return {static_cast<uchar>(s[0]), static_cast<uchar>(s[1]), static_cast<uchar>(s[2])};
}

// A fresh directory for one test, removed at the end.
class ScratchDir {
 public:
  explicit ScratchDir(const std::string& name)
      : path_(fs::path(::testing::TempDir()) /
              ("overwatch_vision_" + name + "_" + std::to_string(::getpid()))) {
    fs::remove_all(path_);
  }
  ~ScratchDir() { fs::remove_all(path_); }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

TEST(DebugImageTest, WayPointImageAnnotations) {
  const cv::Mat frame = testing::ArenaBackground({320, 240});
  const cv::Mat out = RenderWayPointImage(frame, {101.4, 50.6}, {200, 150}, 250);
  ASSERT_EQ(out.size(), frame.size());
  ASSERT_EQ(out.type(), CV_8UC3);
  EXPECT_EQ(At(out, 101, 51), Rgb(kWholeEstimateColor));  // rounded, 3x3 at 320x240
  EXPECT_EQ(At(out, 100, 50), Rgb(kWholeEstimateColor));
  EXPECT_EQ(At(out, 200, 150), Rgb(kBestBinColor));
  EXPECT_EQ(At(out, 250, 10), Rgb(kDesiredColor));
  EXPECT_EQ(At(out, 250, 230), Rgb(kDesiredColor));
  EXPECT_EQ(At(out, 40, 7), Rgb(kGridColor));   // vertical grid line every 20 px
  EXPECT_EQ(At(out, 7, 60), Rgb(kGridColor));   // horizontal grid line
  EXPECT_EQ(At(out, 45, 65), At(frame, 45, 65));  // elsewhere, the frame itself
  // The -1 of "no estimate" draws nothing but the grid.
  const cv::Mat none = RenderWayPointImage(frame, {-1, -1}, {-1, -1}, -1);
  for (const cv::Scalar& c : {kWholeEstimateColor, kBestBinColor, kDesiredColor}) {
    cv::Mat hits;
    cv::inRange(none, c, c, hits);
    EXPECT_EQ(cv::countNonZero(hits), 0) << c;
  }
}

TEST(DebugImageTest, YellowImageShowsClassesAndLines) {
  cv::Mat frame = testing::ArenaBackground({320, 240});
  testing::FillRect(frame, cv::Rect(150, 60, 50, 100), testing::kCoverYellow);
  const cv::Mat out = RenderYellowImage(frame, 150, 170, 100, 300);
  EXPECT_EQ(At(out, 175, 105), Rgb(kYellowPixelColor));
  EXPECT_EQ(At(out, 30, 105), Rgb(kNeutralPixelColor));
  EXPECT_EQ(At(out, 150, 5), Rgb(kWallLineColor));
  EXPECT_EQ(At(out, 170, 5), Rgb(kDesiredColor));
  EXPECT_EQ(At(out, 100, 5), Rgb(kRegionColor));
  EXPECT_EQ(At(out, 300, 5), Rgb(kRegionColor));
  EXPECT_EQ(At(out, 0, 5), Rgb(kGridColor));
}

TEST(DebugImageTest, NamesFollowRobotCameraKindNumber) {
  EXPECT_EQ((DebugImageName{"r4", 1, 42, "image"}.Stem()), "r4_cam1_image_00042");
  EXPECT_EQ((DebugImageName{"r2", 0, 123456, "yellow"}.Stem()), "r2_cam0_yellow_123456");
}

TEST(DebugImageTest, WritesAsciiPpmAndPngThatDecodeToTheImage) {
  const ScratchDir dir("write");
  cv::Mat frame = testing::ArenaBackground({64, 48});
  testing::DrawCheckerboard(frame, cv::Rect(10, 10, 16, 16), 4);
  const std::vector<std::string> paths =
      WriteDebugImage((dir.path() / "nested").string(), {"r4", 1, 7, "image"}, frame);
  ASSERT_EQ(paths.size(), 2u);
  EXPECT_EQ(fs::path(paths[0]).filename(), "r4_cam1_image_00007.ppm");
  EXPECT_EQ(fs::path(paths[1]).filename(), "r4_cam1_image_00007.png");
  std::ifstream ppm(paths[0]);
  std::string magic;
  ppm >> magic;
  EXPECT_EQ(magic, "P3");  // ASCII, as the seed wrote
  for (const std::string& path : paths) {
    const cv::Mat bgr = cv::imread(path, cv::IMREAD_COLOR);
    ASSERT_FALSE(bgr.empty()) << path;
    cv::Mat rgb;
    cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
    ASSERT_EQ(rgb.size(), frame.size()) << path;
    EXPECT_EQ(cv::countNonZero(rgb.reshape(1) != frame.reshape(1)), 0) << path;
  }
}

TEST(DebugImageTest, BadNamesAndUnwritablePathsThrow) {
  const ScratchDir dir("bad");
  const cv::Mat frame(8, 8, CV_8UC3, cv::Scalar::all(9));
  EXPECT_THROW(WriteDebugImage(dir.path().string(), {"", 0, 0, "image"}, frame),
               std::invalid_argument);
  EXPECT_THROW(WriteDebugImage(dir.path().string(), {"r/4", 0, 0, "image"}, frame),
               std::invalid_argument);
  EXPECT_THROW(WriteDebugImage(dir.path().string(), {"r4", -1, 0, "image"}, frame),
               std::invalid_argument);
  EXPECT_THROW(WriteDebugImage(dir.path().string(), {"r4", 0, 0, "image"}, cv::Mat()),
               std::invalid_argument);
  // A directory below a regular file cannot be created.
  fs::create_directories(dir.path());
  std::ofstream(dir.path() / "file") << "x";
  try {
    WriteDebugImage((dir.path() / "file" / "sub").string(), {"r4", 0, 0, "image"}, frame);
    ADD_FAILURE() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("file/sub"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace overwatch::vision

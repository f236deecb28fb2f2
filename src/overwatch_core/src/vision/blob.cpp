#include "overwatch/core/vision/blob.hpp"

#include <algorithm>
#include <cstdint>
#include <vector>

#include "color_rules.hpp"
#include "row_kernels.hpp"

namespace overwatch::vision {
namespace {

constexpr std::uint8_t kVisited = 0x80;  // a label bit LabelOf never sets
constexpr std::uint8_t kRedOrBlue = detail::kRedBit | detail::kBlueBit;

// Labels computed row by row on first use; per thread, reused from call to call.
struct LazyLabels {
  cv::Mat labels;                   // CV_8UC1
  std::vector<std::uint8_t> ready;  // per row: labelled in this call
  std::vector<int> stack;           // flood-fill work list (pixel indices)

  void Begin(cv::Size size) {
    labels.create(size, CV_8UC1);
    ready.assign(static_cast<std::size_t>(size.height), 0);
  }
  std::uint8_t* Row(const cv::Mat& rgb, const detail::ColorRules& rules, int y) {
    std::uint8_t* row = labels.ptr<std::uint8_t>(y);
    if (!ready[static_cast<std::size_t>(y)]) {
      detail::LabelRow(rgb.ptr<std::uint8_t>(y), row, rgb.cols, rules);
      ready[static_cast<std::size_t>(y)] = 1;
    }
    return row;
  }
};

struct Region {
  int area = 0;
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;  // inclusive bounds
};

// Flood-fills (8-connected) the red-or-blue region containing (x, y), marking it visited.
Region Fill(const cv::Mat& rgb, const detail::ColorRules& rules, LazyLabels& lazy, int x, int y) {
  Region r{0, x, y, x, y};
  const int w = rgb.cols;
  const int h = rgb.rows;
  lazy.stack.clear();
  lazy.Row(rgb, rules, y)[x] |= kVisited;
  lazy.stack.push_back(y * w + x);
  while (!lazy.stack.empty()) {
    const int i = lazy.stack.back();
    lazy.stack.pop_back();
    const int py = i / w;
    const int px = i % w;
    ++r.area;
    r.x0 = std::min(r.x0, px);
    r.x1 = std::max(r.x1, px);
    r.y0 = std::min(r.y0, py);
    r.y1 = std::max(r.y1, py);
    for (int ny = std::max(0, py - 1); ny <= std::min(h - 1, py + 1); ++ny) {
      std::uint8_t* row = lazy.Row(rgb, rules, ny);
      for (int nx = std::max(0, px - 1); nx <= std::min(w - 1, px + 1); ++nx) {
        if ((row[nx] & kRedOrBlue) == 0 || (row[nx] & kVisited) != 0) continue;
        row[nx] |= kVisited;
        lazy.stack.push_back(ny * w + nx);
      }
    }
  }
  return r;
}

}  // namespace

std::optional<cv::Rect> RedBlueBlobNear(const cv::Mat& rgb, const cv::Rect& window,
                                        const ColorOptions& options) {
  detail::RequireRgbImage(rgb, "RedBlueBlobNear");
  options.Validate();
  const cv::Rect clipped = window & cv::Rect(0, 0, rgb.cols, rgb.rows);
  if (clipped.empty()) return std::nullopt;
  const detail::ColorRules rules = detail::MakeColorRules(options, options);
  thread_local LazyLabels lazy;
  lazy.Begin(rgb.size());
  Region best;
  for (int y = clipped.y; y < clipped.y + clipped.height; ++y) {
    for (int x = clipped.x; x < clipped.x + clipped.width; ++x) {
      const std::uint8_t label = lazy.Row(rgb, rules, y)[x];
      if ((label & kRedOrBlue) == 0 || (label & kVisited) != 0) continue;
      const Region r = Fill(rgb, rules, lazy, x, y);
      if (r.area > best.area) best = r;
    }
  }
  if (best.area == 0) return std::nullopt;
  return cv::Rect(best.x0, best.y0, best.x1 - best.x0 + 1, best.y1 - best.y0 + 1);
}

}  // namespace overwatch::vision

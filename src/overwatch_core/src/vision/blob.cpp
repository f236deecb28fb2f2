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

// A run of pixels [x0, x1] of row y.
struct Span {
  int y;
  int x0;
  int x1;
};

// Labels computed row by row on first use; per thread, reused from call to call.
struct LazyLabels {
  cv::Mat labels;                   // CV_8UC1
  std::vector<std::uint8_t> ready;  // per row: labelled in this call
  std::vector<Span> stack;          // flood-fill work list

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

bool Unvisited(std::uint8_t label) {
  return (label & kRedOrBlue) != 0 && (label & kVisited) == 0;
}

struct Region {
  int area = 0;
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;  // inclusive bounds
};

// Marks the unvisited run through x of `row` (x itself unvisited) and returns it.
Span TakeRun(std::uint8_t* row, int width, int y, int x) {
  int x0 = x;
  int x1 = x;
  while (x0 > 0 && Unvisited(row[x0 - 1])) --x0;
  while (x1 + 1 < width && Unvisited(row[x1 + 1])) ++x1;
  for (int i = x0; i <= x1; ++i) row[i] |= kVisited;
  return {y, x0, x1};
}

// Flood-fills (8-connected) the red-or-blue region containing (x, y), run by run, marking it
// visited: the 8-neighbours of run [x0, x1] in the rows above and below are columns
// [x0 - 1, x1 + 1] there.
Region Fill(const cv::Mat& rgb, const detail::ColorRules& rules, LazyLabels& lazy, int x, int y) {
  Region r{0, x, y, x, y};
  const int w = rgb.cols;
  lazy.stack.clear();
  lazy.stack.push_back(TakeRun(lazy.Row(rgb, rules, y), w, y, x));
  while (!lazy.stack.empty()) {
    const Span run = lazy.stack.back();
    lazy.stack.pop_back();
    r.area += run.x1 - run.x0 + 1;
    r.x0 = std::min(r.x0, run.x0);
    r.x1 = std::max(r.x1, run.x1);
    r.y0 = std::min(r.y0, run.y);
    r.y1 = std::max(r.y1, run.y);
    for (const int ny : {run.y - 1, run.y + 1}) {
      if (ny < 0 || ny >= rgb.rows) continue;
      std::uint8_t* row = lazy.Row(rgb, rules, ny);
      const int end = std::min(w - 1, run.x1 + 1);
      for (int nx = std::max(0, run.x0 - 1); nx <= end; ++nx) {
        if (!Unvisited(row[nx])) continue;
        const Span next = TakeRun(row, w, ny, nx);
        lazy.stack.push_back(next);
        nx = next.x1;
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
    const std::uint8_t* row = lazy.Row(rgb, rules, y);
    for (int x = clipped.x; x < clipped.x + clipped.width; ++x) {
      if (!Unvisited(row[x])) continue;
      const Region r = Fill(rgb, rules, lazy, x, y);
      if (r.area > best.area) best = r;
    }
  }
  if (best.area == 0) return std::nullopt;
  return cv::Rect(best.x0, best.y0, best.x1 - best.x0 + 1, best.y1 - best.y0 + 1);
}

}  // namespace overwatch::vision

#include "camera_renderer_spans.hpp"

#include <algorithm>

namespace overwatch::sim::render_spans {

// Every row between two consecutive bounds (the spans' first rows and the rows after their last,
// clipped to the frame) shows the same thing: the last span painted over it, else the background.
void ColumnEventsPainted(int x, int height, const std::vector<Span>& spans,
                         std::vector<int>& bounds, std::vector<Event>& events) {
  bounds.clear();
  for (const Span& span : spans) {
    const int y0 = std::max(span.y0, 0);
    const int y1 = std::min(span.y1, height - 1);
    if (y0 > y1) continue;
    bounds.push_back(y0);
    if (y1 + 1 < height) bounds.push_back(y1 + 1);
  }
  // Insertion sort, dropping repeats: a column has a handful of spans.
  std::size_t count = 0;
  for (std::size_t k = 0; k < bounds.size(); ++k) {
    const int y = bounds[k];
    std::size_t at = count;
    while (at > 0 && bounds[at - 1] > y) --at;
    if (at > 0 && bounds[at - 1] == y) continue;
    for (std::size_t m = count; m > at; --m) bounds[m] = bounds[m - 1];
    bounds[at] = y;
    ++count;
  }
  bounds.resize(count);
  bool covered = false;
  cv::Vec3b rgb;
  for (const int y : bounds) {
    const Span* top = nullptr;
    for (auto it = spans.rbegin(); it != spans.rend(); ++it) {
      if (it->y0 <= y && y <= it->y1) {
        top = &*it;
        break;
      }
    }
    const bool now_covered = top != nullptr;
    const cv::Vec3b now_rgb = now_covered ? top->rgb : cv::Vec3b();
    if (now_covered == covered && (!covered || now_rgb == rgb)) continue;
    events.push_back({y, x, 1, now_rgb, now_covered, false});
    covered = now_covered;
    rgb = now_rgb;
  }
}

}  // namespace overwatch::sim::render_spans

#include "camera_renderer_spans.hpp"

#include <algorithm>

namespace overwatch::sim::render_spans {

// Every row between two consecutive bounds (the spans' first rows and the rows after their last,
// clipped to the frame) shows the same thing: the last span painted over it, else the background.
void ColumnEventsPainted(int x, int height, const std::vector<Span>& spans,
                         std::vector<int>& bounds, std::vector<Event>& events) {
  bounds.resize(2 * spans.size());
  int* const b = bounds.data();
  int count = 0;
  // Insertion, sorted, without repeats: a column has a handful of spans.
  const auto insert = [&](int y) {
    int at = count;
    while (at > 0 && b[at - 1] > y) --at;
    if (at > 0 && b[at - 1] == y) return;
    for (int m = count; m > at; --m) b[m] = b[m - 1];
    b[at] = y;
    ++count;
  };
  for (const Span& span : spans) {
    const int y0 = std::max(span.y0, 0);
    const int y1 = std::min(span.y1, height - 1);
    if (y0 > y1) continue;
    insert(y0);
    if (y1 + 1 < height) insert(y1 + 1);
  }
  bool covered = false;
  cv::Vec3b rgb;
  const Span* const first = spans.data();
  for (int k = 0; k < count; ++k) {
    const int y = b[k];
    const Span* top = first + spans.size();
    while (top != first && !(top[-1].y0 <= y && y <= top[-1].y1)) --top;
    const bool now_covered = top != first;
    const cv::Vec3b now_rgb = now_covered ? top[-1].rgb : cv::Vec3b();
    if (now_covered == covered && (!covered || now_rgb == rgb)) continue;
    events.push_back({y, x, 1, now_rgb, now_covered, false});
    covered = now_covered;
    rgb = now_rgb;
  }
}

}  // namespace overwatch::sim::render_spans

#include "camera_renderer_spans.hpp"

#include <algorithm>

namespace overwatch::sim::render_spans {

void ColumnEventsPainted(int x, int height, const std::vector<Span>& spans,
                         std::vector<Piece>& pieces, std::vector<Piece>& next,
                         std::vector<Event>& events) {
  pieces.assign(1, Piece{0, height - 1, cv::Vec3b(), false});
  for (const Span& span : spans) {
    const int y0 = std::max(span.y0, 0);
    const int y1 = std::min(span.y1, height - 1);
    if (y0 > y1) continue;
    next.clear();
    for (const Piece& p : pieces) {
      if (p.y0 < y0) next.push_back({p.y0, std::min(p.y1, y0 - 1), p.rgb, p.covered});
    }
    next.push_back({y0, y1, span.rgb, true});
    for (const Piece& p : pieces) {
      if (p.y1 > y1) next.push_back({std::max(p.y0, y1 + 1), p.y1, p.rgb, p.covered});
    }
    pieces.swap(next);
  }
  bool covered = false;
  cv::Vec3b rgb;
  for (const Piece& p : pieces) {
    if (p.covered == covered && (!covered || p.rgb == rgb)) continue;
    events.push_back({p.y0, x, p.rgb, p.covered});
    covered = p.covered;
    rgb = p.rgb;
  }
}

}  // namespace overwatch::sim::render_spans

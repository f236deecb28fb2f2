#pragma once
// Internal to camera_renderer.cpp: what one image column shows, as the rows where its colour
// changes. A column is painted far to near as spans of rows (wall, panel squares, cylinders),
// each over what was painted before; the rows nothing covers show the background. The renderer
// then writes the frame row by row, updating each column's colour at its events only.
#include <algorithm>
#include <cstdint>
#include <vector>

#include <opencv2/core.hpp>

namespace overwatch::sim::render_spans {

// Rows [y0, y1] of a column painted rgb (y0 > y1: nothing).
struct Span {
  int y0;
  int y1;
  cv::Vec3b rgb;
};

// From row y on (until its next event), column x shows rgb (covered) or the background.
struct Event {
  int y;
  int x;
  cv::Vec3b rgb;
  bool covered;
};

// Rows [y0, y1] of the column show rgb (covered) or the background.
struct Piece {
  int y0;
  int y1;
  cv::Vec3b rgb;
  bool covered;
};

// Appends to `events` the changes of column x, painted with `spans` in order over the
// background, top (row 0, where every column starts as background) to bottom (height - 1).
// pieces / next: scratch.
inline void ColumnEvents(int x, int height, const std::vector<Span>& spans,
                         std::vector<Piece>& pieces, std::vector<Piece>& next,
                         std::vector<Event>& events) {
  if (spans.size() == 1 && spans[0].y0 >= 0 && spans[0].y1 < height) {  // the common case
    if (spans[0].y0 > spans[0].y1) return;
    events.push_back({spans[0].y0, x, spans[0].rgb, true});
    if (spans[0].y1 + 1 < height) events.push_back({spans[0].y1 + 1, x, cv::Vec3b(), false});
    return;
  }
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

#pragma once
// Internal to camera_renderer.cpp: what one image column shows, as the rows where its colour
// changes. A column is painted far to near as spans of rows (wall, panel squares, cylinders),
// each over what was painted before; the rows nothing covers show the background. The renderer
// then writes the frame row by row, updating each column's colour at its events only.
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

// The general case of ColumnEvents (several spans, or spans reaching outside the frame).
void ColumnEventsPainted(int x, int height, const std::vector<Span>& spans,
                         std::vector<Piece>& pieces, std::vector<Piece>& next,
                         std::vector<Event>& events);

// Appends to `events` the changes of column x, painted with `spans` in order over the
// background, top (row 0, where every column starts as background) to bottom (height - 1).
// pieces / next: scratch. Inline for the common cases (no span, or only the wall).
inline void ColumnEvents(int x, int height, const std::vector<Span>& spans,
                         std::vector<Piece>& pieces, std::vector<Piece>& next,
                         std::vector<Event>& events) {
  if (spans.empty()) return;  // background all the way down
  if (spans.size() == 1 && spans[0].y0 >= 0 && spans[0].y1 < height) {
    if (spans[0].y0 > spans[0].y1) return;
    events.push_back({spans[0].y0, x, spans[0].rgb, true});
    if (spans[0].y1 + 1 < height) events.push_back({spans[0].y1 + 1, x, cv::Vec3b(), false});
    return;
  }
  ColumnEventsPainted(x, height, spans, pieces, next, events);
}

}  // namespace overwatch::sim::render_spans

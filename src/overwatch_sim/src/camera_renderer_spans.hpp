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

// From row y on (until their next event), columns [x, x + n) show a colour (covered) or the
// background. The colour: rgb (one column, n == 1), or, when `wall`, each column's own wall
// colour (the renderer's per-column wall colours). Adjacent columns of one wall whose wall
// starts (or ends) on the same row share one event.
struct Event {
  int y;
  int x;
  int n;
  cv::Vec3b rgb;
  bool covered;
  bool wall;
};

// Appends to `events` the changes of column x, painted with `spans` in order over the
// background, top (row 0, where every column starts as background) to bottom (height - 1).
// bounds: scratch.
void ColumnEventsPainted(int x, int height, const std::vector<Span>& spans,
                         std::vector<int>& bounds, std::vector<Event>& events);

}  // namespace overwatch::sim::render_spans

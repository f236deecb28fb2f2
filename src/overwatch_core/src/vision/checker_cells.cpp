#include "checker_cells.hpp"

#include <algorithm>
#include <cassert>
#include <cstring>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "color_rules.hpp"

namespace overwatch::vision::detail {
namespace {

// 0x01 in every byte of Word.
template <typename Word>
constexpr Word kByteOnes = static_cast<Word>(~Word{0}) / 0xFF;

// Red and blue pixel counts of the whole cells of one cell row: one Word holds the packed
// nibble counts of one cell's columns (each <= 8, so the sum of <= 8 columns fits a byte).
template <typename Word>
void FoldWholeCells(const std::uint8_t* packed, int cells, std::uint8_t* red,
                    std::uint8_t* blue) {
  constexpr Word kLowNibbles = kByteOnes<Word> * 0x0F;
  constexpr int kTopByteShift = 8 * (static_cast<int>(sizeof(Word)) - 1);
  const auto byte_sum = [](Word w) {  // sum of w's bytes, each small enough not to carry
    return static_cast<std::uint8_t>(static_cast<Word>(w * kByteOnes<Word>) >> kTopByteShift);
  };
  for (int i = 0; i < cells; ++i) {
    Word w;
    std::memcpy(&w, packed + static_cast<std::size_t>(i) * sizeof(Word), sizeof(Word));
    red[i] = byte_sum(static_cast<Word>(w & kLowNibbles));
    blue[i] = byte_sum(static_cast<Word>((w >> 4) & kLowNibbles));
  }
}

// Broadcasts each cell's need bits over its cell_px columns (whole cells only).
template <typename Word>
void ExpandWholeCells(const std::uint8_t* cell_need, int cells, std::uint8_t* need) {
  for (int i = 0; i < cells; ++i) {
    const Word w = static_cast<Word>(cell_need[i] * kByteOnes<Word>);
    std::memcpy(need + static_cast<std::size_t>(i) * sizeof(Word), &w, sizeof(Word));
  }
}

// The cell columns of `row` (length n) with a non-zero count.
CheckerCells::Span NonZeroSpan(const std::uint8_t* row, int n) {
  CheckerCells::Span span;
  int lo = 0;
  while (lo + 8 <= n) {  // zero rows are the common case: test 8 cells at a time
    std::uint64_t w;
    std::memcpy(&w, row + lo, sizeof w);
    if (w != 0) break;
    lo += 8;
  }
  while (lo < n && row[lo] == 0) ++lo;
  if (lo == n) return span;
  int hi = n - 1;
  while (row[hi] == 0) --hi;
  return {lo, hi};
}

std::uint8_t NeedBits(std::uint8_t near_red, std::uint8_t near_blue) {
  return static_cast<std::uint8_t>((near_blue ? kRedBit : 0) | (near_red ? kBlueBit : 0));
}

}  // namespace

CheckerGeometry MakeCheckerGeometry(int radius_px, int min_support) {
  assert(radius_px >= 1 && min_support >= 1);
  int cell = 1;
  while (cell < 8 && cell * 2 <= radius_px / 3) cell *= 2;
  return {cell, (radius_px + cell - 1) / cell, min_support};
}

void CheckerCells::Reset(cv::Size image, CheckerGeometry geometry) {
  image_ = image;
  geometry_ = geometry;
  cols_ = (image.width + geometry.cell_px - 1) / geometry.cell_px;
  rows_ = (image.height + geometry.cell_px - 1) / geometry.cell_px;
  red_.count.create(rows_, cols_, CV_8UC1);
  blue_.count.create(rows_, cols_, CV_8UC1);
  red_.spans.assign(static_cast<std::size_t>(rows_), Span{});
  blue_.spans.assign(static_cast<std::size_t>(rows_), Span{});
}

bool CheckerCells::AddCellRow(int cell_row, const std::uint8_t* packed) {
  std::uint8_t* red = red_.count.ptr<std::uint8_t>(cell_row);
  std::uint8_t* blue = blue_.count.ptr<std::uint8_t>(cell_row);
  if (NonZeroSpan(packed, image_.width).empty()) {
    std::memset(red, 0, static_cast<std::size_t>(cols_));
    std::memset(blue, 0, static_cast<std::size_t>(cols_));
    red_.spans[static_cast<std::size_t>(cell_row)] = Span{};
    blue_.spans[static_cast<std::size_t>(cell_row)] = Span{};
    return false;
  }
  const int whole = image_.width / geometry_.cell_px;
  switch (geometry_.cell_px) {
    case 1: FoldWholeCells<std::uint8_t>(packed, whole, red, blue); break;
    case 2: FoldWholeCells<std::uint16_t>(packed, whole, red, blue); break;
    case 4: FoldWholeCells<std::uint32_t>(packed, whole, red, blue); break;
    default: FoldWholeCells<std::uint64_t>(packed, whole, red, blue); break;
  }
  if (whole < cols_) {  // the last, narrower cell
    int r = 0, b = 0;
    for (int x = whole * geometry_.cell_px; x < image_.width; ++x) {
      r += packed[x] & 0x0F;
      b += packed[x] >> 4;
    }
    red[whole] = static_cast<std::uint8_t>(r);
    blue[whole] = static_cast<std::uint8_t>(b);
  }
  red_.spans[static_cast<std::size_t>(cell_row)] = NonZeroSpan(red, cols_);
  blue_.spans[static_cast<std::size_t>(cell_row)] = NonZeroSpan(blue, cols_);
  return true;
}

namespace {

// One output row: out[j] = 255 where sums[min(cols, j + r + 1)] - sums[max(0, j - r)] reaches
// threshold. The interior (no clipping) is a plain loop the compiler vectorises.
void ThresholdWindowRow(const int* sums, int cols, int r, int threshold, std::uint8_t* out) {
  const auto at_least = [threshold](int sum) -> std::uint8_t { return sum >= threshold ? 255 : 0; };
  const int interior_begin = std::min(r, cols);
  const int interior_end = std::max(interior_begin, cols - r - 1);
  for (int j = 0; j < interior_begin; ++j) {
    out[j] = at_least(sums[std::min(cols, j + r + 1)] - sums[0]);
  }
  const int* hi = sums + 2 * r + 1;
  for (int j = interior_begin; j < interior_end; ++j) out[j] = at_least(hi[j - r] - sums[j - r]);
  for (int j = interior_end; j < cols; ++j) {
    out[j] = at_least(sums[std::min(cols, j + r + 1)] - sums[std::max(0, j - r)]);
  }
}

// The dense path: out(i, j) = 255 where the sum of counts over the cells within `radius` of
// (i, j) (clipped to the grid) reaches `threshold`, else 0. `integral` is cv::integral of the
// counts (CV_32S). Cheaper than the span sweep when a colour is in most cell rows.
void WindowSumAtLeast(const cv::Mat& integral, int radius, int threshold,
                      std::vector<int>& column_sums, cv::Mat& out) {
  const int rows = integral.rows - 1;
  const int cols = integral.cols - 1;
  out.create(rows, cols, CV_8UC1);
  column_sums.resize(static_cast<std::size_t>(cols + 1));
  int* sums = column_sums.data();
  for (int i = 0; i < rows; ++i) {
    const int* top = integral.ptr<int>(std::max(0, i - radius));
    const int* bottom = integral.ptr<int>(std::min(rows, i + radius + 1));
    // sums[c]: the counts in the window's rows and in cell columns [0, c).
    for (int c = 0; c <= cols; ++c) sums[c] = bottom[c] - top[c];
    ThresholdWindowRow(sums, cols, radius, threshold, out.ptr<std::uint8_t>(i));
  }
}

// sums[c] += row[c] (kAdd) or -= row[c] over the cell columns of `span` (nothing to do for an
// empty row).
template <bool kAdd>
void AddRow(const std::uint8_t* __restrict row, const CheckerCells::Span& span,
            int* __restrict sums) {
  for (int c = span.lo; c <= span.hi; ++c) sums[c] += kAdd ? row[c] : -row[c];
}

// near[j] = 255 where hi[j] - lo[j] >= threshold, for j in [begin, end]; returns the OR of near.
std::uint8_t ThresholdRow(const int* __restrict hi, const int* __restrict lo, int begin, int end,
                          int threshold, std::uint8_t* __restrict near) {
  std::uint8_t any = 0;
  for (int j = begin; j <= end; ++j) {
    near[j] = hi[j] - lo[j] >= threshold ? 255 : 0;
    any |= near[j];
  }
  return any;
}

}  // namespace

bool CheckerCells::WindowRow(const Colour& colour, int cell_row, std::uint8_t* near) {
  const int r = geometry_.radius_cells;
  const int first = std::max(0, cell_row - r);
  const int last = std::min(rows_ - 1, cell_row + r);
  Span span{cols_, -1};  // the columns in which any row of the window has the colour
  for (int i = first; i <= last; ++i) {
    const Span& s = colour.spans[static_cast<std::size_t>(i)];
    if (s.empty()) continue;
    span.lo = std::min(span.lo, s.lo);
    span.hi = std::max(span.hi, s.hi);
  }
  std::memset(near, 0, static_cast<std::size_t>(cols_));
  if (span.empty()) return false;
  // prefix[2r + k]: the window's counts in span columns [0, k), for k in [-2r, n + 2r] (0 left of
  // the span, the total right of it), so that cell j's window [j - r, j + r] needs no clipping.
  const int n = span.hi - span.lo + 1;
  prefix_.resize(static_cast<std::size_t>(n + 4 * r + 1));
  int* prefix = prefix_.data() + 2 * r;
  const int* sums = colour.column_sums.data() + span.lo;
  for (int k = -2 * r; k <= 0; ++k) prefix[k] = 0;
  for (int k = 0; k < n; ++k) prefix[k + 1] = prefix[k] + sums[k];
  for (int k = n + 1; k <= n + 2 * r; ++k) prefix[k] = prefix[n];
  const int lo = std::max(0, span.lo - r);
  const int hi = std::min(cols_ - 1, span.hi + r);
  const int* window_hi = prefix + r + 1 - span.lo;  // window_hi[j] - window_lo[j]: cell j's sum
  const int* window_lo = prefix - r - span.lo;
  return ThresholdRow(window_hi, window_lo, lo, hi, geometry_.min_support, near) != 0;
}

void CheckerCells::ComputeSupport() {
  near_red_.create(rows_, cols_, CV_8UC1);
  near_blue_.create(rows_, cols_, CV_8UC1);
  any_near_.assign(static_cast<std::size_t>(rows_), 0);
  const int r = geometry_.radius_cells;
  for (Colour* colour : {&red_, &blue_}) {
    cv::Mat& near = colour == &red_ ? near_red_ : near_blue_;
    const auto rows_with_colour = std::count_if(colour->spans.begin(), colour->spans.end(),
                                                [](const Span& span) { return !span.empty(); });
    if (2 * rows_with_colour > rows_) {  // dense (e.g. noise): the whole grid, same sums
      cv::integral(colour->count, integral_, CV_32S);
      WindowSumAtLeast(integral_, r, geometry_.min_support, colour->column_sums, near);
      for (int i = 0; i < rows_; ++i) {
        const std::uint8_t* row = near.ptr<std::uint8_t>(i);
        if (std::any_of(row, row + cols_, [](std::uint8_t v) { return v != 0; })) {
          any_near_[static_cast<std::size_t>(i)] = 1;
        }
      }
      continue;
    }
    // column_sums: the counts of cell rows [i - r, i + r] (clipped), updated row by row.
    colour->column_sums.assign(static_cast<std::size_t>(cols_), 0);
    for (int i = 0; i < std::min(r, rows_); ++i) {
      AddRow<true>(colour->count.ptr<std::uint8_t>(i), colour->spans[static_cast<std::size_t>(i)],
                   colour->column_sums.data());
    }
    for (int i = 0; i < rows_; ++i) {
      if (i + r < rows_) {
        AddRow<true>(colour->count.ptr<std::uint8_t>(i + r),
                     colour->spans[static_cast<std::size_t>(i + r)], colour->column_sums.data());
      }
      if (i - r - 1 >= 0) {
        AddRow<false>(colour->count.ptr<std::uint8_t>(i - r - 1),
                      colour->spans[static_cast<std::size_t>(i - r - 1)],
                      colour->column_sums.data());
      }
      if (WindowRow(*colour, i, near.ptr<std::uint8_t>(i))) {
        any_near_[static_cast<std::size_t>(i)] = 1;
      }
    }
  }
}

bool CheckerCells::NeedRow(int cell_row, std::uint8_t* need) const {
  if (!any_near_[static_cast<std::size_t>(cell_row)]) {
    std::memset(need, 0, static_cast<std::size_t>(image_.width));
    return false;
  }
  const std::uint8_t* near_red = near_red_.ptr<std::uint8_t>(cell_row);
  const std::uint8_t* near_blue = near_blue_.ptr<std::uint8_t>(cell_row);
  std::uint8_t cell_need[4096];
  std::uint8_t any = 0;
  const int whole = image_.width / geometry_.cell_px;
  for (int done = 0; done < whole; done += 4096) {  // bounded stack buffer, any image width
    const int n = std::min(4096, whole - done);
    for (int i = 0; i < n; ++i) {
      cell_need[i] = NeedBits(near_red[done + i], near_blue[done + i]);
      any |= cell_need[i];
    }
    std::uint8_t* out = need + static_cast<std::size_t>(done) * geometry_.cell_px;
    switch (geometry_.cell_px) {
      case 1: ExpandWholeCells<std::uint8_t>(cell_need, n, out); break;
      case 2: ExpandWholeCells<std::uint16_t>(cell_need, n, out); break;
      case 4: ExpandWholeCells<std::uint32_t>(cell_need, n, out); break;
      default: ExpandWholeCells<std::uint64_t>(cell_need, n, out); break;
    }
  }
  if (whole < cols_) {
    const std::uint8_t bits = NeedBits(near_red[whole], near_blue[whole]);
    for (int x = whole * geometry_.cell_px; x < image_.width; ++x) need[x] = bits;
    any |= bits;
  }
  return any != 0;
}

}  // namespace overwatch::vision::detail

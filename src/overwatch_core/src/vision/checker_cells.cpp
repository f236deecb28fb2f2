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

// out(i, j) = 255 where the sum of counts over the cells within `radius` of (i, j) (clipped to
// the grid) reaches `threshold`, else 0. `integral` is cv::integral of the counts (CV_32S).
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
  red_count_.create(rows_, cols_, CV_8UC1);
  blue_count_.create(rows_, cols_, CV_8UC1);
}

void CheckerCells::AddCellRow(int cell_row, const std::uint8_t* packed) {
  std::uint8_t* red = red_count_.ptr<std::uint8_t>(cell_row);
  std::uint8_t* blue = blue_count_.ptr<std::uint8_t>(cell_row);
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
}

void CheckerCells::ComputeSupport() {
  // Window sums from integral images (cells beyond the image count as empty).
  cv::integral(red_count_, red_sum_, CV_32S);
  cv::integral(blue_count_, blue_sum_, CV_32S);
  WindowSumAtLeast(red_sum_, geometry_.radius_cells, geometry_.min_support, column_sums_,
                   near_red_);
  WindowSumAtLeast(blue_sum_, geometry_.radius_cells, geometry_.min_support, column_sums_,
                   near_blue_);
}

bool CheckerCells::NeedRow(int cell_row, std::uint8_t* need) const {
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

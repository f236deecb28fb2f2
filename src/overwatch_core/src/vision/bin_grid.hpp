#pragma once
// Internal: per-bin sums built from per-column sums over bands of rows.
//
// The row kernels add one image row at a time into per-column arrays (uint16 counts, uint16
// sums of the row offset within the band, float values). A band is a run of rows that lies in
// one bin row and is short enough for those uint16 sums not to overflow; at the end of a band
// its columns are folded into the bins and the arrays are zeroed.
#include <cstdint>
#include <vector>

#include <opencv2/core.hpp>

namespace overwatch::vision::detail {

// Longest band: per-column counts <= 255 and row-offset sums <= 255 * 254 / 2 < 65536.
inline constexpr int kMaxBandRows = 255;

// Rows [begin, end) of one band.
struct Band {
  int begin = 0;
  int end = 0;
};
// The band starting at `begin`: it stops at the next multiple of `period`, after kMaxBandRows
// rows, or at `height`, whichever comes first. Precondition: period >= 1.
Band BandFrom(int begin, int period, int height);

// What a bin holds: the number of pixels counted, the sums of their coordinates (image pixels)
// and the sum of a per-pixel value (e.g. colour distance) over all pixels of the bin.
struct BinSums {
  std::int64_t count = 0;
  double sum_x = 0;
  double sum_y = 0;
  double value = 0;
};

// Bins of bin.width x bin.height tiling an image from its top-left corner; the last column and
// row of bins may be narrower or shorter.
class BinGrid {
 public:
  void Reset(cv::Size image, cv::Size bin);  // zeroes every bin

  int cols() const { return cols_; }
  int rows() const { return rows_; }
  cv::Size bin_size() const { return bin_; }
  cv::Rect BinRect(int index) const;  // the bin's pixels, clipped to the image
  const BinSums& at(int index) const { return sums_[static_cast<std::size_t>(index)]; }
  int size() const { return cols_ * rows_; }

  // Folds one band (rows starting at band_begin, all in one bin row): count[x] pixels of column
  // x were counted, row_sum[x] is the sum of their (y - band_begin).
  void AddCounts(int band_begin, const std::uint16_t* count, const std::uint16_t* row_sum);
  // Folds per-column value sums of one band.
  void AddValues(int band_begin, const float* value);

  BinSums Total() const;
  // The index of the bin with the largest count (the first in raster order on ties), or -1
  // when every bin is empty.
  int FullestBin() const;

 private:
  cv::Size image_;
  cv::Size bin_{1, 1};
  int cols_ = 0;
  int rows_ = 0;
  std::vector<BinSums> sums_;
};

}  // namespace overwatch::vision::detail

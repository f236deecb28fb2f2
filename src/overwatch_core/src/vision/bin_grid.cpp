#include "bin_grid.hpp"

#include <algorithm>
#include <cassert>

namespace overwatch::vision::detail {

Band BandFrom(int begin, int period, int height) {
  assert(period >= 1);
  const int next_multiple = (begin / period + 1) * period;
  return {begin, std::min({next_multiple, begin + kMaxBandRows, height})};
}

void BinGrid::Reset(cv::Size image, cv::Size bin) {
  assert(bin.width >= 1 && bin.height >= 1);
  image_ = image;
  bin_ = bin;
  cols_ = (image.width + bin.width - 1) / bin.width;
  rows_ = (image.height + bin.height - 1) / bin.height;
  sums_.assign(static_cast<std::size_t>(cols_) * static_cast<std::size_t>(rows_), BinSums{});
}

cv::Rect BinGrid::BinRect(int index) const {
  const int c = index % cols_;
  const int r = index / cols_;
  const cv::Rect bin(c * bin_.width, r * bin_.height, bin_.width, bin_.height);
  return bin & cv::Rect(0, 0, image_.width, image_.height);
}

void BinGrid::AddCounts(int band_begin, const std::uint16_t* count,
                        const std::uint16_t* row_sum) {
  BinSums* row = &sums_[static_cast<std::size_t>(band_begin / bin_.height * cols_)];
  for (int c = 0; c < cols_; ++c) {
    const int x_end = std::min(image_.width, (c + 1) * bin_.width);
    // Most bins of a band count nothing (moving pixels, candidates): one OR over the counts
    // (which vectorizes) skips them. row_sum[x] is 0 wherever count[x] is.
    std::uint16_t any = 0;
    for (int x = c * bin_.width; x < x_end; ++x) any = static_cast<std::uint16_t>(any | count[x]);
    if (any == 0) continue;
    std::int64_t n = 0, sum_x = 0, sum_dy = 0;
    for (int x = c * bin_.width; x < x_end; ++x) {
      n += count[x];
      sum_x += static_cast<std::int64_t>(x) * count[x];
      if (row_sum != nullptr) sum_dy += row_sum[x];
    }
    row[c].count += n;
    row[c].sum_x += static_cast<double>(sum_x);
    if (row_sum != nullptr) row[c].sum_y += static_cast<double>(sum_dy + n * band_begin);
  }
}

void BinGrid::AddValues(int band_begin, const float* value) {
  BinSums* row = &sums_[static_cast<std::size_t>(band_begin / bin_.height * cols_)];
  for (int c = 0; c < cols_; ++c) {
    const int x_end = std::min(image_.width, (c + 1) * bin_.width);
    double sum = 0;
    for (int x = c * bin_.width; x < x_end; ++x) sum += value[x];
    row[c].value += sum;
  }
}

BinSums BinGrid::Total() const {
  BinSums total;
  for (const BinSums& b : sums_) {
    total.count += b.count;
    total.sum_x += b.sum_x;
    total.sum_y += b.sum_y;
    total.value += b.value;
  }
  return total;
}

int BinGrid::FullestBin() const {
  int best = -1;
  std::int64_t best_count = 0;
  for (int i = 0; i < size(); ++i) {
    if (sums_[static_cast<std::size_t>(i)].count > best_count) {
      best = i;
      best_count = sums_[static_cast<std::size_t>(i)].count;
    }
  }
  return best;
}

}  // namespace overwatch::vision::detail

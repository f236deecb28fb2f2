#include "column_ops.hpp"

#include "color_rules.hpp"

namespace overwatch::vision::detail {

void CountBit(const std::uint8_t* labels, std::uint8_t bit, int width, std::uint16_t* count) {
  for (int x = 0; x < width; ++x) {
    count[x] = static_cast<std::uint16_t>(count[x] + ((labels[x] & bit) != 0));
  }
}

void CountRedBlue(const std::uint8_t* labels, int width, std::uint8_t* acc) {
  static_assert(kRedBit == 1 && kBlueBit == 2, "the packing below assumes these bits");
  for (int x = 0; x < width; ++x) {
    acc[x] = static_cast<std::uint8_t>(acc[x] + (labels[x] & 1) + ((labels[x] & 2) << 3));
  }
}

void CountCandidates(const std::uint8_t* labels, const std::uint8_t* need, int width,
                     std::uint16_t row_in_band, std::uint16_t* count, std::uint16_t* row_sum) {
  for (int x = 0; x < width; ++x) {
    const std::uint16_t hit = (labels[x] & need[x]) != 0;
    count[x] = static_cast<std::uint16_t>(count[x] + hit);
    row_sum[x] = static_cast<std::uint16_t>(row_sum[x] + (hit ? row_in_band : 0));
  }
}

void CandidateMask(const std::uint8_t* labels, const std::uint8_t* need, int width,
                   std::uint8_t* mask) {
  for (int x = 0; x < width; ++x) mask[x] = (labels[x] & need[x]) != 0 ? 255 : 0;
}

}  // namespace overwatch::vision::detail

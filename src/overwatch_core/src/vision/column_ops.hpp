#pragma once
// Internal: the light per-row loops over a label row (see color_rules.hpp for the bits). They are
// plain loops written so that the compiler vectorises them; arrays have length >= width.
#include <cstdint>

namespace overwatch::vision::detail {

// count[x] += 1 where (labels[x] & bit) != 0.
void CountBit(const std::uint8_t* labels, std::uint8_t bit, int width, std::uint16_t* count);

// Per-column red and blue counts packed in one byte: acc[x] += 1 for a red pixel and += 16 for a
// blue one, so the low nibble counts red and the high nibble blue. Precondition: at most 15
// rows are added before the caller reads and zeroes acc.
void CountRedBlue(const std::uint8_t* labels, int width, std::uint8_t* acc);

// Candidate pixels are those with (labels[x] & need[x]) != 0. Adds them to count[x] and
// row_in_band to row_sum[x].
void CountCandidates(const std::uint8_t* labels, const std::uint8_t* need, int width,
                     std::uint16_t row_in_band, std::uint16_t* count, std::uint16_t* row_sum);

// mask[x] = 255 for candidate pixels, else 0.
void CandidateMask(const std::uint8_t* labels, const std::uint8_t* need, int width,
                   std::uint8_t* mask);

}  // namespace overwatch::vision::detail

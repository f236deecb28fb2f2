// White-box test of the internal row kernels: every SIMD level must reproduce the scalar
// reference bit for bit, for any row width (the SIMD prefix plus the scalar tail).
#include "../../src/vision/row_kernels.hpp"

#include <cmath>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

#include "overwatch/core/vision/color.hpp"

namespace overwatch::vision::detail {
namespace {

const int kWidths[] = {1, 7, 15, 16, 17, 31, 32, 33, 47, 63, 64, 65, 320, 333, 640};

// Every SIMD level this CPU runs (those up to the best one).
std::vector<SimdLevel> Levels() {
  std::vector<SimdLevel> levels;
  for (SimdLevel level : {SimdLevel::kBaseline, SimdLevel::kAvx2, SimdLevel::kAvx512}) {
    if (level <= BestSimdLevel()) levels.push_back(level);
  }
  return levels;
}

std::vector<std::uint8_t> RandomRow(int width, std::uint64_t seed) {
  std::vector<std::uint8_t> row(static_cast<std::size_t>(3 * width));
  cv::RNG rng(seed);
  for (auto& v : row) v = static_cast<std::uint8_t>(rng.uniform(0, 256));
  return row;
}

class RowKernelTest : public ::testing::TestWithParam<SimdLevel> {};

TEST_P(RowKernelTest, LabelsMatchTheScalarReference) {
  ColorOptions yellow_rules;  // different floors for yellow: the non-shared path
  yellow_rules.min_saturation = 60;
  yellow_rules.min_chroma = 10;
  for (const ColorRules& rules : {MakeColorRules(ColorOptions{}, ColorOptions{}),
                                  MakeColorRules(ColorOptions{}, yellow_rules)}) {
    for (int width : kWidths) {
      const std::vector<std::uint8_t> rgb = RandomRow(width, static_cast<std::uint64_t>(width));
      const auto w = static_cast<std::size_t>(width);
      std::vector<std::uint8_t> simd(w), scalar(w);
      std::vector<std::uint16_t> yellow_simd(w, 3), yellow_scalar(w, 3);  // sinks add to these
      std::vector<std::uint8_t> rb_simd(w, 1), rb_scalar(w, 1);
      LabelRow(rgb.data(), simd.data(), width, rules, {yellow_simd.data(), rb_simd.data()},
               GetParam());
      LabelRow(rgb.data(), scalar.data(), width, rules, {yellow_scalar.data(), rb_scalar.data()},
               SimdLevel::kScalar);
      EXPECT_EQ(simd, scalar) << "width " << width;
      EXPECT_EQ(yellow_simd, yellow_scalar) << "width " << width;
      EXPECT_EQ(rb_simd, rb_scalar) << "width " << width;
      for (std::size_t x = 0; x < w; ++x) {  // the sinks' meaning, against the labels
        EXPECT_EQ(yellow_scalar[x], 3 + ((scalar[x] & kYellowBit) ? 1 : 0));
        EXPECT_EQ(rb_scalar[x], 1 + (scalar[x] & kRedBit) + ((scalar[x] & kBlueBit) ? 16 : 0));
      }
    }
  }
}

TEST_P(RowKernelTest, SkippedGreyVectorsStillGetZeroLabels) {
  // Grey and dark pixels take the skip path; the stale contents of labels must be overwritten.
  const int width = 96;
  std::vector<std::uint8_t> rgb(3 * width, 128);
  for (int x = 40; x < 42; ++x) {  // one red pixel pair in the middle vector
    rgb[3 * x] = 220;
    rgb[3 * x + 1] = rgb[3 * x + 2] = 30;
  }
  std::vector<std::uint8_t> labels(width, 0xAA);
  std::vector<std::uint16_t> yellow(width, 0);
  LabelRow(rgb.data(), labels.data(), width, MakeColorRules(ColorOptions{}, ColorOptions{}),
           {yellow.data(), nullptr}, GetParam());
  for (int x = 0; x < width; ++x) {
    EXPECT_EQ(labels[x], (x == 40 || x == 41) ? kRedBit : 0) << x;
    EXPECT_EQ(yellow[x], 0) << x;
  }
}

TEST_P(RowKernelTest, CandidateCountsMatchTheScalarReference) {
  for (int width : kWidths) {
    const auto w = static_cast<std::size_t>(width);
    std::vector<std::uint16_t> c_simd(w, 0), c_scalar(w, 0), r_simd(w, 0), r_scalar(w, 0);
    for (std::uint16_t row = 0; row < 12; ++row) {
      std::vector<std::uint8_t> labels(w), need(w);
      cv::RNG rng(row + 17u * width);
      for (std::size_t x = 0; x < w; ++x) {
        labels[x] = static_cast<std::uint8_t>(rng.uniform(0, 8));
        need[x] = static_cast<std::uint8_t>(rng.uniform(0, 4) & (row % 3 == 0 ? 0 : 3));
      }
      CountCandidatesRow(labels.data(), need.data(), width, row, c_simd.data(), r_simd.data(),
                         GetParam());
      CountCandidatesRow(labels.data(), need.data(), width, row, c_scalar.data(), r_scalar.data(),
                         SimdLevel::kScalar);
    }
    EXPECT_EQ(c_simd, c_scalar) << "width " << width;
    EXPECT_EQ(r_simd, r_scalar) << "width " << width;
  }
}

TEST_P(RowKernelTest, DistanceSumsMatchTheScalarReference) {
  for (int width : kWidths) {
    const auto w = static_cast<std::size_t>(width);
    std::vector<float> d_simd(w, 0.f), d_scalar(w, 0.f);
    std::vector<std::uint16_t> m_simd(w, 0), m_scalar(w, 0), r_simd(w, 0), r_scalar(w, 0);
    for (std::uint16_t row = 0; row < 20; ++row) {
      const auto prev = RandomRow(width, 100u + row);
      const auto cur = RandomRow(width, 200u + row);
      AccumulateDistanceRow(prev.data(), cur.data(), width, 3600, row,
                            {d_simd.data(), m_simd.data(), r_simd.data()}, GetParam());
      AccumulateDistanceRow(prev.data(), cur.data(), width, 3600, row,
                            {d_scalar.data(), m_scalar.data(), r_scalar.data()},
                            SimdLevel::kScalar);
    }
    EXPECT_EQ(d_simd, d_scalar) << "width " << width;
    EXPECT_EQ(m_simd, m_scalar) << "width " << width;
    EXPECT_EQ(r_simd, r_scalar) << "width " << width;
  }
}

TEST_P(RowKernelTest, DistanceIsEquationOneIncludingTheLargest) {
  // Black against white: D^2 = 3 * 255^2 = 195075, beyond 16 bits.
  const int width = 64;
  std::vector<std::uint8_t> black(3 * width, 0), white(3 * width, 255);
  std::vector<float> d(width, 0.f);
  std::vector<std::uint16_t> moving(width, 0), rows(width, 0);
  AccumulateDistanceRow(black.data(), white.data(), width, 194000, 3,
                        {d.data(), moving.data(), rows.data()}, GetParam());
  for (int x = 0; x < width; ++x) {
    EXPECT_FLOAT_EQ(d[x], std::sqrt(195075.0f));
    EXPECT_EQ(moving[x], 1);
    EXPECT_EQ(rows[x], 3);
  }
}

INSTANTIATE_TEST_SUITE_P(Levels, RowKernelTest, ::testing::ValuesIn(Levels()),
                         [](const auto& info) { return std::string(to_string(info.param)); });

TEST(RowKernelLevelTest, NamesEveryLevel) {
  EXPECT_EQ(to_string(SimdLevel::kScalar), "scalar");
  EXPECT_EQ(to_string(SimdLevel::kBaseline), "baseline");
  EXPECT_EQ(to_string(SimdLevel::kAvx2), "avx2");
  EXPECT_EQ(to_string(SimdLevel::kAvx512), "avx512");
}

}  // namespace
}  // namespace overwatch::vision::detail

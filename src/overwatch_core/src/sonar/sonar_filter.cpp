#include "overwatch/core/sonar/sonar_filter.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "overwatch/util/option_error.hpp"

namespace overwatch::sonar {
namespace {

constexpr std::size_t kMaxWindow = 1000;

// Mean of the finite per-sample minima of one side; +inf when there is none.
template <typename Samples>
double MeanOfEchoes(const Samples& samples, robot::SonarSide side) {
  double sum = 0;
  int count = 0;
  for (const auto& s : samples) {
    const double d = s.sides.Of(side);
    if (!std::isfinite(d)) continue;
    sum += d;
    ++count;
  }
  return count == 0 ? SideDistances::kNoEcho : sum / count;
}

// Least-squares slope of nearest(t) over the samples with an echo; 0 with fewer than two.
template <typename Samples>
double NearestSlope(const Samples& samples) {
  double n = 0, sum_t = 0, sum_d = 0, sum_tt = 0, sum_td = 0;
  const double t0 = samples.empty() ? 0 : samples.front().t_s;  // conditioning only
  for (const auto& s : samples) {
    const double d = s.sides.Min();
    if (!std::isfinite(d)) continue;
    const double t = s.t_s - t0;
    n += 1;
    sum_t += t;
    sum_d += d;
    sum_tt += t * t;
    sum_td += t * d;
  }
  const double denominator = n * sum_tt - sum_t * sum_t;
  if (n < 2 || denominator <= 0) return 0;
  return (n * sum_td - sum_t * sum_d) / denominator;
}

}  // namespace

void SonarFilterOptions::Validate() const {
  sonar.Validate();
  if (window < 1 || window > kMaxWindow) {
    throw util::OptionError("SonarFilterOptions.window", std::to_string(window),
                            "must be in [1, " + std::to_string(kMaxWindow) + "]");
  }
}

SonarFilter::SonarFilter(const robot::SonarLayout& layout, const SonarFilterOptions& options)
    : layout_(layout), options_(options) {
  options_.Validate();
}

bool SonarFilter::Add(const robot::SonarRing& ring, double t_s) {
  if (!std::isfinite(t_s)) return false;
  if (!window_.empty() && t_s <= window_.back().t_s) return false;
  window_.push_back({t_s, GroupBySide(ring, layout_, options_.sonar)});
  while (window_.size() > options_.window) window_.pop_front();
  return true;
}

FilteredSonar SonarFilter::Current() const {
  FilteredSonar out;
  out.smoothed.front_m = MeanOfEchoes(window_, robot::SonarSide::kFront);
  out.smoothed.rear_m = MeanOfEchoes(window_, robot::SonarSide::kRear);
  out.smoothed.left_m = MeanOfEchoes(window_, robot::SonarSide::kLeft);
  out.smoothed.right_m = MeanOfEchoes(window_, robot::SonarSide::kRight);
  out.nearest_m = out.smoothed.Min();
  out.closing_rate_mps = NearestSlope(window_);
  out.samples = window_.size();
  return out;
}

void SonarFilter::Reset() { window_.clear(); }

}  // namespace overwatch::sonar

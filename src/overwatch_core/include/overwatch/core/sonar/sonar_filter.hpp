#pragma once
// ProcessSonar (ARL-MR-589 3.2.2): smoothing over the last samples per side and the rate at
// which the nearest distance changes.
#include <cstddef>
#include <deque>

#include "overwatch/core/sonar/check_sonar.hpp"

namespace overwatch::sonar {

struct SonarFilterOptions {
  SonarOptions sonar;      // e.g. SonarOptions::Of(the robot's layout)
  std::size_t window = 5;  // the seed keeps the last five samples
  // Throws std::invalid_argument naming the field: sonar as SonarOptions::Validate, window in
  // [1, 1000].
  void Validate() const;
};

struct FilteredSonar {
  SideDistances smoothed;      // per side: mean of the valid per-sample side minima in the window;
                               // +infinity when the side had no echo in the whole window
  double nearest_m = SideDistances::kNoEcho;  // min over the smoothed sides
  // d(nearest)/dt over the window, m/s: the least-squares slope of each sample's nearest echo
  // against its time, over the samples that had an echo. Negative = approaching; 0 when fewer
  // than two samples in the window had an echo.
  double closing_rate_mps = 0;
  std::size_t samples = 0;     // samples currently in the window
};

class SonarFilter {
 public:
  // Rings have the geometry of `layout`. Throws util::OptionError when options are invalid.
  SonarFilter(const robot::SonarLayout& layout, const SonarFilterOptions& options);
  // Adds one ring taken at time t_s (seconds, monotonic). A sample that is not newer than the
  // newest one (older, or the same time), or whose time is not finite, is ignored; Add returns
  // false for it and true when the sample entered the window.
  bool Add(const robot::SonarRing& ring, double t_s);
  FilteredSonar Current() const;
  void Reset();

 private:
  struct Sample {
    double t_s;
    SideDistances sides;
  };
  robot::SonarLayout layout_;
  SonarFilterOptions options_;
  std::deque<Sample> window_;
};

}  // namespace overwatch::sonar

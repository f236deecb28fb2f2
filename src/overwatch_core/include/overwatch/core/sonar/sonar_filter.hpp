#pragma once
// ProcessSonar (ARL-MR-589 3.2.2): smoothing over the last samples per side and the rate at
// which the nearest distance changes.
#include <cstddef>
#include <deque>

#include "overwatch/core/sonar/check_sonar.hpp"

namespace overwatch::sonar {

struct SonarFilterOptions {
  SonarOptions sonar;
  std::size_t window = 5;  // the seed keeps the last five samples
  void Validate() const;
};

struct FilteredSonar {
  SideDistances smoothed;      // per side: mean of the valid per-sample side minima in the window;
                               // +infinity when the side had no echo in the whole window
  double nearest_m;            // min over the smoothed sides
  double closing_rate_mps;     // d(nearest_m)/dt over the window; negative = approaching; 0 when
                               // fewer than two samples with an echo
  std::size_t samples;         // samples currently in the window
};

class SonarFilter {
 public:
  explicit SonarFilter(const SonarFilterOptions& options = {});
  // Adds one ring taken at time t_s (seconds, monotonic). A sample older than the newest one is
  // ignored.
  void Add(const SonarRing& ring, double t_s);
  FilteredSonar Current() const;
  void Reset();

 private:
  struct Sample {
    double t_s;
    SideDistances sides;
  };
  SonarFilterOptions options_;
  std::deque<Sample> window_;
};

}  // namespace overwatch::sonar

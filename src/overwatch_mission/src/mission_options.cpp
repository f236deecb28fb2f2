#include "overwatch/mission/mission_options.hpp"

#include <string>

#include "overwatch/util/require.hpp"

namespace overwatch::mission {
namespace {

// Throws "MissionOptions.<field> = <value>: must be in [lo, hi]" unless lo <= value <= hi.
void RequireRange(const char* field, double value, double lo, double hi) {
  util::RequireInRange(std::string("MissionOptions.") + field, value, util::Range::Closed(lo, hi));
}

// The same for (0, hi].
void RequirePositive(const char* field, double value, double hi) {
  util::RequireInRange(std::string("MissionOptions.") + field, value, util::Range::OpenLow(0, hi));
}

}  // namespace

void TickRates::Validate() const {
  RequireRange("rates.physics_hz", physics_hz, 1.0, 1000.0);
  RequireRange("rates.behavior_hz", behavior_hz, 1.0, 1000.0);
  RequireRange("rates.sonar_hz", sonar_hz, 0.1, 1000.0);
  RequireRange("rates.odometry_hz", odometry_hz, 0.1, 1000.0);
  RequireRange("rates.camera_hz", camera_hz, 0.1, 1000.0);
  if (ladar_hz != 0.0) RequireRange("rates.ladar_hz (0 = off)", ladar_hz, 0.1, 1000.0);
}

void MissionOptions::Validate() const {
  rates.Validate();
  RequirePositive("max_sim_time_s", max_sim_time_s, 86400.0);
  RequirePositive("endpoint_radius_m", endpoint_radius_m, 20.0);
  RequireRange("realtime_factor", realtime_factor, 0.0, 1000.0);
  RequirePositive("progress_every_s", progress_every_s, 3600.0);
  metrics.Validate();
  channel.Validate();
  robots.Validate();
  sim.Validate();
}

}  // namespace overwatch::mission

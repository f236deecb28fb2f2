#include "overwatch/nodes/world/pacer.hpp"

#include <cassert>
#include <cmath>
#include <stdexcept>
#include <string>

namespace overwatch::nodes::world {
namespace {

void RequireIn(const char* field, double v, double lo, double hi, bool lo_open) {
  const bool ok = std::isfinite(v) && (lo_open ? v > lo : v >= lo) && v <= hi;
  if (!ok) {
    throw std::invalid_argument(std::string(field) + " = " + std::to_string(v) +
                                " out of range " + (lo_open ? "(" : "[") + std::to_string(lo) +
                                ", " + std::to_string(hi) + "]");
  }
}

}  // namespace

void PacerOptions::Validate() const {
  RequireIn("rtf", rtf, 0.0, 1000.0, true);
  RequireIn("step_s", step_s, 0.0, 1.0, true);
  RequireIn("max_lag_s", max_lag_s, step_s, 60.0, false);
}

Pacer::Pacer(const PacerOptions& options, std::int64_t start_wall_ns)
    : options_(options), origin_wall_ns_(start_wall_ns) {
  assert(options.rtf > 0 && options.step_s > 0);
}

std::int64_t Pacer::DueWallNs(std::int64_t step) const {
  const double wall_s = static_cast<double>(step - origin_step_) * options_.step_s / options_.rtf;
  return origin_wall_ns_ + static_cast<std::int64_t>(std::llround(wall_s * 1e9));
}

bool Pacer::StepDue(std::int64_t wall_ns) {
  const std::int64_t next = steps_ + 1;
  if (wall_ns < DueWallNs(next)) return false;
  const double behind_s =
      static_cast<double>(wall_ns - DueWallNs(next)) * 1e-9 * options_.rtf;
  if (behind_s > options_.max_lag_s) {
    lost_s_ += behind_s;
    origin_step_ = next;
    origin_wall_ns_ = wall_ns;
  }
  return true;
}

std::int64_t Pacer::WaitNs(std::int64_t wall_ns) const {
  const std::int64_t due = DueWallNs(steps_ + 1);
  return due > wall_ns ? due - wall_ns : 0;
}

}  // namespace overwatch::nodes::world

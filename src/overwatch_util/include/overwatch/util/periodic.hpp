#pragma once
// Multi-rate scheduling on integer nanoseconds of a run's clock. Every activity of a runner
// (physics, behavior, each sensor; the bridge's sensor publications) is a Periodic due at 0,
// T, 2T, ..., so rates that do not divide each other (50 Hz physics, 20 Hz behavior) still fire
// at their exact times and a run is reproducible bit for bit. Reads no clock.
#include <cstdint>

namespace overwatch::util {

class Periodic {
 public:
  // rate_hz in (0, 1e6]; precondition checked by the caller's Options::Validate (asserted).
  explicit Periodic(double rate_hz);

  bool Due(std::int64_t now_ns) const { return now_ns >= next_ns_; }
  // Marks the occurrence at now_ns as done; the next one is the first multiple of the period
  // after now_ns.
  void Done(std::int64_t now_ns);
  std::int64_t next_ns() const { return next_ns_; }
  std::int64_t period_ns() const { return period_ns_; }

 private:
  std::int64_t period_ns_;
  std::int64_t next_ns_ = 0;
};

}  // namespace overwatch::util

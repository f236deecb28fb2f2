#pragma once
// Real-time-factor pacing of fixed physics steps. Pure: the caller passes wall time in.
//
// Step k (k = 1, 2, ...) is due once rtf * (wall - start) >= k * step. When the caller falls
// behind by more than max_lag (sim seconds), the schedule is moved forward so that it does not
// burst to catch up: sim time is then lost, and the achieved factor is below the target.
#include <cstdint>

namespace overwatch::nodes::world {

struct PacerOptions {
  double rtf = 1.0;        // target sim seconds per wall second, (0, 1000]
  double step_s = 0.01;    // sim seconds per physics step, (0, 1]
  double max_lag_s = 0.2;  // sim seconds of backlog before rebasing, [step_s, 60]
  // Throws std::invalid_argument naming the field and its allowed range.
  void Validate() const;
};

class Pacer {
 public:
  // Precondition: options.Validate() passed (asserted).
  Pacer(const PacerOptions& options, std::int64_t start_wall_ns);

  // True when the next step is due at wall_ns. May rebase the schedule when too far behind.
  bool StepDue(std::int64_t wall_ns);
  void StepDone() { ++steps_; }
  // Wall nanoseconds from wall_ns until the next step is due (0 when due now).
  std::int64_t WaitNs(std::int64_t wall_ns) const;

  std::int64_t steps() const { return steps_; }
  double sim_time_s() const { return static_cast<double>(steps_) * options_.step_s; }
  // Sim seconds dropped by rebasing so far.
  double lost_s() const { return lost_s_; }

 private:
  std::int64_t DueWallNs(std::int64_t step) const;

  PacerOptions options_;
  std::int64_t origin_wall_ns_;  // wall time at which step `origin_step_` was due
  std::int64_t origin_step_ = 0;
  std::int64_t steps_ = 0;
  double lost_s_ = 0;
};

}  // namespace overwatch::nodes::world

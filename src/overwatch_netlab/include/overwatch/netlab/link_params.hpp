#pragma once
// One direction of one robot's link in the network lab (docs/network.md): what is asked, in sim
// units, and what is applied, in wall units at a real-time factor.
//
// A robot's link joins its namespace to the lab's bridge. Everything the robot sends over DDS
// crosses its link once going up, everything it receives once coming down; so robot to robot
// crosses the sender's up and the receiver's down direction, robot to base one direction only.
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>

namespace overwatch::netlab {

enum class Direction { kUp, kDown };  // up: robot -> lab; down: lab -> robot
enum class Order { kKeep, kReorder };  // under jitter: never overtake / may overtake

std::string_view to_string(Direction d);
std::string_view to_string(Order o);

// A link option that cannot be applied; what() is one line naming the option, key and value.
class LinkSpecError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

// Limits of the values (inclusive).
inline constexpr double kMaxDelayMs = 60000;
inline constexpr double kMaxRateKbit = 10000000;

// As asked, in sim time: delays in sim milliseconds, rate in kbit per sim second.
struct LinkParams {
  double delay_ms = 0;   // added one-way delay, [0, kMaxDelayMs]
  double jitter_ms = 0;  // each delay uniform in [delay_ms - jitter_ms, delay_ms + jitter_ms]; <= delay_ms
  double loss = 0;       // probability that a packet is dropped, [0, 1]
  double rate_kbit = 0;  // bandwidth; 0: unlimited, else [1, kMaxRateKbit]
  Order order = Order::kKeep;

  bool operator==(const LinkParams& o) const {
    return delay_ms == o.delay_ms && jitter_ms == o.jitter_ms && loss == o.loss &&
           rate_kbit == o.rate_kbit && order == o.order;
  }
};

// Throws LinkSpecError when the value of KEY (delay_ms, jitter_ms, loss, rate_kbit) is out of
// range; `where` names the link or option.
void ValidateValue(const std::string& key, double v, const std::string& where);

// Every value, and jitter_ms <= delay_ms. Throws LinkSpecError.
void Validate(const LinkParams& p, const std::string& where);

// As applied on the wall clock at real-time factor rtf (sim seconds per wall second): delays
// divided by rtf, rate multiplied by it, so that the link looks the same in sim time.
struct WallLink {
  std::int64_t delay_us = 0;
  std::int64_t jitter_us = 0;
  double loss = 0;
  std::int64_t rate_kbit = 0;  // 0: unlimited; else at least 1
  Order order = Order::kKeep;
  std::uint64_t seed = 0;      // of the jitter draws

  // The direction needs a delayer (a queue): for delay or jitter, and going up also for loss,
  // so that the drop happens after the sender's send() returned (see docs/network.md, "Loss").
  bool NeedsDelayer(Direction d) const {
    return delay_us > 0 || jitter_us > 0 || (d == Direction::kUp && loss > 0);
  }
};

WallLink ToWall(const LinkParams& p, double rtf, std::uint64_t seed);

// The jitter seed of one link direction, from the run's seed: distinct per robot and direction,
// the same in every run with the same seed.
std::uint64_t LinkSeed(std::uint64_t run_seed, const std::string& robot, Direction d);

}  // namespace overwatch::netlab

#pragma once
// The in-process message medium of `overwatch mission`: one broadcast line per robot carrying
// protocol::RobotMessage (ARL-MR-589 2.1), with configurable delay, jitter and seeded loss so
// that QoS experiments are fast and exactly repeatable. Like the seed's information server it
// guarantees nothing: a message may be late or lost.
//
// Time is passed in (nanoseconds on the run's clock); the channel never reads a clock.
// Deterministic: the same options, seed and call sequence give the same deliveries.
#include <cstdint>
#include <deque>
#include <functional>
#include <limits>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "overwatch/core/protocol/robot_message.hpp"

namespace overwatch::mission {

struct ChannelOptions {
  double delay_s = 0.0;           // fixed latency of every delivery, [0, 60]
  double jitter_s = 0.0;          // extra latency drawn uniformly from [0, jitter_s], [0, 60]
  double loss_probability = 0.0;  // chance that one delivery is lost, [0, 1]
  std::uint64_t seed = 0;         // seeds jitter and loss
  // Throws std::invalid_argument naming the field and its allowed range.
  void Validate() const;
};

// Decides, for a test or an experiment, that a message is lost for every subscriber. index is
// the 1-based number of the message among all messages published on all lines.
using DropPredicate = std::function<bool(std::uint64_t index, const protocol::RobotMessage&)>;

// Counters over the channel's life. sent counts published messages; received and dropped count
// deliveries (one per subscriber, i.e. per other line), so with two robots each is per message.
struct ChannelCounts {
  std::uint64_t sent = 0;
  std::uint64_t received = 0;
  std::uint64_t dropped = 0;
  std::uint64_t in_flight = 0;  // deliveries scheduled but not yet received
};

class MessageChannel {
 public:
  // lines: one per robot, by robot name; every robot subscribes to every line but its own.
  // Throws std::invalid_argument for invalid options, an empty or duplicated line name.
  MessageChannel(const std::vector<std::string>& lines, const ChannelOptions& options);

  // Replaces the drop hook (empty function: none). Applies to messages published afterwards.
  void SetDropPredicate(DropPredicate predicate);
  // Convenience hook: drop exactly the k-th published message (k >= 1).
  void DropNth(std::uint64_t k);

  // Publishes on `line` at now_ns. Each other line's subscriber gets it at
  // now_ns + delay + jitter, never before an earlier message of the same line (order is kept
  // per line). Throws std::out_of_range for an unknown line.
  void Publish(const std::string& line, const protocol::RobotMessage& message,
               std::int64_t now_ns);

  // Everything due for `subscriber` at now_ns, ordered by delivery time, then publication.
  // Throws std::out_of_range for an unknown subscriber.
  std::vector<protocol::RobotMessage> Receive(const std::string& subscriber,
                                              std::int64_t now_ns);

  const ChannelCounts& counts() const { return counts_; }
  std::uint64_t published() const { return counts_.sent; }

 private:
  struct Pending {
    std::int64_t due_ns;  // equal due times keep publication order
    protocol::RobotMessage message;
  };
  struct Line {
    std::int64_t last_due_ns = std::numeric_limits<std::int64_t>::min();  // ordering floor
  };
  double NextUnit();  // uniform in [0, 1), from the seeded engine, portable
  std::int64_t DrawDelayNs();

  ChannelOptions options_;
  std::vector<std::string> lines_;
  std::map<std::string, std::deque<Pending>> inbox_;             // by subscriber, sorted by due
  std::map<std::pair<std::string, std::string>, Line> order_;    // (sender, subscriber)
  DropPredicate drop_;
  std::mt19937_64 engine_;
  ChannelCounts counts_;
};

}  // namespace overwatch::mission

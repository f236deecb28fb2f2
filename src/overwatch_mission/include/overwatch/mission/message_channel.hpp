#pragma once
// The in-process message medium of `overwatch mission`: one broadcast line per robot carrying
// protocol::RobotMessage (ARL-MR-589 2.1), or any other message type (the cover sightings of
// issue 12 travel on a BasicChannel<map::CoverSighting> of their own), with configurable delay,
// jitter and seeded loss so that QoS experiments are fast and exactly repeatable. Like the seed's information server it
// guarantees nothing: a message may be late or lost.
//
// Time is passed in (nanoseconds on the run's clock); the channel never reads a clock.
// Deterministic: the same options, seed and call sequence give the same deliveries.
#include <cstdint>
#include <deque>
#include <functional>
#include <limits>
#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <stdexcept>
#include <utility>
#include <random>
#include <string>
#include <vector>

#include "overwatch/core/map/cover_fusion.hpp"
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
template <class Message>
using BasicDropPredicate = std::function<bool(std::uint64_t index, const Message&)>;
using DropPredicate = BasicDropPredicate<protocol::RobotMessage>;

// Counters over the channel's life. sent counts published messages; received and dropped count
// deliveries (one per subscriber, i.e. per other line), so with two robots each is per message.
struct ChannelCounts {
  std::uint64_t sent = 0;
  std::uint64_t received = 0;
  std::uint64_t dropped = 0;
  std::uint64_t in_flight = 0;  // deliveries scheduled but not yet received
};

template <class Message>
class BasicChannel {
 public:
  // lines: one per robot, by robot name; every robot subscribes to every line but its own.
  // Throws std::invalid_argument for invalid options, an empty or duplicated line name.
  BasicChannel(const std::vector<std::string>& lines, const ChannelOptions& options)
      : options_(options), lines_(lines), engine_(options.seed) {
    options_.Validate();
    std::set<std::string> unique;
    for (const auto& line : lines_) {
      if (line.empty() || !unique.insert(line).second) {
        throw std::invalid_argument("MessageChannel: empty or duplicated line name '" + line + "'");
      }
      inbox_[line];
    }
  }

  // Replaces the drop hook (empty function: none). Applies to messages published afterwards.
  void SetDropPredicate(BasicDropPredicate<Message> predicate) { drop_ = std::move(predicate); }
  // Convenience hook: drop exactly the k-th published message (k >= 1).
  void DropNth(std::uint64_t k) {
    SetDropPredicate([k](std::uint64_t index, const Message&) { return index == k; });
  }

  // Publishes on `line` at now_ns. Each other line's subscriber gets it at
  // now_ns + delay + jitter, never before an earlier message of the same line (order is kept
  // per line). Throws std::out_of_range for an unknown line.
  void Publish(const std::string& line, const Message& message, std::int64_t now_ns) {
    if (inbox_.find(line) == inbox_.end()) {
      throw std::out_of_range("MessageChannel: unknown line '" + line + "'");
    }
    const std::uint64_t index = ++counts_.sent;
    const bool hooked = drop_ && drop_(index, message);
    for (const auto& subscriber : lines_) {
      if (subscriber == line) continue;
      // Both draws happen for every delivery so that the loss setting never shifts the jitter
      // sequence (and vice versa) between two experiments.
      const bool lost = NextUnit() < options_.loss_probability;
      const std::int64_t delay_ns = DrawDelayNs();
      if (hooked || lost) {
        ++counts_.dropped;
        continue;
      }
      Line& order = order_[{line, subscriber}];
      const std::int64_t due_ns = std::max(now_ns + delay_ns, order.last_due_ns);
      order.last_due_ns = due_ns;
      auto& queue = inbox_[subscriber];
      const auto after = std::upper_bound(
          queue.begin(), queue.end(), due_ns,
          [](std::int64_t due, const Pending& p) { return due < p.due_ns; });
      queue.insert(after, Pending{due_ns, message});
      ++counts_.in_flight;
    }
  }

  // Everything due for `subscriber` at now_ns, ordered by delivery time, then publication.
  // Throws std::out_of_range for an unknown subscriber.
  std::vector<Message> Receive(const std::string& subscriber, std::int64_t now_ns) {
    const auto it = inbox_.find(subscriber);
    if (it == inbox_.end()) {
      throw std::out_of_range("MessageChannel: unknown subscriber '" + subscriber + "'");
    }
    std::vector<Message> due;
    auto& queue = it->second;
    while (!queue.empty() && queue.front().due_ns <= now_ns) {
      due.push_back(std::move(queue.front().message));
      queue.pop_front();
    }
    counts_.received += due.size();
    counts_.in_flight -= due.size();
    return due;
  }

  const ChannelCounts& counts() const { return counts_; }
  std::uint64_t published() const { return counts_.sent; }

 private:
  struct Pending {
    std::int64_t due_ns;  // equal due times keep publication order
    Message message;
  };
  struct Line {
    std::int64_t last_due_ns = std::numeric_limits<std::int64_t>::min();  // ordering floor
  };
  // Uniform in [0, 1) from 53 random bits; unlike std::uniform_real_distribution this is the
  // same on every standard library, so runs are comparable across machines.
  double NextUnit() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  std::int64_t DrawDelayNs() {
    const double delay_s = options_.delay_s + options_.jitter_s * NextUnit();
    return static_cast<std::int64_t>(std::llround(delay_s * 1e9));
  }

  ChannelOptions options_;
  std::vector<std::string> lines_;
  std::map<std::string, std::deque<Pending>> inbox_;             // by subscriber, sorted by due
  std::map<std::pair<std::string, std::string>, Line> order_;    // (sender, subscriber)
  BasicDropPredicate<Message> drop_;
  std::mt19937_64 engine_;
  ChannelCounts counts_;
};

using MessageChannel = BasicChannel<protocol::RobotMessage>;
using CoverChannel = BasicChannel<map::CoverSighting>;

}  // namespace overwatch::mission

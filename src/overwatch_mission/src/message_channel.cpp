#include "overwatch/mission/message_channel.hpp"

#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>
#include <utility>

#include "overwatch/util/require.hpp"

namespace overwatch::mission {
namespace {

// Throws "ChannelOptions.<field> = <value>: must be in [lo, hi]" unless lo <= value <= hi.
void RequireRange(const char* field, double value, double lo, double hi) {
  util::RequireInRange(std::string("ChannelOptions.") + field, value, util::Range::Closed(lo, hi));
}

}  // namespace

void ChannelOptions::Validate() const {
  RequireRange("delay_s", delay_s, 0.0, 60.0);
  RequireRange("jitter_s", jitter_s, 0.0, 60.0);
  RequireRange("loss_probability", loss_probability, 0.0, 1.0);
}

MessageChannel::MessageChannel(const std::vector<std::string>& lines,
                               const ChannelOptions& options)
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

void MessageChannel::SetDropPredicate(DropPredicate predicate) { drop_ = std::move(predicate); }

void MessageChannel::DropNth(std::uint64_t k) {
  SetDropPredicate([k](std::uint64_t index, const protocol::RobotMessage&) { return index == k; });
}

double MessageChannel::NextUnit() {
  // 53 random bits -> [0, 1); unlike std::uniform_real_distribution this is the same on every
  // standard library, so runs are comparable across machines.
  return static_cast<double>(engine_() >> 11) * 0x1.0p-53;
}

std::int64_t MessageChannel::DrawDelayNs() {
  const double delay_s = options_.delay_s + options_.jitter_s * NextUnit();
  return static_cast<std::int64_t>(std::llround(delay_s * 1e9));
}

void MessageChannel::Publish(const std::string& line, const protocol::RobotMessage& message,
                             std::int64_t now_ns) {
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

std::vector<protocol::RobotMessage> MessageChannel::Receive(const std::string& subscriber,
                                                            std::int64_t now_ns) {
  const auto it = inbox_.find(subscriber);
  if (it == inbox_.end()) {
    throw std::out_of_range("MessageChannel: unknown subscriber '" + subscriber + "'");
  }
  std::vector<protocol::RobotMessage> due;
  auto& queue = it->second;
  while (!queue.empty() && queue.front().due_ns <= now_ns) {
    due.push_back(std::move(queue.front().message));
    queue.pop_front();
  }
  counts_.received += due.size();
  counts_.in_flight -= due.size();
  return due;
}

}  // namespace overwatch::mission

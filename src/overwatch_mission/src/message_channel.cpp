#include "overwatch/mission/message_channel.hpp"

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

}  // namespace overwatch::mission

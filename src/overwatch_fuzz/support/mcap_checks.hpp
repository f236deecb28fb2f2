#pragma once
// Shared by the MCAP targets: every message of a reader, in the order the cursor yields it.
#include <cstdint>
#include <vector>

#include "overwatch/bag/mcap_reader.hpp"

namespace overwatch::fuzz {

struct ReadMessage {
  bag::ChannelId channel = 0;
  std::uint32_t sequence = 0;
  bag::Timestamp log_time = 0;
  bag::Timestamp publish_time = 0;
  bag::Bytes data;
  bool operator==(const ReadMessage& o) const {
    return channel == o.channel && sequence == o.sequence && log_time == o.log_time &&
           publish_time == o.publish_time && data == o.data;
  }
};

// Reads every message with options and checks what the cursor promises on the way: log times
// never decrease, every message's channel is the reader's and its schema is the channel's (null
// exactly for schema id 0), and only the channels and times asked for come back. Throws
// McapError as the cursor does.
std::vector<ReadMessage> ReadAll(const bag::McapReader& reader, const bag::ReadOptions& options = {});

}  // namespace overwatch::fuzz

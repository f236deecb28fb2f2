#include "mcap_checks.hpp"

#include <string>

#include "fuzz_check.hpp"

namespace overwatch::fuzz {

std::vector<ReadMessage> ReadAll(const bag::McapReader& reader, const bag::ReadOptions& options) {
  std::vector<ReadMessage> out;
  bag::MessageCursor cursor = reader.Messages(options);
  while (std::optional<bag::MessageView> v = cursor.Next()) {
    const bag::Message& m = v->message;
    OW_FUZZ_CHECK(v->channel != nullptr && v->channel->id == m.channel_id &&
                      reader.channels().count(m.channel_id) == 1,
                  "message on channel " + std::to_string(m.channel_id));
    const bag::SchemaId schema = v->channel->schema_id;
    OW_FUZZ_CHECK(schema == 0 ? v->schema == nullptr : v->schema != nullptr && v->schema->id == schema,
                  "channel " + std::to_string(m.channel_id) + " schema " + std::to_string(schema));
    OW_FUZZ_CHECK(out.empty() || out.back().log_time <= m.log_time,
                  "log time " + std::to_string(m.log_time) + " after " +
                      std::to_string(out.back().log_time));
    OW_FUZZ_CHECK(!options.channels || options.channels->count(m.channel_id) == 1,
                  "unasked channel " + std::to_string(m.channel_id));
    OW_FUZZ_CHECK(m.log_time >= options.start_time && m.log_time <= options.end_time,
                  "log time " + std::to_string(m.log_time) + " outside the range asked for");
    out.push_back({m.channel_id, m.sequence, m.log_time, m.publish_time, m.data});
  }
  return out;
}

}  // namespace overwatch::fuzz

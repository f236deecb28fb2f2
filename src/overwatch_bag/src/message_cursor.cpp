#include <algorithm>

#include "overwatch/bag/mcap_reader.hpp"

namespace overwatch::bag {

MessageCursor::MessageCursor(const McapReader& reader, ReadOptions options)
    : reader_(reader), options_(std::move(options)) {
  for (const auto& block : reader_.blocks()) {
    if (Wanted(block)) blocks_.push_back(&block);
  }
  std::stable_sort(blocks_.begin(), blocks_.end(), [](const DataBlock* a, const DataBlock* b) {
    return a->start_time < b->start_time;
  });
}

bool MessageCursor::Wanted(const DataBlock& block) const {
  if (block.end_time < options_.start_time || block.start_time > options_.end_time) return false;
  if (!options_.channels || block.channels.empty()) return true;
  return std::any_of(block.channels.begin(), block.channels.end(),
                     [&](ChannelId c) { return options_.channels->count(c) > 0; });
}

void MessageCursor::Load(const DataBlock& block) {
  std::uint64_t index = 0;
  for (auto& m : reader_.ReadBlock(block, buffers_)) {
    const std::uint64_t at = index++;
    if (m.log_time < options_.start_time || m.log_time > options_.end_time) continue;
    if (options_.channels && options_.channels->count(m.channel_id) == 0) continue;
    const Timestamp t = m.log_time;
    heap_.push(Pending{t, block.offset, at, std::move(m)});
  }
}

std::optional<MessageView> MessageCursor::Next() {
  // A block may hold a message older than the heap's oldest only if it starts no later.
  while (next_block_ < blocks_.size() &&
         (heap_.empty() || blocks_[next_block_]->start_time <= heap_.top().log_time)) {
    Load(*blocks_[next_block_++]);
  }
  if (heap_.empty()) return std::nullopt;
  MessageView view;
  view.message = std::move(const_cast<Pending&>(heap_.top()).message);
  heap_.pop();
  view.channel = &reader_.channels().at(view.message.channel_id);
  const auto schema = reader_.schemas().find(view.channel->schema_id);
  view.schema = schema == reader_.schemas().end() ? nullptr : &schema->second;
  return view;
}

}  // namespace overwatch::bag

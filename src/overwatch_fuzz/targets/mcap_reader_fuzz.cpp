// McapReader::ParseFrom on any bytes (mcap_reader.hpp, docs/bags.md), then everything a tool
// does with a reader: metadata, bag info, every message, and a filtered read. The contract: a
// McapError with a one-line message, at opening or at any later read, never another exception,
// a crash or unbounded memory (the replay and runs set -malloc_limit_mb and -rss_limit_mb, so
// a lying size that allocates is a failure); the cursor's promises (mcap_checks.hpp); and a
// read restricted to one channel and a time window yields exactly those messages of the full
// read, in the same order.
#include <cstdint>
#include <optional>
#include <set>
#include <string>
#include <typeinfo>

#include "fuzz_check.hpp"
#include "mcap_checks.hpp"
#include "overwatch/bag/bag_info.hpp"
#include "overwatch/bag/mcap_reader.hpp"

namespace {

using namespace overwatch;

void ReadEverything(const bag::McapReader& reader) {
  reader.ReadMetadata();
  bag::FormatBagInfo(bag::DescribeBag(reader, "fuzz.mcap"));
  const std::vector<fuzz::ReadMessage> all = fuzz::ReadAll(reader);
  if (all.empty()) return;
  bag::ReadOptions some;
  some.channels = std::set<bag::ChannelId>{all[all.size() / 2].channel};
  some.start_time = all[all.size() / 4].log_time;
  some.end_time = all[all.size() * 3 / 4].log_time;
  std::vector<fuzz::ReadMessage> want;
  for (const fuzz::ReadMessage& m : all) {
    if (some.channels->count(m.channel) && m.log_time >= some.start_time &&
        m.log_time <= some.end_time) {
      want.push_back(m);
    }
  }
  try {
    OW_FUZZ_CHECK(fuzz::ReadAll(reader, some) == want, "the filtered read differs from the full one");
  } catch (const bag::McapError& e) {
    fuzz::Fail(std::string("the full read succeeds, the filtered one throws: ") + e.what());
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const bag::McapReader reader = bag::McapReader::ParseFrom(bag::Bytes(data, data + size));
    ReadEverything(reader);
  } catch (const bag::McapError& e) {
    fuzz::ExpectOneLine(e, "McapError");
  } catch (const std::exception& e) {
    fuzz::Fail(std::string("the reader threw ") + typeid(e).name() + ", not McapError: " + e.what());
  }
  return 0;
}

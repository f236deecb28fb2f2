// The writer -> reader round trip (mcap_writer.hpp, mcap_reader.hpp). The input drives a
// McapWriter (compression, chunk size, profile, then up to 64 of: add a schema, add a channel,
// write a message, add metadata, flush the chunk), the file is closed and read back twice:
// through its summary and by the linear scan (the footer's summary fields zeroed: a file
// without summary). Both must give back the header, every schema, channel and metadata record,
// and every message in log-time order (ties in write order), with the statistics counting them.
#include <fuzzer/FuzzedDataProvider.h>
#include <stdlib.h>
#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <string>
#include <vector>

#include "fuzz_check.hpp"
#include "mcap_checks.hpp"
#include "overwatch/bag/mcap_reader.hpp"
#include "overwatch/bag/mcap_writer.hpp"

namespace {

using namespace overwatch;
namespace fs = std::filesystem;

// One file in a directory of this process, removed at exit.
class Scratch {
 public:
  Scratch() {
    std::string pattern = (fs::temp_directory_path() / "overwatch_fuzz_mcap_XXXXXX").string();
    if (mkdtemp(pattern.data()) == nullptr) fuzz::Fail("mkdtemp failed");
    dir_ = pattern;
  }
  ~Scratch() {
    std::error_code ignored;
    fs::remove_all(dir_, ignored);
  }
  fs::path file() const { return dir_ / "roundtrip.mcap"; }

 private:
  fs::path dir_;
};

struct Written {
  std::string profile;
  std::map<bag::SchemaId, bag::Schema> schemas;
  std::map<bag::ChannelId, bag::Channel> channels;
  std::vector<bag::Metadata> metadata;
  std::vector<fuzz::ReadMessage> messages;  // write order
};

bag::StringMap SomeMap(FuzzedDataProvider& in) {
  bag::StringMap m;
  const int n = in.ConsumeIntegralInRange(0, 3);
  for (int i = 0; i < n; ++i) m[in.ConsumeRandomLengthString(12)] = in.ConsumeRandomLengthString(24);
  return m;
}

void Script(FuzzedDataProvider& in, bag::McapWriter& w, Written& out) {
  std::vector<bag::ChannelId> channel_ids;
  for (int step = 0; step < 64 && in.remaining_bytes() > 0; ++step) {
    switch (in.ConsumeIntegralInRange(0, 4)) {
      case 0: {
        bag::Schema s;
        s.name = in.ConsumeRandomLengthString(24);
        s.encoding = in.ConsumeRandomLengthString(12);
        const std::string d = in.ConsumeRandomLengthString(64);
        s.data.assign(d.begin(), d.end());
        s.id = w.AddSchema(s.name, s.encoding, s.data);
        out.schemas[s.id] = s;
        break;
      }
      case 1: {
        bag::Channel c;
        c.topic = in.ConsumeRandomLengthString(24);
        c.message_encoding = in.ConsumeRandomLengthString(12);
        const auto pick = in.ConsumeIntegralInRange<std::size_t>(0, out.schemas.size());
        c.schema_id = pick == 0 ? 0 : std::next(out.schemas.begin(), static_cast<long>(pick - 1))->first;
        c.metadata = SomeMap(in);
        c.id = w.AddChannel(c.topic, c.message_encoding, c.schema_id, c.metadata);
        out.channels[c.id] = c;
        channel_ids.push_back(c.id);
        break;
      }
      case 2: {
        if (channel_ids.empty()) break;
        fuzz::ReadMessage m;
        m.channel = channel_ids[in.ConsumeIntegralInRange<std::size_t>(0, channel_ids.size() - 1)];
        m.sequence = in.ConsumeIntegral<std::uint32_t>();
        m.log_time = in.ConsumeIntegral<bag::Timestamp>();
        m.publish_time = in.ConsumeIntegral<bag::Timestamp>();
        const std::string d = in.ConsumeRandomLengthString(2048);
        m.data.assign(d.begin(), d.end());
        w.Write(m.channel, m.sequence, m.log_time, m.publish_time, m.data.data(), m.data.size());
        out.messages.push_back(m);
        break;
      }
      case 3: {
        bag::Metadata md{in.ConsumeRandomLengthString(16), SomeMap(in)};
        w.AddMetadata(md);
        out.metadata.push_back(md);
        break;
      }
      default: w.FlushChunk(); break;
    }
  }
}

bool SameSchema(const bag::Schema& a, const bag::Schema& b) {
  return a.id == b.id && a.name == b.name && a.encoding == b.encoding && a.data == b.data;
}
bool SameChannel(const bag::Channel& a, const bag::Channel& b) {
  return a.id == b.id && a.schema_id == b.schema_id && a.topic == b.topic &&
         a.message_encoding == b.message_encoding && a.metadata == b.metadata;
}

void Compare(const bag::McapReader& r, const Written& w, const char* how) {
  const std::string where = std::string(how) + ": ";
  OW_FUZZ_CHECK(r.header().profile == w.profile && r.header().library == "overwatch_bag", where);
  OW_FUZZ_CHECK(std::equal(r.schemas().begin(), r.schemas().end(), w.schemas.begin(), w.schemas.end(),
                           [](const auto& a, const auto& b) { return SameSchema(a.second, b.second); }),
                where + "schemas differ");
  OW_FUZZ_CHECK(std::equal(r.channels().begin(), r.channels().end(), w.channels.begin(),
                           w.channels.end(),
                           [](const auto& a, const auto& b) { return SameChannel(a.second, b.second); }),
                where + "channels differ");
  const std::vector<bag::Metadata> md = r.ReadMetadata();
  OW_FUZZ_CHECK(std::equal(md.begin(), md.end(), w.metadata.begin(), w.metadata.end(),
                           [](const auto& a, const auto& b) {
                             return a.name == b.name && a.metadata == b.metadata;
                           }),
                where + "metadata differ");
  std::vector<fuzz::ReadMessage> want = w.messages;
  std::stable_sort(want.begin(), want.end(),
                   [](const auto& a, const auto& b) { return a.log_time < b.log_time; });
  const std::vector<fuzz::ReadMessage> got = fuzz::ReadAll(r);
  if (got != want) {
    std::size_t i = 0;
    while (i < got.size() && i < want.size() && got[i] == want[i]) ++i;
    const auto text = [](const std::vector<fuzz::ReadMessage>& v, std::size_t at) {
      if (at >= v.size()) return std::string("(none)");
      return "channel " + std::to_string(v[at].channel) + " seq " + std::to_string(v[at].sequence) +
             " log " + std::to_string(v[at].log_time) + " pub " +
             std::to_string(v[at].publish_time) + " " + std::to_string(v[at].data.size()) + " B";
    };
    fuzz::Fail(where + "messages differ at " + std::to_string(i) + " of " +
               std::to_string(want.size()) + " (read " + std::to_string(got.size()) + "): read " +
               text(got, i) + ", written " + text(want, i));
  }
  OW_FUZZ_CHECK(r.statistics().message_count == want.size(), where + "message count");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const Scratch scratch;
  FuzzedDataProvider in(data, size);
  bag::McapWriterOptions options;
  options.compression = static_cast<bag::Compression>(in.ConsumeIntegralInRange(0, 2));
  options.zstd_level = in.ConsumeIntegralInRange(1, 3);
  options.chunk_size = in.ConsumeIntegralInRange<std::size_t>(1024, 16 * 1024);
  Written w;
  w.profile = options.profile = in.ConsumeRandomLengthString(8);
  try {
    bag::McapWriter writer(scratch.file(), options);
    Script(in, writer, w);
    writer.Close();
  } catch (const std::exception& e) {
    fuzz::Fail(std::string("the writer refuses a valid script: ") + e.what());
  }
  std::ifstream file(scratch.file(), std::ios::binary);
  bag::Bytes bytes((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  try {
    Compare(bag::McapReader::ParseFrom(bytes), w, "indexed");
    // Footer = opcode, length, then the 20 bytes zeroed here (summary_start,
    // summary_offset_start, summary_crc), then the magic.
    const auto fields = bytes.end() - static_cast<long>(bag::kMagic.size() + 20);
    std::fill(fields, fields + 20, 0);
    const bag::McapReader scanned = bag::McapReader::ParseFrom(bytes);
    OW_FUZZ_CHECK(!scanned.indexed(), "a file without summary reads as indexed");
    Compare(scanned, w, "scanned");
  } catch (const bag::McapError& e) {
    fuzz::Fail(std::string("the reader refuses a file the writer wrote: ") + e.what());
  }
  return 0;
}

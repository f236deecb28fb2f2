// `overwatch bag play`: every channel of a ROS 2 MCAP bag republished on its topic with the QoS
// its writers offered when it was recorded, message by message at the recorded log-time
// spacing (scaled by --rate), the bytes exactly as recorded (docs/bags.md, "Playing").
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <map>
#include <memory>
#include <set>
#include <thread>

#include "bag_types.hpp"
#include "commands.hpp"
#include "names.hpp"
#include "overwatch/bag/mcap_reader.hpp"
#include "overwatch/bag/mcap_writer.hpp"
#include "overwatch/dds/errors.hpp"
#include "overwatch/dds/raw.hpp"
#include "overwatch/dds/type_hash.hpp"

namespace overwatch::cli {

namespace {

using SteadyClock = std::chrono::steady_clock;

// Samples over this go out as large samples (one UDP datagram is 64 KiB).
constexpr std::size_t kLargeSampleBytes = 60000;

struct Track {
  std::string topic;  // ROS 2 name
  std::unique_ptr<dds::RawWriter> writer;
};

// Sleeps until `when` or a stop request, in short slices. False when stopped.
bool SleepUntil(const Context& c, SteadyClock::time_point when) {
  while (!c.stop->load()) {
    const auto now = SteadyClock::now();
    if (now >= when) return true;
    std::this_thread::sleep_for(std::min<SteadyClock::duration>(when - now, std::chrono::milliseconds(50)));
  }
  return false;
}

std::map<bag::ChannelId, Track> OpenTracks(const Context& c, const BagPlayOptions& o,
                                           const bag::McapReader& reader,
                                           const dds::Participant& participant) {
  // The largest sample of each channel decides whether it goes out as a large sample.
  std::map<bag::ChannelId, std::size_t> largest;
  auto cursor = reader.Messages();
  while (auto m = cursor.Next()) {
    auto& l = largest[m->message.channel_id];
    l = std::max(l, m->message.data.size());
  }
  std::set<std::string> wanted;  // DDS names
  for (const std::string& t : o.topics) {
    const auto dds_name = DdsTopicName(t);
    if (!dds_name) throw UsageError("bag play: --topics \"" + t + "\": not a valid ROS 2 topic name");
    wanted.insert(*dds_name);
  }
  std::map<bag::ChannelId, Track> tracks;
  for (const auto& [id, channel] : reader.channels()) {
    const auto channel_dds = DdsTopicName(channel.topic);
    if (!wanted.empty() && (!channel_dds || wanted.count(*channel_dds) == 0)) continue;
    const std::string where = o.file + ": channel " + std::to_string(id) + " (" + channel.topic + ")";
    if (channel.message_encoding != bag::kCdrEncoding) {
      throw UsageError("bag play: " + where + ": message encoding \"" + channel.message_encoding +
                       "\" (only cdr is played)");
    }
    const auto schema = reader.schemas().find(channel.schema_id);
    if (schema == reader.schemas().end() || schema->second.name.empty()) {
      throw UsageError("bag play: " + where + ": no schema, so no type to publish");
    }
    const auto dds_topic = DdsTopicName(channel.topic);
    if (!dds_topic) throw UsageError("bag play: " + where + ": not a valid ROS 2 topic name");
    std::vector<bag::RecordedQos> recorded;
    const std::string qos = bag::OfferedQosYamlOf(reader, channel);  // late writers' too
    if (!qos.empty()) {
      try {
        recorded = bag::ParseOfferedQosProfiles(qos);
      } catch (const std::invalid_argument& e) {
        throw UsageError("bag play: " + where + ": " + bag::kOfferedQosKey + ": " + e.what());
      }
    }
    const dds::QosProfile profile = PlaybackQos(recorded, largest[id] > kLargeSampleBytes);
    // The type hash the bag recorded, else ours for a type of the IDL.
    std::string type_hash(Ros2TypeHash(schema->second.name).value_or(""));
    const auto recorded_hash = channel.metadata.find(bag::kTypeHashKey);
    if (recorded_hash != channel.metadata.end() && dds::IsRihs01(recorded_hash->second)) {
      type_hash = recorded_hash->second;
    }
    Track t{channel.topic,
            std::make_unique<dds::RawWriter>(participant, *dds_topic,
                                             bag::DdsTypeName(schema->second.name), profile,
                                             dds::EventCallbacks{}, type_hash)};
    *c.err << "bag play: " << channel.topic << " (" << schema->second.name << ", "
           << dds::Describe(dds::EndpointQos::From(profile)) << ")\n";
    tracks.emplace(id, std::move(t));
  }
  return tracks;
}

}  // namespace

void BagPlay(const Context& c, const BagPlayOptions& o) {
  std::unique_ptr<bag::McapReader> reader;
  try {
    reader = std::make_unique<bag::McapReader>(bag::McapReader::Open(o.file));
  } catch (const bag::BagIoError& e) {  // names the file
    throw UsageError(std::string("bag play: ") + e.what());
  } catch (const bag::McapError& e) {  // names the byte
    throw UsageError("bag play: " + o.file + ": " + e.what());
  }
  dds::ParticipantOptions options = c.participant;
  options.ros_node = {};
  const dds::Participant participant(options);
  std::map<bag::ChannelId, Track> tracks;
  try {
    tracks = OpenTracks(c, o, *reader, participant);
  } catch (const bag::McapError& e) {
    throw UsageError("bag play: " + o.file + ": " + e.what());
  }
  for (const std::string& t : o.topics) {
    const auto dds_name = DdsTopicName(t);
    const bool found = std::any_of(tracks.begin(), tracks.end(), [&](const auto& kv) {
      return DdsTopicName(kv.second.topic) == dds_name;
    });
    if (!found) throw UsageError("bag play: --topics \"" + t + "\": not in " + o.file);
  }
  const bag::Statistics& stats = reader->statistics();
  const double bag_s = static_cast<double>(stats.message_end_time - stats.message_start_time) * 1e-9;
  *c.err << "bag play: " << o.file << ": " << stats.message_count << " messages, " << tracks.size()
         << " topics, " << bag_s << " s at rate " << o.rate << (o.loop ? ", looping" : "") << "\n";
  // Discovery: readers already running match the new writers before the first sample.
  if (!SleepUntil(c, SteadyClock::now() + std::chrono::duration_cast<SteadyClock::duration>(
                                             std::chrono::duration<double>(o.delay_s)))) {
    return;
  }
  std::uint64_t played = 0;
  bool stopped = false;
  const auto play_start = SteadyClock::now();
  do {
    const auto start = SteadyClock::now();
    auto next_progress = start + std::chrono::seconds(5);
    bag::ReadOptions only;
    only.channels.emplace();
    for (const auto& [id, track] : tracks) only.channels->insert(id);
    auto cursor = reader->Messages(only);
    std::optional<bag::Timestamp> first;
    try {
      while (auto m = cursor.Next()) {
        if (!first) first = m->message.log_time;
        const double offset_s = static_cast<double>(m->message.log_time - *first) * 1e-9 / o.rate;
        const auto when = start + std::chrono::duration_cast<SteadyClock::duration>(
                                      std::chrono::duration<double>(offset_s));
        if (!SleepUntil(c, when)) {
          stopped = true;
          break;
        }
        Track& track = tracks.at(m->message.channel_id);
        try {
          track.writer->Write(m->message.data.data(), m->message.data.size());
        } catch (const dds::InvalidSampleError& e) {
          throw UsageError("bag play: " + o.file + ": " + track.topic + " message " +
                           std::to_string(m->message.sequence) + ": " + e.what());
        }
        ++played;
        if (SteadyClock::now() >= next_progress) {
          char line[200];
          const double done_s = offset_s * o.rate;
          std::snprintf(line, sizeof line, "bag play: %.1f / %.1f s of the bag, %llu messages, ETA %.0f s\n",
                        done_s, bag_s, static_cast<unsigned long long>(played),
                        std::max(0.0, (bag_s - done_s) / o.rate));
          *c.err << line << std::flush;
          next_progress += std::chrono::seconds(5);
        }
      }
    } catch (const bag::McapError& e) {
      throw UsageError("bag play: " + o.file + ": " + e.what());
    }
  } while (o.loop && !stopped && !c.stop->load());
  // Reliable samples still in flight reach their readers while the writers live.
  SleepUntil(c, SteadyClock::now() + std::chrono::milliseconds(500));
  *c.out << "bag play: " << o.file << ": played " << played << " messages in "
         << static_cast<int>(std::chrono::duration<double>(SteadyClock::now() - play_start).count() * 10) / 10.0
         << " s\n";
}

}  // namespace overwatch::cli

// `overwatch bag record`: every ROS 2 topic (--all) or the ones named, subscribed as their
// writers are discovered (late joiners too), each sample written to an MCAP bag exactly as
// received, with its receive time as log time (docs/bags.md, "Recording").
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <regex>
#include <set>

#include "bag_types.hpp"
#include "commands.hpp"
#include "names.hpp"
#include "overwatch/bag/bag_info.hpp"
#include "overwatch/dds/discovery.hpp"
#include "overwatch/dds/raw.hpp"
#include "overwatch/dds/type_hash.hpp"

namespace overwatch::cli {

namespace {

using SteadyClock = std::chrono::steady_clock;

// Wakes the recording loop when any reader has data (on_data runs on a vendor thread: it only
// sets a flag).
class Doorbell {
 public:
  void Ring() {
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      rung_ = true;
    }
    cv_.notify_one();
  }
  void Wait(std::chrono::milliseconds timeout) {
    std::unique_lock<std::mutex> lock(mutex_);
    cv_.wait_for(lock, timeout, [&] { return rung_; });
    rung_ = false;
  }

 private:
  std::mutex mutex_;
  std::condition_variable cv_;
  bool rung_ = false;
};

struct Subscription {
  bag::ChannelId channel = 0;
  bool has_header = false;
  std::unique_ptr<dds::RawReader> reader;
  std::uint64_t count = 0;
  std::set<dds::Guid> writers;  // whose offers the bag has
};

bag::Compression ParseCompression(const std::string& name) {
  if (name == "none") return bag::Compression::kNone;
  if (name == "zstd") return bag::Compression::kZstd;
  if (name == "lz4") return bag::Compression::kLz4;
  throw UsageError("bag record: --compression \"" + name + "\": allowed: none, zstd, lz4");
}

std::int64_t WallNowNs() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

std::optional<std::regex> ExcludeRegex(const std::string& exclude) {
  if (exclude.empty()) return std::nullopt;
  try {
    return std::regex(exclude, std::regex::ECMAScript);
  } catch (const std::regex_error& e) {
    throw UsageError("bag record: --exclude \"" + exclude + "\": not a regular expression (" +
                     e.what() + ")");
  }
}

void CheckOptions(const BagRecordOptions& o, std::set<std::string>& wanted) {
  if (o.all == !o.topics.empty()) {
    throw UsageError("bag record: give either --all or at least one topic");
  }
  for (const std::string& t : o.topics) {
    const auto dds_name = DdsTopicName(t);
    if (!dds_name) throw UsageError("bag record: topic \"" + t + "\": not a valid ROS 2 topic name");
    wanted.insert(*dds_name);
  }
  const std::filesystem::path out(o.output);
  if (std::filesystem::exists(out)) {
    throw UsageError("bag record: -o \"" + o.output + "\": exists (not overwritten)");
  }
  const std::filesystem::path dir = out.parent_path().empty() ? "." : out.parent_path();
  if (!std::filesystem::is_directory(dir)) {
    throw UsageError("bag record: -o \"" + o.output + "\": no directory " + dir.string());
  }
}

// CPU seconds (user + system) of this process so far.
double CpuSeconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec) * 1e-6;
}

}  // namespace

void BagRecord(const Context& c, const BagRecordOptions& o) {
  std::set<std::string> wanted;
  CheckOptions(o, wanted);
  const std::optional<std::regex> exclude = ExcludeRegex(o.exclude);
  bag::McapWriterOptions mcap;
  mcap.compression = ParseCompression(o.compression);
  bag::Ros2BagWriter writer(o.output, mcap, std::string(dds::to_string(c.participant.ros_distro)));

  dds::ParticipantOptions options = c.participant;
  options.ros_node = {};
  const dds::Participant participant(options);
  const dds::Discovery discovery(options);
  Doorbell doorbell;
  std::map<std::string, std::unique_ptr<Subscription>> subs;  // by DDS topic

  // Subscribes to every wanted topic that has writers now and no reader yet; adds the offers of
  // writers that joined a subscribed topic later (Ros2BagWriter::AddOfferedQos).
  auto subscribe_new = [&] {
    const dds::DiscoverySnapshot snap = discovery.Snapshot();
    std::map<std::string, std::vector<const dds::EndpointInfo*>> by_topic;
    for (const dds::EndpointInfo& w : snap.writers) {
      if (const auto sub = subs.find(w.topic); sub != subs.end()) {
        if (sub->second->writers.insert(w.guid).second) {
          writer.AddOfferedQos(sub->second->channel, ToRecordedQos(w.qos));
          *c.err << "bag record: " << bag::RosTopicName(w.topic) << ": a writer joined ("
                 << dds::Describe(w.qos) << ")\n";
        }
        continue;
      }
      const auto ros_name = RosTopicName(w.topic);
      bool want = o.all ? ros_name.has_value() : wanted.count(w.topic) != 0;
      if (want && exclude && ros_name) want = !std::regex_search(*ros_name, *exclude);
      if (want) by_topic[w.topic].push_back(&w);
    }
    for (const auto& [topic, writers] : by_topic) {
      const std::string ros_type = RosTypeName(writers.front()->type_name);
      std::vector<dds::EndpointQos> offered;
      std::vector<bag::RecordedQos> recorded;
      for (const dds::EndpointInfo* w : writers) {
        offered.push_back(w->qos);
        recorded.push_back(ToRecordedQos(w->qos));
      }
      const auto definition = Ros2Definition(ros_type);
      if (!definition) {
        *c.err << "bag record: " << topic << ": type " << ros_type
               << " is not in the IDL: recorded with an empty schema\n";
      }
      auto sub = std::make_unique<Subscription>();
      for (const dds::EndpointInfo* w : writers) sub->writers.insert(w->guid);
      sub->has_header = definition && StartsWithHeader(*definition);
      // The hash the writers announce (rosbag2 records it so), else ours for a type of the IDL.
      std::string type_hash(Ros2TypeHash(ros_type).value_or(""));
      if (const auto announced = dds::TypeHashOf(writers.front()->user_data)) type_hash = *announced;
      sub->channel = writer.AddTopic(bag::RosTopicName(topic), ros_type,
                                     std::string(definition.value_or("")), recorded, type_hash);
      dds::EventCallbacks callbacks;
      callbacks.on_data = [&doorbell] { doorbell.Ring(); };
      sub->reader = std::make_unique<dds::RawReader>(participant, topic, writers.front()->type_name,
                                                     RecorderQos(offered), callbacks, type_hash);
      *c.err << "bag record: subscribed to " << bag::RosTopicName(topic) << " (" << ros_type
             << ", " << dds::Describe(offered.front()) << ")\n";
      subs.emplace(topic, std::move(sub));
    }
  };

  std::uint64_t messages = 0;
  auto drain = [&] {
    for (auto& [topic, sub] : subs) {
      for (const dds::RawSample& s : sub->reader->Take()) {
        const std::int64_t log_ns = WallNowNs();
        std::int64_t publish_ns = s.source_timestamp_ns != 0 ? s.source_timestamp_ns : log_ns;
        if (sub->has_header) publish_ns = HeaderStampNs(s.data.data(), s.data.size()).value_or(publish_ns);
        writer.Write(sub->channel, static_cast<bag::Timestamp>(log_ns),
                     static_cast<bag::Timestamp>(std::max<std::int64_t>(0, publish_ns)), s.data.data(),
                     s.data.size());
        ++sub->count;
        ++messages;
      }
    }
  };

  *c.err << "bag record: recording into " << o.output << " on domain " << c.participant.domain_id
         << (o.all ? " (all topics)" : "") << "\n";
  const auto start = SteadyClock::now();
  auto next_discovery = start;
  auto next_flush = start + std::chrono::seconds(1);
  const auto progress_period =
      std::chrono::duration_cast<SteadyClock::duration>(std::chrono::duration<double>(o.progress_s));
  auto next_progress = start + progress_period;
  const auto elapsed_s = [&] { return std::chrono::duration<double>(SteadyClock::now() - start).count(); };
  while (!c.stop->load() && (o.duration_s <= 0 || elapsed_s() < o.duration_s)) {
    doorbell.Wait(std::chrono::milliseconds(50));
    const auto now = SteadyClock::now();
    if (now >= next_discovery) {
      subscribe_new();
      next_discovery = now + std::chrono::milliseconds(200);
    }
    drain();
    if (now >= next_flush) {  // bounds what a SIGKILL loses to about a second
      writer.mcap().FlushChunk();
      next_flush = now + std::chrono::seconds(1);
    }
    if (now >= next_progress) {
      char line[200];
      const double t = elapsed_s();
      if (o.duration_s > 0) {
        std::snprintf(line, sizeof line, "bag record: %.0f / %.0f s (ETA %.0f s), %zu topics, %llu messages, %s\n",
                      t, o.duration_s, std::max(0.0, o.duration_s - t), subs.size(),
                      static_cast<unsigned long long>(messages),
                      bag::FormatSize(writer.mcap().bytes_written()).c_str());
      } else {
        std::snprintf(line, sizeof line, "bag record: %.0f s, %zu topics, %llu messages, %s\n", t,
                      subs.size(), static_cast<unsigned long long>(messages),
                      bag::FormatSize(writer.mcap().bytes_written()).c_str());
      }
      *c.err << line << std::flush;
      next_progress = now + progress_period;
    }
  }
  drain();
  writer.Close();
  char line[300];
  std::snprintf(line, sizeof line, "bag record: %s: %llu messages on %zu topics in %.1f s, %s, cpu %.2f s\n",
                o.output.c_str(), static_cast<unsigned long long>(messages), subs.size(), elapsed_s(),
                bag::FormatSize(std::filesystem::file_size(o.output)).c_str(), CpuSeconds());
  *c.out << line;
}

}  // namespace overwatch::cli

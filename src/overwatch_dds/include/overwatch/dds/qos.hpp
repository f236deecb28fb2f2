#pragma once
// Named QoS profiles, defined once here and translated to each vendor's QoS by one pure
// function per vendor (fastdds_qos.cpp, cyclone_qos.cpp). A QosProfile is a plain value: copy
// it, compare it, derive variants with the With*() helpers.
#include <chrono>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace overwatch::dds {

using Duration = std::chrono::nanoseconds;

enum class Reliability : std::uint8_t { kBestEffort, kReliable };
enum class Durability : std::uint8_t { kVolatile, kTransientLocal };
enum class History : std::uint8_t { kKeepLast, kKeepAll };
// Ordered as DDS orders them for request/offered: a stronger offer satisfies a weaker request.
// Manual kinds: every write asserts the writer's liveliness (no separate assert call is made).
enum class LivelinessKind : std::uint8_t { kAutomatic, kManualByParticipant, kManualByTopic };
// kLarge: samples well over one UDP datagram (64 KiB), e.g. 640x480 RGB images; vendors that
// need it (Fast DDS) send them asynchronously and size their buffers on demand.
enum class SampleSize : std::uint8_t { kSmall, kLarge };

// The policy an incompatible-QoS event names.
enum class QosPolicy : std::uint8_t {
  kReliability,
  kDurability,
  kDeadline,
  kLiveliness,
  kHistory,
  kResourceLimits,
  kOwnership,
  kDestinationOrder,
  kPresentation,
  kLatencyBudget,
  kPartition,
  kDataRepresentation,
  kTypeConsistency,
  kOther,
};

std::string_view to_string(Reliability r);
std::string_view to_string(Durability d);
std::string_view to_string(History h);
std::string_view to_string(LivelinessKind l);
std::string_view to_string(SampleSize s);
std::string_view to_string(QosPolicy p);

inline constexpr Duration kDefaultCommandDeadline = std::chrono::milliseconds(500);
inline constexpr Duration kCommandLivelinessLease = std::chrono::seconds(1);

struct QosProfile {
  std::string name;  // "messages", "commands", ... (for logs and docs)
  Reliability reliability = Reliability::kReliable;
  Durability durability = Durability::kVolatile;
  History history = History::kKeepLast;
  std::int32_t depth = 10;                    // samples kept per writer/reader; kKeepLast only
  std::optional<Duration> deadline;           // max period between samples; empty = infinite
  std::optional<Duration> lifespan;           // samples older than this are dropped; empty = infinite
  LivelinessKind liveliness = LivelinessKind::kAutomatic;
  std::optional<Duration> liveliness_lease;   // liveliness lease; empty = infinite
  SampleSize sample_size = SampleSize::kSmall;

  // Throws std::invalid_argument naming the field and the allowed range: name non-empty,
  // depth in [1, 10000] for kKeepLast, deadline, lifespan and liveliness_lease > 0 when set.
  void Validate() const;

  // Inter-robot messages: best-effort broadcast, keep-last 10, volatile (the seed's
  // information server does not guarantee delivery either).
  static QosProfile Messages();
  // Drive and pan-tilt commands: reliable, keep-last 1, volatile, with a deadline: a reader
  // that sees no command for `deadline` gets a deadline-missed event (stop the robot); and an
  // automatic liveliness lease of kCommandLivelinessLease: a reader learns within it that its
  // commanding process died (liveliness changed).
  static QosProfile Commands(Duration deadline = kDefaultCommandDeadline);
  // What a robot base's command readers (cmd_vel, pan-tilt) request: reliable, keep-last 1,
  // volatile, no deadline, infinite lease ("command_reader"; no QoS-file profile, so a file
  // cannot put them back). Matches every Commands() writer and ROS 2's default writers (Jazzy
  // `ros2 topic pub`, teleop tools, Nav2: reliable, volatile, keep-last 10, no deadline,
  // infinite lease) and Humble's `ros2 topic pub` (transient local, depth 1): a reader that
  // requests a deadline or a finite lease matches none of those. The base's own wall-time
  // watchdog stops it when commands stop, whatever QoS the commander offers.
  static QosProfile CommandReader();
  // ROS 2's default profile (rmw_qos_profile_default): reliable, volatile, keep-last 10, no
  // deadline, automatic liveliness with an infinite lease ("ros2_default").
  static QosProfile Ros2Default();
  // Sonar, compass, odometry, LADAR, pan-tilt state: best-effort, keep-last 5, volatile.
  static QosProfile SensorData();
  // Camera frames (640x480 RGB, 921,600 bytes): best-effort, keep-last 5 (a reader or writer
  // may stall 160 ms at 30 Hz and lose nothing; ~4.6 MB per entity), volatile, large.
  static QosProfile Images();
  // The occupancy grid: reliable, keep-last 1, transient-local (late joiners get the map).
  static QosProfile Map();
  // Sim time: best-effort, keep-last 1, volatile (as ROS 2's /clock).
  static QosProfile Clock();
  // Cover sightings (rt/map/cover): best-effort like the messages, volatile, keep-last 100: a
  // cover scan sends up to 12 at once per robot, and a keyless topic's readers keep one history
  // for all writers, so 10 would drop part of a team's burst between two reads.
  static QosProfile CoverSightings();

  QosProfile WithReliability(Reliability r) const;
  QosProfile WithDurability(Durability d) const;
  QosProfile WithHistory(History h, std::int32_t depth) const;
  QosProfile WithDeadline(std::optional<Duration> d) const;
  QosProfile WithLivelinessLease(std::optional<Duration> lease) const;
  QosProfile WithLifespan(std::optional<Duration> lifespan) const;
};

// The named profiles above, each with its default arguments, in this order: messages,
// commands, sensor_data, images, map, clock, cover. What a QoS file may name (qos_file.hpp).
const std::vector<QosProfile>& NamedProfiles();

bool operator==(const QosProfile& a, const QosProfile& b);
inline bool operator!=(const QosProfile& a, const QosProfile& b) { return !(a == b); }

}  // namespace overwatch::dds

#pragma once
// The verbs, each a function of parsed options; the shared context. Bad input throws
// UsageError (one line, exit 2).
#include <atomic>
#include <chrono>
#include <ostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "overwatch/dds/participant.hpp"

namespace overwatch::cli {

class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct Context {
  dds::ParticipantOptions participant;  // vendor, domain, config from the environment
  dds::Duration spin{std::chrono::seconds(2)};  // how long discovery is given
  std::ostream* out = nullptr;
  std::ostream* err = nullptr;  // progress lines
  const std::atomic<bool>* stop = nullptr;  // SIGINT/SIGTERM
};

// ROS_DOMAIN_ID: unset or empty 0; else an integer in [0, 232] (UsageError otherwise).
int DomainFromEnvironment();

struct TopicListOptions {
  bool types = false;
  bool verbose = false;
};
void TopicList(const Context& c, const TopicListOptions& o);
void TopicInfo(const Context& c, const std::string& topic, bool verbose);

struct RateOptions {
  std::string topic;
  double duration_s = 0;  // 0: until interrupted
  int window = 10000;     // samples kept for the statistics
};
void TopicHz(const Context& c, const RateOptions& o);
void TopicBw(const Context& c, const RateOptions& o);

struct EchoOptions {
  std::string topic;
  bool once = false;  // the first sample, then exit
  bool csv = false;   // one line of leaf values per sample
};
void TopicEcho(const Context& c, const EchoOptions& o);

struct PubOptions {
  std::string topic;
  std::string type;  // "geometry_msgs/msg/Twist" or "geometry_msgs/Twist"
  std::string yaml = "{}";
  double rate_hz = 1.0;
  bool once = false;
  int times = 0;  // 0: until interrupted
};
void TopicPub(const Context& c, const PubOptions& o);

struct BagRecordOptions {
  std::string output;               // FILE.mcap; must not exist
  bool all = false;                 // every ROS 2 topic, as it appears
  std::vector<std::string> topics;  // or these
  // ECMAScript regex: a topic whose ROS name it matches anywhere (regex_search, as rosbag2's
  // --exclude-regex) is not recorded; empty: none excluded.
  std::string exclude;
  double duration_s = 0;            // 0: until interrupted
  std::string compression = "zstd";
  double progress_s = 5;  // period of the progress line
};
// Ends on --duration or SIGINT/SIGTERM; the bag is closed (summary and index) either way.
void BagRecord(const Context& c, const BagRecordOptions& o);

struct BagPlayOptions {
  std::string file;
  double rate = 1.0;     // (0, 1000]
  bool loop = false;
  double delay_s = 1.0;  // between creating the writers and the first message
  std::vector<std::string> topics;  // only these (ROS or DDS names); empty: every topic
};
void BagPlay(const Context& c, const BagPlayOptions& o);
void BagInfo(const Context& c, const std::string& file);

void NodeList(const Context& c);
void NodeInfo(const Context& c, const std::string& node);

}  // namespace overwatch::cli

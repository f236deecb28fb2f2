// QoS files (qos_file.hpp): the shipped default is the built-in values; variants override only
// what they name; every bad file is one ConfigError line naming the file, the key and the value.
#include "overwatch/dds/qos_file.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include "overwatch/dds/effective_qos.hpp"
#include "overwatch/dds/errors.hpp"

#ifndef OVERWATCH_QOS_SOURCE_DIR
#error "OVERWATCH_QOS_SOURCE_DIR must name config/qos"
#endif

namespace overwatch::dds {
namespace {

using std::chrono::milliseconds;
using std::chrono::seconds;
const std::filesystem::path kQosDir = OVERWATCH_QOS_SOURCE_DIR;

// A file in a fresh temporary directory, removed with the object.
class TempYaml {
 public:
  explicit TempYaml(const std::string& text)
      : dir_(std::filesystem::temp_directory_path() /
             ("qos_file_test_" + std::to_string(::getpid()) + "_" + std::to_string(counter_++))) {
    std::filesystem::create_directories(dir_);
    std::ofstream(path()) << text;
  }
  ~TempYaml() { std::filesystem::remove_all(dir_); }
  std::filesystem::path path() const { return dir_ / "qos.yaml"; }

 private:
  static inline int counter_ = 0;
  std::filesystem::path dir_;
};

// What the nodes create today (bridge_node.cpp, behavior_node.cpp, world_main.cpp, map server).
std::vector<QosProfile> NodeProfiles() {
  std::vector<QosProfile> out = NamedProfiles();
  out.push_back(QosProfile::Messages().WithLivelinessLease(seconds(1)));   // behavior --lease-ms
  out.push_back(QosProfile::Messages().WithLivelinessLease(seconds(3)));
  out.push_back(QosProfile::Commands(milliseconds(500)));                 // bridge deadline
  out.push_back(QosProfile::Commands(milliseconds(200)));
  return out;
}

TEST(QosFile, DefaultFileIsTheBuiltIns) {
  const QosFile file = QosFile::Load(kQosDir / "default.yaml");
  for (const QosProfile& p : NodeProfiles()) {
    EXPECT_EQ(file.Apply(p), p) << p.name << " changed by default.yaml";
  }
}

// The default file sets every key of every profile, except the two the nodes' options set: a
// profile scrambled on every key comes back as the built-in one but for those two.
TEST(QosFile, DefaultFileSetsEveryKeyButTheNodeOptions) {
  const QosFile file = QosFile::Load(kQosDir / "default.yaml");
  ASSERT_EQ(file.patches().size(), NamedProfiles().size());
  for (const QosProfile& builtin : NamedProfiles()) {
    QosProfile scrambled = builtin;
    scrambled.reliability = builtin.reliability == Reliability::kReliable
                                ? Reliability::kBestEffort : Reliability::kReliable;
    scrambled.durability = builtin.durability == Durability::kVolatile
                               ? Durability::kTransientLocal : Durability::kVolatile;
    scrambled.history = History::kKeepAll;
    scrambled.depth = 777;
    scrambled.deadline = milliseconds(1234);
    scrambled.lifespan = milliseconds(4321);
    scrambled.liveliness = LivelinessKind::kManualByTopic;
    scrambled.liveliness_lease = milliseconds(999);
    QosProfile expected = builtin;
    if (builtin.name == "messages") expected.liveliness_lease = scrambled.liveliness_lease;
    if (builtin.name == "commands") expected.deadline = scrambled.deadline;
    EXPECT_EQ(file.Apply(scrambled), expected) << builtin.name;
  }
}

TEST(QosFile, ShippedVariantsChangeOnlyWhatTheyName) {
  const QosProfile behavior = QosProfile::Messages().WithLivelinessLease(seconds(1));
  EXPECT_EQ(QosFile::Load(kQosDir / "messages_reliable.yaml").Apply(behavior),
            behavior.WithReliability(Reliability::kReliable));
  EXPECT_EQ(QosFile::Load(kQosDir / "lease_3s.yaml").Apply(behavior),
            behavior.WithLivelinessLease(seconds(3)));
  EXPECT_EQ(QosFile::Load(kQosDir / "messages_depth1.yaml").Apply(behavior),
            behavior.WithHistory(History::kKeepLast, 1));
  for (const char* name : {"messages_reliable.yaml", "lease_3s.yaml", "messages_depth1.yaml"}) {
    const QosFile file = QosFile::Load(kQosDir / name);
    for (const QosProfile& p : NamedProfiles()) {
      if (p.name != "messages") {
        EXPECT_EQ(file.Apply(p), p) << name << " changed " << p.name;
      }
    }
  }
}

TEST(QosFile, ValuesParse) {
  const TempYaml y(
      "profiles:\n  clock:\n    deadline: 250 ms\n    lifespan: 1.5s\n    depth: 3\n"
      "    liveliness: manual_by_participant\n    liveliness_lease: 20us\n"
      "    history: keep_all\n    durability: transient_local\n    reliability: reliable\n");
  const QosProfile q = QosFile::Load(y.path()).Apply(QosProfile::Clock());
  EXPECT_EQ(q.deadline, milliseconds(250));
  EXPECT_EQ(q.lifespan, milliseconds(1500));
  EXPECT_EQ(q.depth, 3);
  EXPECT_EQ(q.liveliness, LivelinessKind::kManualByParticipant);
  EXPECT_EQ(q.liveliness_lease, std::chrono::microseconds(20));
  EXPECT_EQ(q.history, History::kKeepAll);
  EXPECT_EQ(q.durability, Durability::kTransientLocal);
  EXPECT_EQ(q.reliability, Reliability::kReliable);
  const TempYaml inf("profiles:\n  commands:\n    deadline: infinite\n");
  EXPECT_EQ(QosFile::Load(inf.path()).Apply(QosProfile::Commands()).deadline, std::nullopt);
}

struct BadCase {
  const char* text;
  const char* expect;  // what the one line must contain besides the file name
};

TEST(QosFile, BadFilesAreOneLineNamingFileKeyAndValue) {
  const std::vector<BadCase> cases = {
      {"profiles:\n  mesages:\n    depth: 1\n", "profiles.mesages: mesages: unknown profile"},
      {"profiles:\n  messages:\n    dept: 1\n", "profiles.messages.dept: dept: unknown key"},
      {"profiles:\n  messages:\n    depth: 0\n", "profiles.messages.depth: 0: must be"},
      {"profiles:\n  messages:\n    depth: 10001\n", "profiles.messages.depth: 10001: must be"},
      {"profiles:\n  messages:\n    depth: ten\n", "profiles.messages.depth: ten: must be"},
      {"profiles:\n  messages:\n    depth: -3\n", "profiles.messages.depth: -3: must be"},
      {"profiles:\n  messages:\n    reliability: reliabel\n",
       "profiles.messages.reliability: reliabel: must be one of best_effort, reliable"},
      {"profiles:\n  messages:\n    durability: transient\n",
       "profiles.messages.durability: transient: must be one of"},
      {"profiles:\n  messages:\n    history: keep_some\n", "profiles.messages.history: keep_some"},
      {"profiles:\n  messages:\n    liveliness: manual\n", "profiles.messages.liveliness: manual"},
      {"profiles:\n  messages:\n    deadline: 500\n", "profiles.messages.deadline: 500: must be"},
      {"profiles:\n  messages:\n    deadline: 0ms\n", "profiles.messages.deadline: 0ms: must be"},
      {"profiles:\n  messages:\n    lifespan: -1s\n", "profiles.messages.lifespan: -1s: must be"},
      {"profiles:\n  messages:\n    liveliness_lease: 1 h\n",
       "profiles.messages.liveliness_lease: 1 h: must be"},
      {"profiles:\n  messages:\n    depth: [1, 2]\n", "profiles.messages.depth: (not a value)"},
      {"profiles:\n  messages: 3\n", "profiles.messages: 3: must be a map"},
      {"profile:\n  messages:\n    depth: 1\n", "profile: profile: unknown key (allowed: profiles)"},
      {"- 1\n- 2\n", "(top level)"},
      {"profiles: [\n", "line "},
      {"", "(top level)"},
  };
  for (const BadCase& c : cases) {
    const TempYaml y(c.text);
    try {
      QosFile::Load(y.path());
      ADD_FAILURE() << "accepted: " << c.text;
    } catch (const ConfigError& e) {
      const std::string what = e.what();
      EXPECT_EQ(what.rfind(y.path().string() + ": ", 0), 0u) << what;
      EXPECT_NE(what.find(c.expect), std::string::npos) << what << "\n  expected: " << c.expect;
      EXPECT_EQ(what.find('\n'), std::string::npos) << what;
    }
  }
  EXPECT_THROW(QosFile::Load("/nonexistent/qos.yaml"), ConfigError);
}

TEST(QosFile, FromEnvironment) {
  ::unsetenv(kQosFileEnvVar);
  EXPECT_TRUE(QosFile::FromEnvironment().empty());
  ::setenv(kQosFileEnvVar, (kQosDir / "lease_3s.yaml").c_str(), 1);
  const QosFile file = QosFile::FromEnvironment();
  ::unsetenv(kQosFileEnvVar);
  EXPECT_EQ(file.path(), kQosDir / "lease_3s.yaml");
  EXPECT_EQ(file.Apply(QosProfile::Messages()).liveliness_lease, seconds(3));
}

TEST(QosFile, FormatDuration) {
  EXPECT_EQ(FormatDuration(std::nullopt), "infinite");
  EXPECT_EQ(FormatDuration(seconds(3)), "3s");
  EXPECT_EQ(FormatDuration(milliseconds(1500)), "1500ms");
  EXPECT_EQ(FormatDuration(std::chrono::microseconds(20)), "20us");
  EXPECT_EQ(FormatDuration(std::chrono::nanoseconds(7)), "7ns");
}

TEST(EffectiveQosLog, RecordsEachTopicKindAndQosOnce) {
  EffectiveQosLog log;
  std::vector<std::thread> threads;
  for (int i = 0; i < 4; ++i) {
    threads.emplace_back([&log] {
      for (int k = 0; k < 100; ++k) {
        log.Record({"rt/r4/message", EntityKind::kWriter, QosProfile::Messages()});
        log.Record({"rt/r5/message", EntityKind::kReader, QosProfile::Messages()});
      }
    });
  }
  for (auto& t : threads) t.join();
  log.Record({"rt/r4/message", EntityKind::kReader, QosProfile::Messages()});
  log.Record({"rt/r4/message", EntityKind::kWriter,
              QosProfile::Messages().WithReliability(Reliability::kReliable)});
  const auto entries = log.Entries();
  ASSERT_EQ(entries.size(), 4u);
  EXPECT_EQ(entries[2].topic, "rt/r4/message");
  EXPECT_EQ(entries[2].kind, EntityKind::kReader);
  EXPECT_EQ(entries[3].qos.reliability, Reliability::kReliable);
}

}  // namespace
}  // namespace overwatch::dds

namespace overwatch::dds {
namespace {

// QosKeyValues written as a file and loaded back gives the profile: the two agree on keys and
// value syntax.
TEST(QosFile, KeyValuesRoundTripThroughAFile) {
  QosProfile p = QosProfile::Commands(std::chrono::milliseconds(250))
                     .WithLifespan(std::chrono::microseconds(1500))
                     .WithHistory(History::kKeepAll, 7);
  p.liveliness = LivelinessKind::kManualByTopic;
  std::string text = "profiles:\n  commands:\n";
  for (const auto& [key, value] : QosKeyValues(p)) text += "    " + key + ": " + value + "\n";
  const TempYaml y(text);
  EXPECT_EQ(QosFile::Load(y.path()).Apply(QosProfile::Commands()), p);
}

}  // namespace
}  // namespace overwatch::dds

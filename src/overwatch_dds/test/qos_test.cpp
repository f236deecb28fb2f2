// The named QoS profiles (values from issue 4 section 4) and their validation.
#include <gtest/gtest.h>

#include "overwatch/dds/qos.hpp"

namespace overwatch::dds {
namespace {

TEST(QosProfile, NamedProfilesHaveTheDocumentedSettings) {
  const QosProfile messages = QosProfile::Messages();
  EXPECT_EQ(messages.reliability, Reliability::kBestEffort);
  EXPECT_EQ(messages.durability, Durability::kVolatile);
  EXPECT_EQ(messages.history, History::kKeepLast);

  const QosProfile commands = QosProfile::Commands(std::chrono::milliseconds(200));
  EXPECT_EQ(commands.reliability, Reliability::kReliable);
  EXPECT_EQ(commands.history, History::kKeepLast);
  EXPECT_EQ(commands.deadline, Duration(std::chrono::milliseconds(200)));
  EXPECT_EQ(commands.liveliness_lease, kCommandLivelinessLease);

  const QosProfile sensors = QosProfile::SensorData();
  EXPECT_EQ(sensors.reliability, Reliability::kBestEffort);
  EXPECT_EQ(sensors.depth, 5);

  EXPECT_EQ(QosProfile::Images().sample_size, SampleSize::kLarge);
  EXPECT_EQ(QosProfile::Images().reliability, Reliability::kBestEffort);
  EXPECT_EQ(QosProfile::Images().depth, 5);

  const QosProfile map = QosProfile::Map();
  EXPECT_EQ(map.reliability, Reliability::kReliable);
  EXPECT_EQ(map.durability, Durability::kTransientLocal);

  EXPECT_EQ(QosProfile::Clock().depth, 1);
  const QosProfile cover = QosProfile::CoverSightings();
  EXPECT_EQ(cover.reliability, Reliability::kBestEffort);
  EXPECT_EQ(cover.durability, Durability::kVolatile);
  EXPECT_EQ(cover.depth, 100);
  for (const auto& p : {messages, commands, sensors, QosProfile::Images(), map, QosProfile::Clock(),
                        cover}) {
    EXPECT_NO_THROW(p.Validate()) << p.name;
  }
}

TEST(QosProfile, WithHelpersChangeOneFieldAndCompareByValue) {
  const QosProfile base = QosProfile::SensorData();
  const QosProfile reliable = base.WithReliability(Reliability::kReliable);
  EXPECT_NE(reliable, base);
  EXPECT_EQ(reliable.WithReliability(Reliability::kBestEffort), base);
  EXPECT_EQ(base.WithHistory(History::kKeepLast, 9).depth, 9);
  EXPECT_EQ(base.WithDurability(Durability::kTransientLocal).durability,
            Durability::kTransientLocal);
  EXPECT_FALSE(QosProfile::Commands().WithDeadline(std::nullopt).deadline.has_value());
}

TEST(QosProfile, ValidateNamesTheFieldAndRange) {
  const auto message_of = [](const QosProfile& p) {
    try {
      p.Validate();
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(message_of(QosProfile::Messages().WithHistory(History::kKeepLast, 0)).find("depth"),
            std::string::npos);
  EXPECT_NO_THROW(QosProfile::Messages().WithHistory(History::kKeepAll, 0).Validate());
  EXPECT_NE(message_of(QosProfile::Commands(Duration(0))).find("deadline"), std::string::npos);
  EXPECT_NE(message_of(QosProfile::Clock().WithLivelinessLease(Duration(-1))).find("liveliness"),
            std::string::npos);
  QosProfile unnamed = QosProfile::Clock();
  unnamed.name.clear();
  EXPECT_NE(message_of(unnamed).find("name"), std::string::npos);
}

TEST(QosProfile, EnumsHaveNames) {
  EXPECT_EQ(to_string(Reliability::kBestEffort), "best_effort");
  EXPECT_EQ(to_string(Durability::kTransientLocal), "transient_local");
  EXPECT_EQ(to_string(History::kKeepAll), "keep_all");
  EXPECT_EQ(to_string(SampleSize::kLarge), "large");
  EXPECT_EQ(to_string(QosPolicy::kReliability), "reliability");
  EXPECT_EQ(to_string(QosPolicy::kDataRepresentation), "data_representation");
}

}  // namespace
}  // namespace overwatch::dds

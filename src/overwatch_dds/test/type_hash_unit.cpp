// REP-2011 type hashes: the ones overwatch_idlgen generated from idl/ equal what ROS 2 Jazzy
// publishes (sources: docs/research/ros2_typehash.md §2), and the USER_DATA text is rmw's.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "overwatch/dds/type_hash.hpp"
#include "overwatch/msgs/ros2msg.hpp"

namespace overwatch::dds::test {
namespace {

TEST(TypeHash, GeneratedHashesEqualJazzysPublishedValues) {
  // The nine standard types the research lists, then the ones they use.
  EXPECT_EQ(msgs::Ros2Msg<msgs::Twist>::kTypeHash,
            "RIHS01_9c45bf16fe0983d80e3cfe750d6835843d265a9a6c46bd2e609fcddde6fb8d2a");
  EXPECT_EQ(msgs::Ros2Msg<msgs::Odometry>::kTypeHash,
            "RIHS01_3cc97dc7fb7502f8714462c526d369e35b603cfc34d946e3f2eda2766dfec6e0");
  EXPECT_EQ(msgs::Ros2Msg<msgs::Image>::kTypeHash,
            "RIHS01_d31d41a9a4c4bc8eae9be757b0beed306564f7526c88ea6a4588fb9582527d47");
  EXPECT_EQ(msgs::Ros2Msg<msgs::LaserScan>::kTypeHash,
            "RIHS01_64c191398013af96509d518dac71d5164f9382553fce5c1f8cca5be7924bd828");
  EXPECT_EQ(msgs::Ros2Msg<msgs::Clock>::kTypeHash,
            "RIHS01_692f7a66e93a3c83e71765d033b60349ba68023a8c689a79e48078bcb5c58564");
  EXPECT_EQ(msgs::Ros2Msg<msgs::Header>::kTypeHash,
            "RIHS01_f49fb3ae2cf070f793645ff749683ac6b06203e41c891e17701b1cb597ce6a01");
  EXPECT_EQ(msgs::Ros2Msg<msgs::Time>::kTypeHash,
            "RIHS01_b106235e25a4c5ed35098aa0a61a3ee9c9b18d197f398b0e4206cea9acf9c197");
  EXPECT_EQ(msgs::Ros2Msg<msgs::OccupancyGrid>::kTypeHash,
            "RIHS01_8d348150c12913a31ee0ec170fbf25089e4745d17035792a1ba94d6f0bc0cfc7");
  EXPECT_EQ(msgs::Ros2Msg<msgs::Vector3>::kTypeHash,
            "RIHS01_cc12fe83e4c02719f1ce8070bfd14aecd40f75a96696a67a2a1f37f7dbb0765d");
  EXPECT_EQ(msgs::Ros2Msg<msgs::Point>::kTypeHash,
            "RIHS01_6963084842a9b04494d6b2941d11444708d892da2f4b09843b9c43f42a7f6881");
  EXPECT_EQ(msgs::Ros2Msg<msgs::Quaternion>::kTypeHash,
            "RIHS01_8a765f66778c8ff7c8ab94afcc590a2ed5325a1d9a076ffff38fbce36f458684");
  EXPECT_EQ(msgs::Ros2Msg<msgs::Pose>::kTypeHash,
            "RIHS01_d501954e9476cea2996984e812054b68026ae0bfae789d9a10b23daf35cc90fa");
  EXPECT_EQ(msgs::Ros2Msg<msgs::PoseWithCovariance>::kTypeHash,
            "RIHS01_9a7c0fd234b7f45c6098745ecccd773ca1085670e64107135397aee31c02e1bb");
  EXPECT_EQ(msgs::Ros2Msg<msgs::TwistWithCovariance>::kTypeHash,
            "RIHS01_49f574f033f095d8b6cd1beaca5ca7925e296e84af1716d16c89d38b059c8c18");
  EXPECT_EQ(msgs::Ros2Msg<msgs::MapMetaData>::kTypeHash,
            "RIHS01_2772d4b2000ef2b35dbaeb80fd3946c1369f817fb4f75677d916d27c17d763c8");
}

TEST(TypeHash, UserDataIsRmwsEightyOneBytes) {
  const std::string hash(msgs::Ros2Msg<msgs::Twist>::kTypeHash);
  const std::vector<std::uint8_t> data = TypeHashUserData(hash);
  EXPECT_EQ(std::string(data.begin(), data.end()), "typehash=" + hash + ";");
  EXPECT_EQ(data.size(), 81u);
  EXPECT_TRUE(TypeHashUserData("").empty());
  EXPECT_THROW(TypeHashUserData("RIHS01_abc"), std::invalid_argument);
  EXPECT_EQ(TypeHashOf(data), hash);
}

std::vector<std::uint8_t> Bytes(const std::string& text) { return {text.begin(), text.end()}; }

TEST(TypeHash, ParsesAsRmwDoes) {
  const std::string hash(kParticipantEntitiesInfoTypeHash);
  EXPECT_EQ(TypeHashOf(Bytes("enclave=/;typehash=" + hash + ";")), hash);
  std::vector<std::uint8_t> padded = Bytes("typehash=" + hash + ";");
  padded.resize(padded.size() + 3, 0);
  EXPECT_EQ(TypeHashOf(padded), hash);                          // NULs after the last pair
  EXPECT_EQ(TypeHashOf({}), std::nullopt);                      // none sent
  EXPECT_EQ(TypeHashOf(Bytes("enclave=/;")), std::nullopt);     // no typehash key
  EXPECT_EQ(TypeHashOf(Bytes("typehash=" + hash)), std::nullopt);           // no ';'
  EXPECT_EQ(TypeHashOf(Bytes("type-hash=x;typehash=" + hash + ";")), std::nullopt);  // bad key
  EXPECT_EQ(TypeHashOf(Bytes("typehash=RIHS01_" + std::string(64, 'A') + ";")), std::nullopt);
  EXPECT_EQ(TypeHashOf(Bytes("typehash=RIHS02_" + hash.substr(7) + ";")), std::nullopt);
}

}  // namespace
}  // namespace overwatch::dds::test

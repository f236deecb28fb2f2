// REP-2011 type hashes on hand-built models: the JSON text byte for byte and the hash, against
// values ROS 2 Jazzy publishes (docs/research/ros2_typehash.md §2 names the sources). The
// generated hashes of the real idl/ are checked in overwatch_dds's generated-types test.
#include <gtest/gtest.h>

#include "demo_model.hpp"
#include "emit.hpp"

namespace overwatch::idlgen::test {
namespace {

Struct Make(const std::string& package, const std::string& name, std::vector<Member> members) {
  return Struct{package, name, package + "/msg/" + name + ".idl", true, std::move(members)};
}

Model TimeAndTwist() {
  Model model;
  const ElementType f64 = PrimitiveType(Primitive::kDouble);
  model.structs = {
      Make("builtin_interfaces", "Time",
           {{"sec", PrimitiveType(Primitive::kInt32)}, {"nanosec", PrimitiveType(Primitive::kUint32)}}),
      Make("geometry_msgs", "Vector3", {{"x", f64}, {"y", f64}, {"z", f64}}),
      Make("geometry_msgs", "Twist",
           {{"linear", StructType("geometry_msgs::msg::Vector3")},
            {"angular", StructType("geometry_msgs::msg::Vector3")}}),
  };
  return model;
}

// rmw_dds_common's ros_discovery_info type as Jazzy declares it (Gid: char[16], i.e. uint8[16]).
Model ParticipantEntitiesInfoModel() {
  Model model;
  model.structs = {
      Make("rmw_dds_common", "Gid", {{"data", PrimitiveType(Primitive::kUint8), Shape::kArray, 16}}),
      Make("rmw_dds_common", "NodeEntitiesInfo",
           {{"node_namespace", StringType(256)},
            {"node_name", StringType(256)},
            {"reader_gid_seq", StructType("rmw_dds_common::msg::Gid"), Shape::kSequence, 0},
            {"writer_gid_seq", StructType("rmw_dds_common::msg::Gid"), Shape::kSequence, 0}}),
      Make("rmw_dds_common", "ParticipantEntitiesInfo",
           {{"gid", StructType("rmw_dds_common::msg::Gid")},
            {"node_entities_info_seq", StructType("rmw_dds_common::msg::NodeEntitiesInfo"),
             Shape::kSequence, 0}}),
  };
  return model;
}

TEST(Ros2TypeHash, TimeJsonAndHashAreJazzys) {
  const Model model = TimeAndTwist();
  EXPECT_EQ(Ros2TypeDescriptionJson(model, model.structs[0]),
            R"({"type_description": {"type_name": "builtin_interfaces/msg/Time", "fields": [)"
            R"({"name": "sec", "type": {"type_id": 6, "capacity": 0, "string_capacity": 0, "nested_type_name": ""}}, )"
            R"({"name": "nanosec", "type": {"type_id": 7, "capacity": 0, "string_capacity": 0, "nested_type_name": ""}}]}, )"
            R"("referenced_type_descriptions": []})");
  EXPECT_EQ(Ros2TypeHash(model, model.structs[0]),
            "RIHS01_b106235e25a4c5ed35098aa0a61a3ee9c9b18d197f398b0e4206cea9acf9c197");
}

TEST(Ros2TypeHash, TwistReferencesVector3OnceAndHashesAsJazzy) {
  const Model model = TimeAndTwist();
  const std::string json = Ros2TypeDescriptionJson(model, model.structs[2]);
  EXPECT_EQ(json.size(), 728u);
  EXPECT_NE(json.find(R"("referenced_type_descriptions": [{"type_name": "geometry_msgs/msg/Vector3", )"),
            std::string::npos);
  EXPECT_EQ(json.find("Vector3\", \"fields\""), json.rfind("Vector3\", \"fields\""));
  EXPECT_EQ(Ros2TypeHash(model, model.structs[2]),
            "RIHS01_9c45bf16fe0983d80e3cfe750d6835843d265a9a6c46bd2e609fcddde6fb8d2a");
  EXPECT_EQ(Ros2TypeHash(model, model.structs[1]),
            "RIHS01_cc12fe83e4c02719f1ce8070bfd14aecd40f75a96696a67a2a1f37f7dbb0765d");
}

// Bounded strings (string_capacity), arrays (capacity), sequences of structs, and references
// sorted by name, not by declaration order.
TEST(Ros2TypeHash, ParticipantEntitiesInfoHashesAsJazzy) {
  const Model model = ParticipantEntitiesInfoModel();
  const std::string json = Ros2TypeDescriptionJson(model, model.structs[2]);
  EXPECT_NE(json.find(R"({"name": "node_name", "type": {"type_id": 21, "capacity": 0, "string_capacity": 256, )"),
            std::string::npos);
  EXPECT_NE(json.find(R"({"name": "data", "type": {"type_id": 51, "capacity": 16, )"),
            std::string::npos);
  EXPECT_LT(json.find("rmw_dds_common/msg/Gid\", \"fields\""),
            json.find("rmw_dds_common/msg/NodeEntitiesInfo\", \"fields\""));
  EXPECT_EQ(Ros2TypeHash(model, model.structs[2]),
            "RIHS01_91a0593bacdcc50ea9bdcf849a938b128412cc1ea821245c663bcd26f83c295e");
}

// Bounded sequences: type id +96 and capacity = the bound (Jazzy's rule).
TEST(Ros2TypeHash, BoundedSequenceCarriesItsBound) {
  const Model model = DemoModel();
  const std::string json = Ros2TypeDescriptionJson(model, model.structs[1]);
  EXPECT_NE(json.find(R"({"name": "history", "type": {"type_id": 97, "capacity": 2, "string_capacity": 0, "nested_type_name": "demo_msgs/msg/Stamp"}})"),
            std::string::npos);
  EXPECT_NE(json.find(R"({"name": "codes", "type": {"type_id": 69, "capacity": 2, "string_capacity": 4, )"),
            std::string::npos);
  EXPECT_NE(json.find(R"({"name": "words", "type": {"type_id": 161, "capacity": 0, )"),
            std::string::npos);
}

TEST(Ros2TypeHash, GlueAndRos2MsgCarryTheHashOfTopicTypes) {
  const Model model = DemoModel();
  const std::string hash = Ros2TypeHash(model, model.structs[1]);
  ASSERT_EQ(hash.size(), 71u);
  EXPECT_NE(Ros2MsgHeaderText(model, Naming("demo::msgs"))
                .find("  static constexpr std::string_view kTypeHash = \"" + hash + "\";\n"),
            std::string::npos);
  const std::string line = "  static constexpr const char* kRos2TypeHash = \"" + hash + "\";\n";
  EXPECT_NE(FastDdsGlueHeaderText(model, Naming("demo::msgs")).find(line), std::string::npos);
  EXPECT_NE(CycloneGlueHeaderText(model, Naming("demo::msgs")).find(line), std::string::npos);
}

TEST(Ros2TypeHash, ValidateRefusesNamesOutsideTheRosAlphabet) {
  Model model = DemoModel();
  model.structs[0].members[0].name = "s\"ec";
  const std::vector<std::string> problems = Validate(model);
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems[0],
            "demo_msgs/msg/Stamp.idl: demo_msgs::msg::Stamp: member \"s\"ec\" is not a ROS 2 name "
            "(allowed: A-Z a-z 0-9 _ /)");
}

}  // namespace
}  // namespace overwatch::idlgen::test

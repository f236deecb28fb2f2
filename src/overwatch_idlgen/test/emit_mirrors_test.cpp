// The vendor-neutral structs, their equality, constants and the topic-type list.
#include <gtest/gtest.h>

#include "demo_model.hpp"
#include "emit.hpp"

namespace overwatch::idlgen::test {
namespace {

bool MirrorHas(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST(Naming, MapsIdlNamesToEachSide) {
  const Naming naming("overwatch::msgs");
  EXPECT_EQ(naming.IncludeDir(), "overwatch/msgs");
  EXPECT_EQ(naming.MacroPrefix(), "OVERWATCH_MSGS");
  EXPECT_EQ(naming.Mirror("sensor_msgs::msg::Image"), "::overwatch::msgs::Image");
  EXPECT_EQ(naming.MirrorHeader("sensor_msgs/msg/Image.idl"),
            "overwatch/msgs/sensor_msgs/msg/Image.hpp");
  EXPECT_EQ(FastDdsType("sensor_msgs::msg::Image"), "::sensor_msgs::msg::Image");
  EXPECT_EQ(CycloneType("sensor_msgs::msg::Image"), "sensor_msgs_msg_Image");
}

TEST(Mirrors, StructHasEveryMemberItsCountBoundsAndEquality) {
  const Model model = DemoModel();
  const std::string text = MirrorHeaderText(model, Naming("demo::msgs"), "demo_msgs/msg/Reading.idl");
  EXPECT_TRUE(MirrorHas(text, "#include \"demo/msgs/demo_msgs/msg/Stamp.hpp\"\n"));
  EXPECT_TRUE(MirrorHas(text, "namespace demo::msgs {\n"));
  EXPECT_TRUE(MirrorHas(text, "struct Reading {\n  Stamp stamp;\n"
                             "  std::string name;  // at most kNameMaxLength characters\n"
                             "  std::string note;\n  std::array<float, 3> values{};\n"
                             "  std::vector<std::uint8_t> data;\n"
                             "  std::vector<Stamp> history;  // at most kHistoryMaxSize elements\n"
                             "  std::vector<bool> flags;\n  std::vector<std::string> words;\n"
                             "  std::array<std::string, 2> codes{};  // each at most 4 characters\n"));
  EXPECT_TRUE(MirrorHas(text, "static constexpr std::size_t kMemberCount = 9;\n"));
  EXPECT_TRUE(MirrorHas(text, "static constexpr std::size_t kNameMaxLength = 8;\n"));
  EXPECT_TRUE(MirrorHas(text, "static constexpr std::size_t kHistoryMaxSize = 2;\n"));
  EXPECT_TRUE(MirrorHas(text, "  return a.stamp == b.stamp &&\n         a.name == b.name &&\n"));
  EXPECT_TRUE(MirrorHas(text, "         a.codes == b.codes;\n}\n"));
  EXPECT_TRUE(MirrorHas(text, "inline bool operator!=(const Reading& a, const Reading& b)"));
}

TEST(Mirrors, ConstantsKeepTheirModulesOneBlockPerRun) {
  const std::string text =
      MirrorHeaderText(DemoModel(), Naming("demo::msgs"), "demo_msgs/msg/Reading.idl");
  EXPECT_TRUE(MirrorHas(text, "inline constexpr std::uint32_t LIMIT = 3u;\n"
                             "namespace Reading_Constants {\n"
                             "inline constexpr std::uint8_t MODE = 1;\n"
                             "inline constexpr std::string_view TAG = \"t\";\n"
                             "}  // namespace Reading_Constants\n"));
}

TEST(Mirrors, TopicListHasOnlyTopicStructs) {
  const std::string text = TopicTypesHeaderText(DemoModel(), Naming("demo::msgs"));
  EXPECT_TRUE(MirrorHas(text, "#define DEMO_MSGS_FOR_EACH_TOPIC_TYPE(X) \\\n  X(::demo::msgs::Reading)\n"));
  EXPECT_TRUE(MirrorHas(text, "#define DEMO_MSGS_FOR_EACH_STRUCT(X) \\\n  X(::demo::msgs::Stamp) \\\n"
                             "  X(::demo::msgs::Reading)\n"));
  EXPECT_TRUE(MirrorHas(text, "using TopicTypes = List<Reading>;"));
  EXPECT_TRUE(MirrorHas(text, "using AllStructs = List<Stamp, Reading>;"));
}

TEST(Model, ValidateNamesUnknownTypesAndNameClashes) {
  Model model = DemoModel();
  EXPECT_TRUE(Validate(model).empty());
  model.structs[1].members[0].type.struct_name = "demo_msgs::msg::Missing";
  Struct clash = model.structs[0];
  clash.package = "other_msgs";
  clash.file = "other_msgs/msg/Stamp.idl";
  model.structs.push_back(clash);
  const auto problems = Validate(model);
  ASSERT_EQ(problems.size(), 2u);
  EXPECT_EQ(problems[0], "demo_msgs/msg/Reading.idl: demo_msgs::msg::Reading.stamp: unknown type "
                         "demo_msgs::msg::Missing");
  EXPECT_EQ(problems[1], "other_msgs/msg/Stamp.idl: struct other_msgs::msg::Stamp: the name Stamp "
                         "is taken by demo_msgs::msg::Stamp (demo_msgs/msg/Stamp.idl)");
}

TEST(Emit, PartsChooseTheFiles) {
  const auto files = Emit(DemoModel(), Naming("demo::msgs"), {"mirrors", "cyclone"});
  std::vector<std::string> paths;
  for (const auto& f : files) paths.push_back(f.path);
  EXPECT_EQ(paths, (std::vector<std::string>{
                       "include/demo/msgs/demo_msgs/msg/Stamp.hpp",
                       "include/demo/msgs/demo_msgs/msg/Reading.hpp", "include/demo/msgs/all.hpp",
                       "include/demo/msgs/topic_types.hpp", "include/demo/msgs/ros2msg.hpp",
                       "cyclone/demo/msgs/cyclone_glue.hpp", "cyclone/demo/msgs/cyclone_glue.cpp"}));
}

}  // namespace
}  // namespace overwatch::idlgen::test

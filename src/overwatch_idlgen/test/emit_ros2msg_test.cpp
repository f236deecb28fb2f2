// ROS 2 .msg definitions (rosbag2's ros2msg schema): constants, fields, then dependencies.
#include <gtest/gtest.h>

#include "demo_model.hpp"
#include "emit.hpp"

namespace overwatch::idlgen::test {
namespace {

TEST(Ros2Msg, TypeConstantsFieldsThenEachDependencyOnce) {
  const Model model = DemoModel();
  EXPECT_EQ(Ros2MsgDefinition(model, model.structs[1]),
            "uint8 MODE=1\n"
            "string TAG=\"t\"\n"
            "demo_msgs/Stamp stamp\n"
            "string<=8 name\n"
            "string note\n"
            "float32[3] values\n"
            "uint8[] data\n"
            "demo_msgs/Stamp[<=2] history\n"
            "bool[] flags\n"
            "string[] words\n"
            "string<=4[2] codes\n"
            "================================================================================\n"
            "MSG: demo_msgs/msg/Stamp\n"
            "int32 sec\n");
  EXPECT_EQ(Ros2MsgDefinition(model, model.structs[0]), "int32 sec\n");
}

TEST(Ros2Msg, HeaderHasNameAndRawStringPerStruct) {
  const std::string text = Ros2MsgHeaderText(DemoModel(), Naming("demo::msgs"));
  EXPECT_NE(text.find("struct Ros2Msg<Reading> {\n"
                      "  static constexpr std::string_view kName = \"demo_msgs/msg/Reading\";\n"
                      "  static constexpr std::string_view kDefinition = R\"ros2msg(uint8 MODE=1\n"),
            std::string::npos);
}

}  // namespace
}  // namespace overwatch::idlgen::test

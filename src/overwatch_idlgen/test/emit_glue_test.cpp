// Both vendors' conversions and the sample makers, one statement per member kind.
#include <gtest/gtest.h>

#include "demo_model.hpp"
#include "emit.hpp"

namespace overwatch::idlgen::test {
namespace {

bool Contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

class Glue : public ::testing::Test {
 protected:
  Model model = DemoModel();
  Naming naming{"demo::msgs"};
};

TEST_F(Glue, FastDdsCopiesInMovesOutAndChecksBounds) {
  const std::string text = FastDdsGlueSourceText(model, naming);
  EXPECT_TRUE(Contains(text, "void ToWire(const ::demo::msgs::Reading& in, "
                             "::demo_msgs::msg::Reading& out) {\n"
                             "  ToWire(in.stamp, out.stamp());\n"
                             "  wire::CopyBounded(in.name, out.name(), \"Reading.name\");\n"
                             "  out.note() = in.note;\n"
                             "  out.values() = in.values;\n"
                             "  out.data() = in.data;\n"
                             "  wire::CheckSize(in.history.size(), 2, \"Reading.history\");\n"
                             "  out.history().resize(in.history.size());\n"
                             "  for (std::size_t i = 0; i < in.history.size(); ++i) "
                             "ToWire(in.history[i], out.history()[i]);\n"
                             "  out.flags() = in.flags;\n"
                             "  out.words() = in.words;\n"
                             "  for (std::size_t i = 0; i < 2; ++i) "
                             "wire::CopyBounded(in.codes[i], out.codes()[i], \"Reading.codes\");\n}\n"));
  EXPECT_TRUE(Contains(text, "  FromWire(std::move(in.stamp()), out.stamp);\n"
                             "  out.name = in.name().to_string();\n"
                             "  out.note = std::move(in.note());\n"
                             "  out.values = std::move(in.values());\n"
                             "  out.data = std::move(in.data());\n"));
  const std::string header = FastDdsGlueHeaderText(model, naming);
  EXPECT_TRUE(Contains(header, "#include \"demo_msgs/msg/Stamp.h\"\n"
                               "#include \"demo_msgs/msg/ReadingPubSubTypes.h\"\n"));
  EXPECT_TRUE(Contains(header, "  using PubSub = ::demo_msgs::msg::ReadingPubSubType;\n"));
  EXPECT_FALSE(Contains(header, "StampPubSubType"));  // Stamp is not a @topic
}

TEST_F(Glue, CycloneBorrowsFromTheSampleAndScratch) {
  const std::string text = CycloneGlueSourceText(model, naming);
  EXPECT_TRUE(Contains(text, "  ToWire(in.stamp, out.stamp, scratch);\n"
                             "  wire::CopyBounded(in.name, out.name, \"Reading.name\");\n"
                             "  out.note = wire::Borrow(in.note);\n"
                             "  std::copy(in.values.begin(), in.values.end(), out.values);\n"
                             "  wire::Borrow(in.data, out.data);\n"
                             "  wire::CheckSize(in.history.size(), 2, \"Reading.history\");\n"
                             "  {\n    auto* buffer = wire::Allocate(out.history, in.history.size(), "
                             "scratch);\n"));
  EXPECT_TRUE(Contains(text, "  wire::BorrowBools(in.flags, out.flags, scratch);\n"
                             "  wire::BorrowStrings(in.words, out.words, scratch);\n"));
  EXPECT_TRUE(Contains(text, "  out.history.resize(in.history._length);\n"));
  EXPECT_TRUE(Contains(text, "  wire::CopyStrings(in.words, out.words);\n"));
  // Stamp has nothing to borrow from scratch.
  EXPECT_TRUE(Contains(text, "demo_msgs_msg_Stamp& out, wire::Scratch& scratch) {\n"
                             "  (void)scratch;"));
  const std::string header = CycloneGlueHeaderText(model, naming);
  EXPECT_TRUE(Contains(header, "return demo_msgs_msg_Reading_desc; }"));
  EXPECT_FALSE(Contains(header, "demo_msgs_msg_Stamp_desc"));
}

TEST_F(Glue, SamplesRespectBoundsAndFillEveryElement) {
  const std::string text = SamplesSourceText(model, naming);
  EXPECT_TRUE(Contains(text, "  FillSample(rng, out.stamp);\n"
                             "  out.name = Text(rng, 8);\n"
                             "  out.note = Text(rng, Count(rng, 16));\n"
                             "  for (auto&& e : out.values) e = Number<float>(rng);\n"
                             "  out.data.resize(Count(rng, 8));\n"
                             "  for (auto&& e : out.data) e = Number<std::uint8_t>(rng);\n"
                             "  out.history.resize(Count(rng, 2));\n"));
  const std::string header = SamplesHeaderText(model, naming);
  EXPECT_TRUE(Contains(header, "static constexpr auto kPointers = std::make_tuple("
                               "&::demo::msgs::Reading::stamp, &::demo::msgs::Reading::name"));
}

}  // namespace
}  // namespace overwatch::idlgen::test

#pragma once
// The generated structs of idl/ (overwatch::msgs) and of the test IDL (test/idl,
// overwatch::test_msgs) as gtest type lists, and readable test names for them. Nothing here
// names a type: the lists are the generator's.
#include <random>
#include <string>
#include <tuple>
#include <utility>

#include <gtest/gtest.h>

#include "overwatch/dds/errors.hpp"

#include "overwatch/msgs/samples.hpp"
#include "overwatch/msgs/topic_types.hpp"
#include "overwatch/test_msgs/samples.hpp"
#include "overwatch/test_msgs/topic_types.hpp"
#include "test_support.hpp"

namespace overwatch::dds::test {

template <class... A, class... B>
::testing::Types<A..., B...> ConcatTypes(std::tuple<A...>, std::tuple<B...>);

// Every struct, nested ones included, of both IDLs.
using AllStructs = decltype(ConcatTypes(std::declval<msgs::AllStructs<std::tuple>>(),
                                        std::declval<test_msgs::AllStructs<std::tuple>>()));
// Every @topic struct of both IDLs.
using AllTopicTypes = decltype(ConcatTypes(std::declval<msgs::TopicTypes<std::tuple>>(),
                                           std::declval<test_msgs::TopicTypes<std::tuple>>()));

// "overwatch::msgs::Image" -> "msgs_Image".
class GeneratedTypeNames {
 public:
  template <class T>
  static std::string GetName(int) {
    std::string name = ::testing::internal::GetTypeName<T>();
    const std::string prefix = "overwatch::";
    if (name.compare(0, prefix.size(), prefix) == 0) name.erase(0, prefix.size());
    for (std::size_t at = name.find("::"); at != std::string::npos; at = name.find("::")) {
      name.replace(at, 2, "_");
    }
    return name;
  }
};

// Calls f(member pointer, member name) for each member of T, in IDL order (generated
// overwatch::idl::Members<T>, samples.hpp).
template <class T, class F>
void ForEachMember(F&& f) {
  std::apply(
      [&f](auto... pointers) {
        std::size_t i = 0;
        (f(pointers, idl::Members<T>::kNames[i++]), ...);
      },
      idl::Members<T>::kPointers);
}

// Over-bound samples, each with the InvalidSampleError its ToWire must throw (one wording for
// both vendors: wire_bounds.hpp). to_wire(sample) converts sample with one vendor's glue.
template <class ToWire>
void ExpectBoundsEnforced(ToWire to_wire) {
  auto expect = [&to_wire](const auto& sample, const std::string& what) {
    try {
      to_wire(sample);
      ADD_FAILURE() << "no InvalidSampleError; expected " << what;
    } catch (const InvalidSampleError& e) {
      EXPECT_EQ(std::string(e.what()), what);
    }
  };
  std::mt19937 rng(24);
  const auto good = MakeSample<test_msgs::Everything>(rng);
  auto text = good;
  text.bounded_text += "x";
  expect(text, "Everything.bounded_text: 17 characters, at most 16");
  auto nested = good;
  nested.inner_array[1].tag.assign(9, 't');
  expect(nested, "Inner.tag: 9 characters, at most 8");
  auto shorts = good;
  shorts.bounded_shorts.assign(6, 1);
  expect(shorts, "Everything.bounded_shorts: 6 elements, at most 5");
  auto inners = good;
  inners.bounded_inners.resize(4);
  expect(inners, "Everything.bounded_inners: 4 elements, at most 3");
  msgs::RobotMessage message;
  message.text.assign(81, 'x');
  expect(message, "RobotMessage.text: 81 characters, at most 80");
  msgs::PositionReport report;
  report.robot.assign(33, 'r');
  expect(report, "PositionReport.robot: 33 characters, at most 32");
}

}  // namespace overwatch::dds::test

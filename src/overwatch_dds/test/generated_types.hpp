#pragma once
// The generated structs of idl/ (overwatch::msgs) and of the test IDL (test/idl,
// overwatch::test_msgs) as gtest type lists, and readable test names for them. Nothing here
// names a type: the lists are the generator's.
#include <string>
#include <tuple>
#include <utility>

#include <gtest/gtest.h>

#include "overwatch/msgs/samples.hpp"
#include "overwatch/msgs/topic_types.hpp"
#include "overwatch/test_msgs/samples.hpp"
#include "overwatch/test_msgs/topic_types.hpp"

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

}  // namespace overwatch::dds::test

#pragma once
// Bound checks shared by both vendors' conversions (the generated glue calls them through
// fastdds_convert.hpp and cyclone_convert.hpp): a string or sequence over its IDL bound is an
// InvalidSampleError naming the field, and nothing is sent (never truncated).
#include <cstddef>
#include <string>

#include "overwatch/dds/errors.hpp"

namespace overwatch::dds::wire {

// field: "RobotMessage.text". A string<N> holds at most N characters.
inline void CheckLength(std::size_t length, std::size_t bound, const char* field) {
  if (length > bound) {
    throw InvalidSampleError(std::string(field) + ": " + std::to_string(length) +
                             " characters, at most " + std::to_string(bound));
  }
}

// A sequence<T, N> holds at most N elements.
inline void CheckSize(std::size_t size, std::size_t bound, const char* field) {
  if (size > bound) {
    throw InvalidSampleError(std::string(field) + ": " + std::to_string(size) +
                             " elements, at most " + std::to_string(bound));
  }
}

}  // namespace overwatch::dds::wire

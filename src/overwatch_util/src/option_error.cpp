#include "overwatch/util/option_error.hpp"

#include <utility>

namespace overwatch::util {

OptionError::OptionError(std::string field, std::string problem)
    : std::invalid_argument(field + ": " + problem),
      field_(std::move(field)),
      problem_(std::move(problem)) {}

OptionError::OptionError(std::string field, std::string value, std::string problem)
    : std::invalid_argument(field + " = " + value + ": " + problem),
      field_(std::move(field)),
      value_(std::move(value)),
      problem_(std::move(problem)) {}

std::string OptionError::Detail() const {
  return value_.empty() ? problem_ : problem_ + ", got " + value_;
}

}  // namespace overwatch::util

#pragma once
// The one error every options struct's Validate() throws for a field it rejects. It carries
// the field as the struct names it (a YAML-style path such as "camera.hfov_rad", or
// "<Struct>.<field>" for structs no file describes), the offending value as text and the
// problem, so that a loader turns it into a ConfigError naming file and key without parsing
// what() back.
#include <stdexcept>
#include <string>

namespace overwatch::util {

class OptionError : public std::invalid_argument {
 public:
  // A problem that is not about one value: what() is "<field>: <problem>".
  OptionError(std::string field, std::string problem);
  // A rejected value: what() is "<field> = <value>: <problem>".
  OptionError(std::string field, std::string value, std::string problem);

  const std::string& field() const { return field_; }
  const std::string& value() const { return value_; }  // empty: not about one value
  const std::string& problem() const { return problem_; }
  // The problem followed by the value, as a loader reports it under the field's key:
  // "must be in (0.1, 2.6], got 3" (just the problem when there is no value).
  std::string Detail() const;

 private:
  std::string field_;
  std::string value_;
  std::string problem_;
};

}  // namespace overwatch::util

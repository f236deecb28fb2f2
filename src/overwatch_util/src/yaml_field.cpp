#include "overwatch/util/yaml_field.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

#include "overwatch/util/config_error.hpp"

namespace overwatch::util {
namespace {

std::string OneLine(std::string text, std::size_t max_len = 40) {
  for (char& c : text) {
    if (c == '\n' || c == '\r' || c == '\t') c = ' ';
  }
  if (text.size() > max_len) text = text.substr(0, max_len) + "...";
  return text;
}

[[noreturn]] void Raise(ErrorFn fail, const std::string& file, const std::string& key,
                        const std::string& problem) {
  if (fail != nullptr) fail(file, key, problem);
  throw ConfigError(file, key, problem);  // an ErrorFn that returned: still never return
}

}  // namespace

YamlField::YamlField(YAML::Node node, std::string file, std::string path, ErrorFn fail)
    : node_(std::move(node)), file_(std::move(file)), path_(std::move(path)), fail_(fail) {}

YamlField YamlField::Child(YAML::Node node, std::string path) const {
  return YamlField(std::move(node), file_, std::move(path), fail_);
}

void YamlField::Fail(const std::string& problem) const { Raise(fail_, file_, path_, problem); }

std::string YamlField::Describe() const {
  if (!IsDefined()) return "nothing";
  if (node_.IsScalar()) return "'" + OneLine(node_.Scalar()) + "'";
  if (node_.IsSequence()) return "a list";
  return "a map";
}

void YamlField::ExpectMap() const {
  if (!node_.IsMap()) Fail("expected a map, got " + Describe());
}

YamlField YamlField::Optional(const std::string& key) const {
  ExpectMap();
  const std::string child_path = path_.empty() ? key : path_ + "." + key;
  return Child(node_[key], child_path);
}

YamlField YamlField::Required(const std::string& key) const {
  YamlField child = Optional(key);
  if (!child.IsDefined()) child.Fail("missing required key");
  return child;
}

void YamlField::RejectUnknownKeys(const std::vector<const char*>& allowed) const {
  ExpectMap();
  for (const auto& item : node_) {
    const std::string key = item.first.Scalar();
    bool known = false;
    for (const char* name : allowed) known = known || key == name;
    if (!known) {
      std::string list;
      for (const char* name : allowed) list += (list.empty() ? "" : ", ") + std::string(name);
      Child(item.second, path_.empty() ? key : path_ + "." + key)
          .Fail("unknown key (allowed: " + list + ")");
    }
  }
}

std::size_t YamlField::ExpectSequence(int exact_size, std::size_t min_size) const {
  if (!node_.IsSequence()) Fail("expected a list, got " + Describe());
  const std::size_t n = node_.size();
  if (exact_size >= 0 && n != static_cast<std::size_t>(exact_size)) {
    Fail("expected a list of " + std::to_string(exact_size) + " values, got " +
         std::to_string(n));
  }
  if (n < min_size) {
    Fail("expected at least " + std::to_string(min_size) + " entries, got " + std::to_string(n));
  }
  return n;
}

YamlField YamlField::At(std::size_t index) const {
  return Child(node_[index], path_ + "[" + std::to_string(index) + "]");
}

double YamlField::AsDouble() const {
  if (!IsDefined() || !node_.IsScalar()) Fail("expected a number, got " + Describe());
  double value = 0;
  if (!YAML::convert<double>::decode(node_, value)) Fail("expected a number, got " + Describe());
  if (!std::isfinite(value)) Fail("expected a finite number, got " + Describe());
  return value;
}

int YamlField::AsInt() const {
  if (!IsDefined() || !node_.IsScalar()) Fail("expected an integer, got " + Describe());
  int value = 0;
  if (!YAML::convert<int>::decode(node_, value)) Fail("expected an integer, got " + Describe());
  return value;
}

bool YamlField::AsBool() const {
  bool value = false;
  if (!IsDefined() || !node_.IsScalar() || !YAML::convert<bool>::decode(node_, value)) {
    Fail("expected true or false, got " + Describe());
  }
  return value;
}

std::string YamlField::AsString() const {
  if (!IsDefined() || !node_.IsScalar()) Fail("expected a string, got " + Describe());
  return node_.Scalar();
}

void ReadFields(const YamlField& section, const std::vector<FieldRef>& fields, Presence presence) {
  std::vector<const char*> names;
  for (const FieldRef& ref : fields) names.push_back(ref.name);
  section.RejectUnknownKeys(names);
  for (const FieldRef& ref : fields) {
    const YamlField f = presence == Presence::kRequired ? section.Required(ref.name)
                                                        : section.Optional(ref.name);
    if (!f.IsDefined()) continue;
    if (auto* d = std::get_if<double*>(&ref.target)) **d = f.AsDouble();
    if (auto* i = std::get_if<int*>(&ref.target)) **i = f.AsInt();
    if (auto* b = std::get_if<bool*>(&ref.target)) **b = f.AsBool();
  }
}

std::string ReadConfigFile(const std::string& path, ErrorFn fail) {
  std::ifstream in(path);
  if (!in) Raise(fail, path, "<document>", "cannot open the file");
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

YAML::Node ParseYamlDocument(const std::string& text, const std::string& source, ErrorFn fail) {
  try {
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    Raise(fail, source, "<document>",
          "YAML syntax error at line " + std::to_string(e.mark.line + 1) + ", column " +
              std::to_string(e.mark.column + 1) + ": " + e.msg);
  }
}

}  // namespace overwatch::util

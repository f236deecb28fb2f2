#include "overwatch/netlab/link_plan.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <set>
#include <sstream>

namespace overwatch::netlab {

namespace {

const char* const kKeys = "delay_ms, jitter_ms, loss, rate_kbit, order";
const std::set<std::string> kKeySet{"delay_ms", "jitter_ms", "loss", "rate_kbit", "order"};
const char* const kForm = "expected ROBOT[.up|.down]:KEY=VALUE[,KEY=VALUE...]";

std::string Quote(const std::string& spec) { return "--link '" + spec + "'"; }

}  // namespace

double ParseValue(const std::string& where, const std::string& key, const std::string& text) {
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || errno == ERANGE || !std::isfinite(v)) {
    throw LinkSpecError(where + ": " + key + " '" + text + "' is not a number");
  }
  ValidateValue(key, v, where);
  return v;
}

namespace {

bool IsRobotName(const std::string& s) {
  if (s.empty() || s.size() > 32 || !std::isalpha(static_cast<unsigned char>(s[0]))) return false;
  return std::all_of(s.begin(), s.end(),
                     [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; });
}

std::vector<std::string> Split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::stringstream in(s);
  std::string item;
  while (std::getline(in, item, sep)) out.push_back(item);
  if (!s.empty() && s.back() == sep) out.emplace_back();
  return out;
}

}  // namespace

LinkOverride ParseLinkSpec(const std::string& spec) {
  const auto colon = spec.find(':');
  if (colon == std::string::npos || colon == 0 || colon + 1 == spec.size()) {
    throw LinkSpecError(Quote(spec) + ": " + kForm);
  }
  LinkOverride o;
  std::string selector = spec.substr(0, colon);
  if (const auto dot = selector.find('.'); dot != std::string::npos) {
    const std::string dir = selector.substr(dot + 1);
    if (dir != "up" && dir != "down") {
      throw LinkSpecError(Quote(spec) + ": direction '" + dir + "' must be up or down");
    }
    o.both = false;
    o.direction = dir == "up" ? Direction::kUp : Direction::kDown;
    selector.resize(dot);
  }
  if (!IsRobotName(selector)) {
    throw LinkSpecError(Quote(spec) + ": robot '" + selector +
                        "' must be a letter then up to 31 letters, digits or _");
  }
  o.robot = selector;
  for (const std::string& pair : Split(spec.substr(colon + 1), ',')) {
    const auto eq = pair.find('=');
    if (eq == std::string::npos || eq == 0) {
      throw LinkSpecError(Quote(spec) + ": '" + pair + "': " + kForm);
    }
    const std::string key = pair.substr(0, eq);
    if (!kKeySet.count(key)) {
      throw LinkSpecError(Quote(spec) + ": unknown key '" + key + "' (keys: " + kKeys + ")");
    }
    if (!o.values.emplace(key, pair.substr(eq + 1)).second) {
      throw LinkSpecError(Quote(spec) + ": key '" + key + "' given twice");
    }
  }
  return o;
}

void Apply(const LinkOverride& o, const std::string& spec, LinkParams& p) {
  for (const auto& [key, text] : o.values) {
    if (key == "order") {
      if (text != "keep" && text != "reorder") {
        throw LinkSpecError(Quote(spec) + ": order '" + text + "' must be keep or reorder");
      }
      p.order = text == "keep" ? Order::kKeep : Order::kReorder;
      continue;
    }
    const double v = ParseValue(Quote(spec), key, text);  // alone; combinations: per link
    if (key == "delay_ms") p.delay_ms = v;
    if (key == "jitter_ms") p.jitter_ms = v;
    if (key == "loss") p.loss = v;
    if (key == "rate_kbit") p.rate_kbit = v;
  }
}

LinkPlan::LinkPlan(std::vector<std::string> robots, const LinkOptions& options)
    : robots_(std::move(robots)) {
  Validate(options.all, "--link-delay-ms/--link-jitter-ms/--link-loss/--link-rate-kbit");
  std::vector<std::pair<LinkOverride, std::string>> overrides;
  for (const std::string& spec : options.specs) {
    LinkOverride o = ParseLinkSpec(spec);
    if (std::find(robots_.begin(), robots_.end(), o.robot) == robots_.end()) {
      std::string names;
      for (const auto& r : robots_) names += (names.empty() ? "" : ", ") + r;
      throw LinkSpecError(Quote(spec) + ": robot '" + o.robot + "' is not in this run (robots: " +
                          names + ")");
    }
    LinkParams scratch;
    Apply(o, spec, scratch);  // values checked even where a more specific spec overrides them
    overrides.emplace_back(std::move(o), spec);
  }
  for (const std::string& robot : robots_) {
    for (const Direction d : {Direction::kUp, Direction::kDown}) {
      LinkParams p = options.all;
      for (const bool specific : {false, true}) {
        for (const auto& [o, spec] : overrides) {
          if (o.robot == robot && o.both != specific && (o.both || o.direction == d)) Apply(o, spec, p);
        }
      }
      Validate(p, "link " + robot + "." + std::string(to_string(d)));
      links_[{robot, d}] = p;
    }
  }
}

bool LinkPlan::Impaired() const {
  return std::any_of(links_.begin(), links_.end(), [](const auto& kv) {
    const LinkParams& p = kv.second;
    return p.delay_ms > 0 || p.jitter_ms > 0 || p.loss > 0 || p.rate_kbit > 0;
  });
}

}  // namespace overwatch::netlab

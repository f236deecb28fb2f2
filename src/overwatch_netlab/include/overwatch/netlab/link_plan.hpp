#pragma once
// The links of one run: every robot's link in both directions, from the options of the launch
// scripts (docs/network.md, "Options"):
//   --link-delay-ms D --link-jitter-ms J --link-loss P --link-rate-kbit R   every link, both ways
//   --link SELECTOR:KEY=VALUE[,KEY=VALUE...]                                overrides, repeatable
// SELECTOR is ROBOT (both directions), ROBOT.up or ROBOT.down; KEY is delay_ms, jitter_ms,
// loss, rate_kbit or order (keep | reorder). The more specific selector wins whatever the order
// on the command line; among specs of one selector the later wins, key by key.
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "overwatch/netlab/link_params.hpp"

namespace overwatch::netlab {

struct LinkOptions {
  LinkParams all;                  // the --link-* options
  std::vector<std::string> specs;  // the --link values, in command-line order
};

// One parsed --link value.
struct LinkOverride {
  std::string robot;
  bool both = true;                 // no direction given
  Direction direction = Direction::kUp;
  std::map<std::string, std::string> values;  // KEY -> VALUE text, checked by Apply
};

// The number `text` for KEY (delay_ms, jitter_ms, loss, rate_kbit) of option `where`, range
// checked; throws LinkSpecError naming where, the key and the text.
double ParseValue(const std::string& where, const std::string& key, const std::string& text);

// Parses one --link value; throws LinkSpecError naming the spec.
LinkOverride ParseLinkSpec(const std::string& spec);

// Applies the override's values to p; throws LinkSpecError naming the spec, key and value.
void Apply(const LinkOverride& o, const std::string& spec, LinkParams& p);

class LinkPlan {
 public:
  // Throws LinkSpecError: a bad global value, a malformed spec, a robot not in `robots`, or a
  // link whose combined values are inconsistent (jitter above delay).
  LinkPlan(std::vector<std::string> robots, const LinkOptions& options);

  const std::vector<std::string>& robots() const { return robots_; }
  const LinkParams& At(const std::string& robot, Direction d) const {
    return links_.at({robot, d});
  }
  // Any impairment at all (else the lab is a plain switched network).
  bool Impaired() const;

 private:
  std::vector<std::string> robots_;
  std::map<std::pair<std::string, Direction>, LinkParams> links_;
};

}  // namespace overwatch::netlab

#include "overwatch/dds/endpoint_qos.hpp"

#include <fnmatch.h>

#include <algorithm>
#include <sstream>

namespace overwatch::dds {

namespace {

std::string Period(const std::optional<Duration>& d) {
  if (!d) return "infinite";
  const auto ns = d->count();
  std::ostringstream out;
  if (ns % 1'000'000'000 == 0) {
    out << ns / 1'000'000'000 << " s";
  } else if (ns % 1'000'000 == 0) {
    out << ns / 1'000'000 << " ms";
  } else {
    out << ns << " ns";
  }
  return out.str();
}

// Infinite is the longest period.
bool Longer(const std::optional<Duration>& a, const std::optional<Duration>& b) {
  if (!a) return static_cast<bool>(b);
  return b && *a > *b;
}

bool PartitionsMatch(const std::vector<std::string>& a, const std::vector<std::string>& b) {
  const std::vector<std::string> none{""};
  const auto& x = a.empty() ? none : a;
  const auto& y = b.empty() ? none : b;
  for (const auto& p : x) {
    for (const auto& q : y) {
      if (p == q || fnmatch(p.c_str(), q.c_str(), 0) == 0 || fnmatch(q.c_str(), p.c_str(), 0) == 0) {
        return true;
      }
    }
  }
  return false;
}

}  // namespace

std::string_view to_string(DurabilityKind d) {
  switch (d) {
    case DurabilityKind::kVolatile: return "volatile";
    case DurabilityKind::kTransientLocal: return "transient_local";
    case DurabilityKind::kTransient: return "transient";
    case DurabilityKind::kPersistent: return "persistent";
  }
  return "volatile";
}

std::string_view to_string(OwnershipKind o) {
  switch (o) {
    case OwnershipKind::kShared: return "shared";
    case OwnershipKind::kExclusive: return "exclusive";
  }
  return "shared";
}

EndpointQos EndpointQos::From(const QosProfile& p) {
  EndpointQos q;
  q.reliability = p.reliability;
  switch (p.durability) {
    case Durability::kVolatile: q.durability = DurabilityKind::kVolatile; break;
    case Durability::kTransientLocal: q.durability = DurabilityKind::kTransientLocal; break;
  }
  q.history = p.history;
  q.depth = p.depth;
  q.deadline = p.deadline;
  q.liveliness = p.liveliness;
  q.liveliness_lease = p.liveliness_lease;
  return q;
}

std::vector<QosIncompatibility> CheckCompatibility(const EndpointQos& offered,
                                                   const EndpointQos& requested) {
  std::vector<QosIncompatibility> out;
  auto fail = [&](QosPolicy p, const std::string& reason) { out.push_back({p, reason}); };
  if (offered.reliability < requested.reliability) {
    fail(QosPolicy::kReliability, "reader requests " + std::string(to_string(requested.reliability)) +
                                      ", writer offers " + std::string(to_string(offered.reliability)));
  }
  if (offered.durability < requested.durability) {
    fail(QosPolicy::kDurability, "reader requests " + std::string(to_string(requested.durability)) +
                                     ", writer offers " + std::string(to_string(offered.durability)));
  }
  if (Longer(offered.deadline, requested.deadline)) {
    fail(QosPolicy::kDeadline, "reader requests a deadline of " + Period(requested.deadline) +
                                   ", writer offers " + Period(offered.deadline));
  }
  if (offered.liveliness < requested.liveliness) {
    fail(QosPolicy::kLiveliness, "reader requests liveliness " + std::string(to_string(requested.liveliness)) +
                                     ", writer offers " + std::string(to_string(offered.liveliness)));
  } else if (Longer(offered.liveliness_lease, requested.liveliness_lease)) {
    fail(QosPolicy::kLiveliness, "reader requests a liveliness lease of " +
                                     Period(requested.liveliness_lease) + ", writer offers " +
                                     Period(offered.liveliness_lease));
  }
  if (offered.ownership != requested.ownership) {
    fail(QosPolicy::kOwnership, "reader requests " + std::string(to_string(requested.ownership)) +
                                    " ownership, writer offers " + std::string(to_string(offered.ownership)));
  }
  if (!PartitionsMatch(offered.partitions, requested.partitions)) {
    fail(QosPolicy::kPartition, "no partition in common");
  }
  return out;
}

std::string Describe(const EndpointQos& q) {
  std::ostringstream out;
  out << to_string(q.reliability) << ", " << to_string(q.durability);
  if (q.history) {
    out << ", " << to_string(*q.history);
    if (*q.history == History::kKeepLast && q.depth) out << ' ' << *q.depth;
  }
  out << ", deadline " << Period(q.deadline) << ", " << to_string(q.liveliness) << " lease "
      << Period(q.liveliness_lease) << ", " << to_string(q.ownership);
  if (q.ownership == OwnershipKind::kExclusive) out << " strength " << q.ownership_strength;
  if (!q.partitions.empty()) {
    out << ", partitions";
    for (const auto& p : q.partitions) out << " \"" << p << '"';
  }
  return out.str();
}

}  // namespace overwatch::dds

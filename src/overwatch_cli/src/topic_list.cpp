// `overwatch topic list` and `topic info`.
#include <map>
#include <set>

#include "commands.hpp"
#include "graph_view.hpp"
#include "names.hpp"

namespace overwatch::cli {

namespace {

struct TopicSummary {
  std::set<std::string> types;
  int publishers = 0;
  int subscribers = 0;
};

std::map<std::string, TopicSummary> Summarise(const GraphView& view) {
  std::map<std::string, TopicSummary> topics;
  for (const auto* list : {&view.discovery.writers, &view.discovery.readers}) {
    for (const auto& e : *list) {
      const auto name = RosTopicName(e.topic);
      if (!name) continue;
      TopicSummary& t = topics[*name];
      t.types.insert(RosTypeName(e.type_name));
      (e.kind == dds::EntityKind::kWriter ? t.publishers : t.subscribers)++;
    }
  }
  return topics;
}

std::string Types(const TopicSummary& t) {
  std::string out;
  for (const auto& type : t.types) out += (out.empty() ? "" : ", ") + type;
  return out;
}

std::string Count(int n, const char* what) {
  return std::to_string(n) + " " + what + (n == 1 ? "" : "s");
}

void PrintEndpoint(std::ostream& out, const GraphView& view, const dds::EndpointInfo& e) {
  const auto node = view.NodeOf(e.guid);
  const auto* participant = view.Participant(e.participant);
  out << "Node name: " << (node ? node->name : "_NODE_NAME_UNKNOWN_") << "\n"
      << "Node namespace: " << (node ? node->ns : "_NODE_NAMESPACE_UNKNOWN_") << "\n"
      << "Topic type: " << RosTypeName(e.type_name) << "\n"
      // As ros2cli: the REP-2011 hash from the endpoint's USER_DATA, INVALID when it sent none.
      << "Topic type hash: " << dds::TypeHashOf(e.user_data).value_or("INVALID") << "\n"
      << "Endpoint type: " << (e.kind == dds::EntityKind::kWriter ? "PUBLISHER" : "SUBSCRIPTION")
      << "\n"
      << "GID: " << e.guid.ToString() << "\n"
      << "Vendor: " << dds::VendorName(participant ? participant->vendor_id : 0) << "\n"
      << "QoS profile: " << dds::Describe(e.qos) << "\n\n";
}

}  // namespace

void TopicList(const Context& c, const TopicListOptions& o) {
  GraphObserver observer(c.participant);
  const auto topics = Summarise(observer.Collect(c.spin));
  std::ostream& out = *c.out;
  if (!o.verbose) {
    for (const auto& [name, t] : topics) {
      out << name << (o.types ? " [" + Types(t) + "]" : "") << "\n";
    }
    return;
  }
  out << "Published topics:\n";
  for (const auto& [name, t] : topics) {
    if (t.publishers > 0) out << " * " << name << " [" << Types(t) << "] " << Count(t.publishers, "publisher") << "\n";
  }
  out << "\nSubscribed topics:\n";
  for (const auto& [name, t] : topics) {
    if (t.subscribers > 0) out << " * " << name << " [" << Types(t) << "] " << Count(t.subscribers, "subscriber") << "\n";
  }
}

void TopicInfo(const Context& c, const std::string& topic, bool verbose) {
  const auto dds_name = DdsTopicName(topic);
  if (!dds_name) throw UsageError("topic info: " + topic + ": not a valid ROS 2 topic name");
  GraphObserver observer(c.participant);
  const auto on_topic = [&](const GraphView& v) {
    for (const auto* list : {&v.discovery.writers, &v.discovery.readers}) {
      for (const auto& e : *list) {
        if (e.topic == *dds_name) return true;
      }
    }
    return false;
  };
  // All the endpoints discovery will show within the spin time, not just the first.
  const GraphView view = observer.Collect(c.spin);
  if (!on_topic(view)) {
    throw UsageError("topic info: " + topic + ": no such topic on domain " +
                     std::to_string(c.participant.domain_id));
  }
  std::vector<const dds::EndpointInfo*> writers, readers;
  for (const auto& e : view.discovery.writers) if (e.topic == *dds_name) writers.push_back(&e);
  for (const auto& e : view.discovery.readers) if (e.topic == *dds_name) readers.push_back(&e);
  std::set<std::string> types;
  for (const auto* list : {&writers, &readers}) for (const auto* e : *list) types.insert(RosTypeName(e->type_name));
  std::ostream& out = *c.out;
  out << "Type: " << Types(TopicSummary{types, 0, 0}) << "\n\n"
      << "Publisher count: " << writers.size() << "\n\n";
  if (verbose) for (const auto* e : writers) PrintEndpoint(out, view, *e);
  out << "Subscription count: " << readers.size() << "\n\n";
  if (verbose) for (const auto* e : readers) PrintEndpoint(out, view, *e);
  if (!verbose) return;
  for (const auto* w : writers) {
    for (const auto* r : readers) {
      for (const auto& bad : dds::CheckCompatibility(w->qos, r->qos)) {
        out << "Incompatible QoS: publisher " << w->guid.ToString() << " -> subscription "
            << r->guid.ToString() << ": policy " << dds::to_string(bad.policy) << ": "
            << bad.reason << "\n";
      }
    }
  }
}

}  // namespace overwatch::cli

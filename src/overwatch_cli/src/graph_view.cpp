#include "graph_view.hpp"

#include <algorithm>
#include <chrono>

namespace overwatch::cli {

namespace {

dds::ParticipantOptions WithoutNode(dds::ParticipantOptions options) {
  options.ros_node = {};
  return options;
}

bool Has(const std::vector<dds::Guid>& gids, const dds::Guid& g) {
  return std::find(gids.begin(), gids.end(), g) != gids.end();
}

}  // namespace

std::vector<NodeView> GraphView::Nodes() const {
  std::vector<NodeView> out;
  for (const auto& [gid, info] : infos) {
    for (const auto& n : info.nodes) out.push_back({n.node, gid, &n});
  }
  std::sort(out.begin(), out.end(), [](const NodeView& a, const NodeView& b) {
    return a.name.FullName() < b.name.FullName();
  });
  return out;
}

std::optional<dds::RosNodeName> GraphView::NodeOf(const dds::Guid& endpoint) const {
  for (const auto& [gid, info] : infos) {
    for (const auto& n : info.nodes) {
      if (Has(n.writers, endpoint) || Has(n.readers, endpoint)) return n.node;
    }
  }
  return std::nullopt;
}

const dds::ParticipantInfo* GraphView::Participant(const dds::Guid& guid) const {
  for (const auto& p : discovery.participants) {
    if (p.guid == guid) return &p;
  }
  return nullptr;
}

const dds::EndpointInfo* GraphView::Endpoint(const dds::Guid& guid) const {
  for (const auto* list : {&discovery.writers, &discovery.readers}) {
    for (const auto& e : *list) {
      if (e.guid == guid) return &e;
    }
  }
  return nullptr;
}

GraphObserver::GraphObserver(const dds::ParticipantOptions& options)
    : participant_(WithoutNode(options)),
      graph_(participant_, dds::kRosDiscoveryTopic, dds::kParticipantEntitiesInfoType,
             dds::RosDiscoveryReaderQos(), {}, dds::kParticipantEntitiesInfoTypeHash),
      discovery_(WithoutNode(options)) {}

void GraphObserver::Drain() {
  for (const dds::RawSample& s : graph_.Take()) {
    if (auto decoded = dds::DecodeEntitiesInfo(s.data.data(), s.data.size())) {
      infos_[decoded->info.gid] = std::move(decoded->info);
    }
  }
}

GraphView GraphObserver::CollectUntil(const std::function<bool(const GraphView&)>& predicate,
                                      dds::Duration timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  GraphView view;
  while (true) {
    Drain();
    view.discovery = discovery_.Snapshot();
    view.infos.clear();
    for (const auto& [gid, info] : infos_) {
      if (view.Participant(gid) != nullptr) view.infos[gid] = info;
    }
    if (predicate(view) || std::chrono::steady_clock::now() >= deadline) return view;
    graph_.WaitForData(std::chrono::milliseconds(50));
  }
}

GraphView GraphObserver::Collect(dds::Duration spin) {
  // At least `spin`; then, up to 3 x spin, until every ROS 2 participant (USER_DATA enclave=)
  // has had its ros_discovery_info delivered (a late joiner's transient-local sample may lag).
  const auto start = std::chrono::steady_clock::now();
  return CollectUntil(
      [&](const GraphView& v) {
        if (std::chrono::steady_clock::now() - start < spin) return false;
        for (const auto& p : v.discovery.participants) {
          if (dds::EnclaveOf(p.user_data) && v.infos.count(p.guid) == 0) return false;
        }
        return true;
      },
      3 * spin);
}

}  // namespace overwatch::cli

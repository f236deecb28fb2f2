#pragma once
// What a domain holds, as the CLI prints it: DDS discovery (participants, endpoints with their
// QoS) joined with ros_discovery_info (which node owns which endpoint). Collected over a spin
// time, as ros2cli's spin does without a daemon.
#include <map>
#include <memory>
#include <optional>
#include <vector>

#include "overwatch/dds/discovery.hpp"
#include "overwatch/dds/raw.hpp"
#include "overwatch/dds/ros_graph.hpp"
#include "overwatch/dds/type_hash.hpp"

namespace overwatch::cli {

struct NodeView {
  dds::RosNodeName name;
  dds::Guid participant;
  const dds::RosNodeEntities* entities = nullptr;  // points into GraphView::infos
};

struct GraphView {
  dds::DiscoverySnapshot discovery;
  // The latest ros_discovery_info of each participant still in discovery.
  std::map<dds::Guid, dds::ParticipantEntitiesInfo> infos;

  std::vector<NodeView> Nodes() const;  // sorted by full name
  // The node whose writer or reader list has `endpoint`.
  std::optional<dds::RosNodeName> NodeOf(const dds::Guid& endpoint) const;
  const dds::ParticipantInfo* Participant(const dds::Guid& guid) const;
  const dds::EndpointInfo* Endpoint(const dds::Guid& guid) const;
};

class GraphObserver {
 public:
  // Throws what Participant and Discovery throw.
  explicit GraphObserver(const dds::ParticipantOptions& options);
  // Waits `spin`, and longer (up to 3 x spin) until every participant that announces itself as
  // ROS 2 (USER_DATA enclave=) has its ros_discovery_info; returns what was seen.
  GraphView Collect(dds::Duration spin);
  // Waits until predicate(view) or `timeout`; returns the last view.
  GraphView CollectUntil(const std::function<bool(const GraphView&)>& predicate,
                         dds::Duration timeout);
  const dds::Participant& participant() const { return participant_; }

 private:
  void Drain();

  dds::Participant participant_;  // no node of its own
  dds::RawReader graph_;
  dds::Discovery discovery_;
  std::map<dds::Guid, dds::ParticipantEntitiesInfo> infos_;
};

}  // namespace overwatch::cli

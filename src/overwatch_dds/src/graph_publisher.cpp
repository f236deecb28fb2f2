#include "graph_publisher.hpp"

#include <utility>

#include <spdlog/spdlog.h>

#include "overwatch/dds/detail/backend.hpp"
#include "overwatch/dds/errors.hpp"
#include "overwatch/dds/type_hash.hpp"

namespace overwatch::dds::detail {

GraphPublisher::GraphPublisher(const Participant& participant, RosNodeName node,
                               RosDistro layout)
    : registry_(participant.impl()->entities()),
      gid_(participant.impl()->guid()),
      node_(std::move(node)),
      layout_(layout),
      writer_(participant, kRosDiscoveryTopic, kParticipantEntitiesInfoType,
              RosDiscoveryWriterQos(), {}, kParticipantEntitiesInfoTypeHash) {
  Publish();
  registry_->SetObserver([this] { Publish(); });
}

GraphPublisher::~GraphPublisher() { registry_->SetObserver(nullptr); }

ParticipantEntitiesInfo GraphPublisher::Current() const {
  ParticipantEntitiesInfo info;
  info.gid = gid_;
  if (node_.name.empty()) return info;
  RosNodeEntities& entities = info.nodes.emplace_back();
  entities.node = node_;
  for (const RegisteredEntity& e : registry_->Entities()) {
    if (e.topic == kRosDiscoveryTopic) continue;
    (e.kind == EntityKind::kWriter ? entities.writers : entities.readers).push_back(e.guid);
  }
  return info;
}

void GraphPublisher::Publish() {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<std::uint8_t> sample = EncodeEntitiesInfo(Current(), layout_);
  if (sample == last_) return;
  try {
    writer_.Write(sample);
    last_ = std::move(sample);
  } catch (const DdsError& e) {  // the graph is advisory: the node keeps running
    spdlog::warn("overwatch_dds: could not publish {}: {}", kRosDiscoveryTopic, e.what());
  }
}

}  // namespace overwatch::dds::detail

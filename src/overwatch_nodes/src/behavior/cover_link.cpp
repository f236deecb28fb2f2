#include "overwatch/nodes/behavior/cover_link.hpp"

#include <stdexcept>
#include <utility>

#include "overwatch/dds/topics.hpp"
#include "overwatch/nodes/map/cover_wire.hpp"

namespace overwatch::nodes {
namespace {

namespace topics = dds::topics;
using dds::QosProfile;

const std::string& ValidRobot(const std::string& robot) {
  if (!topics::IsValidRobotName(robot)) {
    throw std::invalid_argument("cover link: '" + robot + "' is not a valid robot name");
  }
  return robot;
}

}  // namespace

std::uint64_t CoverLinkCounts::defective() const {
  std::uint64_t n = 0;
  for (const auto& [why, count] : defects) n += count;
  return n;
}

CoverLink::CoverLink(const dds::Participant& participant, std::string robot)
    : robot_(ValidRobot(robot)),
      writer_(participant, std::string(topics::kMapCover), QosProfile::CoverSightings()),
      reader_(participant, std::string(topics::kMapCover), QosProfile::CoverSightings()),
      segments_(participant, std::string(topics::kMapCoverSegments), QosProfile::Map()) {}

void CoverLink::Publish(const std::vector<map::CoverSighting>& sightings) {
  for (const map::CoverSighting& s : sightings) {
    writer_.Write(ToCoverSightingMsg(s));
    ++counts_.sent;
  }
}

std::vector<map::CoverSighting> CoverLink::TakeOthers() {
  std::vector<map::CoverSighting> out;
  for (const msgs::CoverSighting& m : reader_.Take()) {
    const std::string_view defect = CoverSightingDefect(m);
    if (!defect.empty()) {
      ++counts_.defects[std::string(defect)];
      continue;
    }
    if (m.robot == robot_) {
      ++counts_.own;
      continue;
    }
    out.push_back(*ToCoverSighting(m));
    ++counts_.received;
  }
  return out;
}

std::optional<std::vector<map::CoverSegment>> CoverLink::TakeSegments() {
  std::vector<msgs::CoverSegments> samples = segments_.Take();
  if (samples.empty()) return std::nullopt;
  return ToCoverSegments(samples.back());
}

}  // namespace overwatch::nodes

#pragma once
// The DDS deployment's report, in the format of `overwatch mission` (mission_report.hpp): the
// world's ground-truth track and each behavior node's log are replayed, in time order, into the
// same MissionMetrics the in-process runner feeds live, and the result is assembled by the same
// rules (every robot in END within endpoint_radius_m, zero collisions).
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "overwatch/mission/mission_metrics.hpp"
#include "overwatch/mission/mission_options.hpp"
#include "overwatch/mission/mission_result.hpp"
#include "overwatch/nodes/report/behavior_log.hpp"
#include "overwatch/nodes/report/truth_log.hpp"
#include "overwatch/sim/arena.hpp"

namespace overwatch::report {

// The deployment's logs, written by the world (truth) and each behavior node (overwatch_nodes).
using nodes::report::BehaviorLog;
using nodes::report::TruthRow;

struct DeployRun {
  const sim::Arena* arena = nullptr;       // borrowed
  std::uint64_t seed = 0;
  std::vector<TruthRow> truth;             // time order, as the world wrote it
  std::map<std::string, BehaviorLog> behaviors;  // by robot; a robot without a log never ran
  double wall_time_s = 0;                  // the world's, from the start gate opening
  mission::MissionOptions options;         // endpoint radius, metrics options, rates shown
};

struct DeployOutcome {
  mission::MissionResult result;
  std::unique_ptr<mission::MissionMetrics> metrics;  // the replayed metrics, for the pictures
};

// Throws std::invalid_argument when the run has no truth rows or names robots the arena lacks.
DeployOutcome Replay(const DeployRun& run);

// ReportJson of the result plus a "deployment" object: vendors by robot, each behavior's end
// reason, and whatever `extra` holds (e.g. the world's summary).
nlohmann::json DeployReportJson(const DeployRun& run, const DeployOutcome& outcome,
                                const std::map<std::string, std::string>& vendors,
                                const nlohmann::json& extra);

}  // namespace overwatch::report

#pragma once
// The JSON report of a run (issue 3 section 4 keys, plus detail for tuning). Key reference:
// docs/mission.md. Non-finite numbers are written as null.
#include <string>

#include <nlohmann/json.hpp>

#include "overwatch/mission/mission_options.hpp"
#include "overwatch/mission/mission_result.hpp"

namespace overwatch::mission {

nlohmann::json ReportJson(const MissionResult& result, const MissionOptions& options);

// Writes the report pretty-printed; throws std::runtime_error naming the path on failure.
void WriteReport(const std::string& path, const nlohmann::json& report);

}  // namespace overwatch::mission

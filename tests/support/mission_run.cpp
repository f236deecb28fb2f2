#include "mission_run.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>

namespace overwatch::testing {

std::vector<std::string> ShippedArenaFiles() {
  std::vector<std::string> files;
  for (const auto& entry : std::filesystem::directory_iterator(OVERWATCH_ARENAS_DIR)) {
    if (entry.path().extension() == ".yaml") files.push_back(entry.path().string());
  }
  std::sort(files.begin(), files.end());
  return files;
}

std::string ArenaStem(const std::string& path) {
  std::string stem = std::filesystem::path(path).stem().string();
  for (char& c : stem) {
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  }
  return stem;
}

mission::MissionOptions ProductOptions() {
  static const robot::RobotConfig atrv_jr = robot::LoadRobotConfig(OVERWATCH_ROBOT_CONFIG);
  mission::MissionOptions options;
  options.robots = atrv_jr;
  return options;
}

mission::MissionResult RunMission(const sim::Arena& arena, std::uint64_t seed,
                                  const std::function<void(mission::MissionRunner&)>& setup,
                                  const mission::MissionOptions& options) {
  mission::MissionRunner runner(arena, options, seed);
  if (setup) setup(runner);
  return runner.Run();
}

std::string Describe(const mission::MissionResult& r) {
  char line[256];
  std::snprintf(line, sizeof line, "%s seed %llu: %s after %.1f s sim, both_moving %.2f s, "
                "bounds in cover %d/%d, messages sent %llu dropped %llu\n",
                r.arena.c_str(), static_cast<unsigned long long>(r.seed),
                r.success ? "success" : "FAILURE", r.sim_time_s, r.both_moving_s,
                r.bounds_in_cover, r.bounds_total,
                static_cast<unsigned long long>(r.messages.sent),
                static_cast<unsigned long long>(r.messages.dropped));
  std::string out = line;
  for (const auto& f : r.failures) out += "  failure: " + f.detail + "\n";
  for (const auto& robot : r.robots) {
    std::snprintf(line, sizeof line, "  %s: %s at (%.2f, %.2f), %.2f m from the beacon, %d bounds, "
                  "%d collisions\n", robot.name.c_str(),
                  std::string(behavior::to_string(robot.final_state)).c_str(), robot.final_pose.x_m,
                  robot.final_pose.y_m, robot.endpoint_distance_m, robot.bounds, robot.collisions);
    out += line;
  }
  const std::size_t shown = std::min<std::size_t>(r.transitions.size(), 24);
  for (std::size_t i = 0; i < shown; ++i) {
    const auto& t = r.transitions[i];
    std::snprintf(line, sizeof line, "  t=%7.2f %s %s -> %s at (%.2f, %.2f)\n", t.t_s,
                  t.robot.c_str(), std::string(behavior::to_string(t.from)).c_str(),
                  std::string(behavior::to_string(t.to)).c_str(), t.pose.x_m, t.pose.y_m);
    out += line;
  }
  if (shown < r.transitions.size()) out += "  ...\n";
  return out;
}

}  // namespace overwatch::testing

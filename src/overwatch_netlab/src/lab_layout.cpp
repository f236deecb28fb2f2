#include "overwatch/netlab/lab_layout.hpp"

#include <fstream>
#include <sstream>

namespace overwatch::netlab {

LabLayout MakeLayout(int index, const std::vector<std::string>& robots) {
  if (index < 0 || index > kMaxLabIndex) {
    throw LinkSpecError("lab index " + std::to_string(index) + " must be in [0, " +
                        std::to_string(kMaxLabIndex) + "]");
  }
  if (robots.empty() || static_cast<int>(robots.size()) > kMaxRobots) {
    throw LinkSpecError("a lab holds 1 to " + std::to_string(kMaxRobots) + " robots, not " +
                        std::to_string(robots.size()));
  }
  LabLayout l;
  l.index = index;
  l.tag = "owlab" + std::to_string(index);
  const std::string net = "10.231." + std::to_string(index) + ".";
  l.subnet = net + "0/24";
  l.nodes.push_back({kBaseNode, l.tag + "-" + kBaseNode, net + "1"});
  for (std::size_t i = 0; i < robots.size(); ++i) {
    if (robots[i] == kBaseNode) throw LinkSpecError("a robot may not be named 'base'");
    l.nodes.push_back({robots[i], l.tag + "-" + robots[i], net + std::to_string(10 + i)});
  }
  return l;
}

std::string CounterKey(const std::string& robot, Direction d) {
  return robot + " " + std::string(to_string(d));
}

std::map<std::string, LinkCounters> ReadCounters(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw LinkSpecError(path + ": cannot read");
  std::map<std::string, LinkCounters> out;
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    std::istringstream words(line);
    std::string robot, dir, kv;
    if (!(words >> robot)) continue;
    if (!(words >> dir) || (dir != "up" && dir != "down")) {
      throw LinkSpecError(path + ":" + std::to_string(n) + ": expected 'ROBOT up|down key=value...'");
    }
    LinkCounters& c = out[robot + " " + dir];
    while (words >> kv) {
      const auto eq = kv.find('=');
      if (eq == std::string::npos) continue;
      std::int64_t v = -1;
      try {
        v = std::stoll(kv.substr(eq + 1));
      } catch (const std::exception&) {
        throw LinkSpecError(path + ":" + std::to_string(n) + ": '" + kv + "' is not key=integer");
      }
      const std::string key = kv.substr(0, eq);
      if (key == "packets") c.packets = v;
      if (key == "dropped") c.dropped = v;
      if (key == "delayed") c.delayed = v;
      if (key == "max_held") c.max_held = v;
      if (key == "queue_dropped") c.queue_dropped = v;
    }
  }
  return out;
}

namespace {

nlohmann::json Measured(const LinkCounters& c) {
  nlohmann::json j = nlohmann::json::object();
  auto put = [&j](const char* key, std::int64_t v) {
    if (v >= 0) j[key] = v;
  };
  put("packets", c.packets);
  put("dropped", c.dropped);
  put("delayed", c.delayed);
  put("max_held", c.max_held);
  put("queue_dropped", c.queue_dropped);
  if (c.packets > 0 && c.dropped >= 0) j["loss"] = static_cast<double>(c.dropped) / c.packets;
  return j;
}

nlohmann::json DirectionJson(const LinkParams& p, const WallLink& w) {
  return {{"sim", {{"delay_ms", p.delay_ms}, {"jitter_ms", p.jitter_ms}, {"loss", p.loss},
                   {"rate_kbit", p.rate_kbit}, {"order", to_string(p.order)}}},
          {"wall", {{"delay_ms", w.delay_us / 1000.0}, {"jitter_ms", w.jitter_us / 1000.0},
                    {"loss", w.loss}, {"rate_kbit", w.rate_kbit}}},
          {"seed", w.seed}};
}

}  // namespace

nlohmann::json NetworkJson(const LabLayout& layout, const LinkPlan& plan, double rtf,
                           std::uint64_t run_seed,
                           const std::map<std::string, LinkCounters>& counters) {
  nlohmann::json j{{"mode", "netns"}, {"lab", layout.tag}, {"subnet", layout.subnet},
                   {"rtf", rtf}, {"seed", run_seed},
                   {"units", "sim: as asked (sim ms, kbit per sim s); wall: as applied at rtf"},
                   {"paths", "robot->robot: sender up + receiver down; robot<->base: one link"}};
  for (const LabNode& n : layout.nodes) {
    j["nodes"][n.name] = {{"netns", n.netns}, {"address", n.address}};
  }
  for (const std::string& robot : plan.robots()) {
    for (const Direction d : {Direction::kUp, Direction::kDown}) {
      const LinkParams& p = plan.At(robot, d);
      nlohmann::json link = DirectionJson(p, ToWall(p, rtf, LinkSeed(run_seed, robot, d)));
      if (const auto it = counters.find(CounterKey(robot, d)); it != counters.end()) {
        link["measured"] = Measured(it->second);
      }
      j["links"][robot][std::string(to_string(d))] = link;
    }
  }
  return j;
}

}  // namespace overwatch::netlab

// overwatch_netlab_plan: checks a run's link options and prints the lab that deploy/lib_netns.sh
// builds from them (docs/network.md); at the end of the run, writes the report's network block.
//
//   overwatch_netlab_plan --robots r4,r5 [--index N] [--rtf X] [--seed S]
//       [--link-delay-ms D] [--link-jitter-ms J] [--link-loss P] [--link-rate-kbit R]
//       [--link SELECTOR:KEY=VALUE,...]... [--json FILE [--counters FILE]]
//
// Prints, for the shell (space-separated, wall units):
//   lab TAG SUBNET
//   node NAME NETNS ADDRESS                         (base first)
//   link ROBOT up|down DELAY_US JITTER_US LOSS RATE_KBIT ORDER SEED DELAYER(0|1)
// Exit codes: 0, 2 bad options (one line on stderr naming the option and value).
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <string>

#include <CLI/CLI.hpp>

#include "overwatch/netlab/lab_layout.hpp"
#include "overwatch/log/log.hpp"

namespace {

namespace nl = overwatch::netlab;

struct Args {
  std::string robots;
  int index = 0;
  double rtf = 1;
  std::uint64_t seed = 1;
  std::string delay, jitter, loss, rate;
  std::vector<std::string> links;
  std::string json, counters;
};

std::vector<std::string> Robots(const std::string& csv) {
  std::vector<std::string> out;
  std::stringstream in(csv);
  std::string r;
  while (std::getline(in, r, ',')) {
    if (!r.empty()) out.push_back(r);
  }
  return out;
}

nl::LinkOptions Options(const Args& a) {
  nl::LinkOptions o;
  if (!a.delay.empty()) o.all.delay_ms = nl::ParseValue("--link-delay-ms", "delay_ms", a.delay);
  if (!a.jitter.empty()) o.all.jitter_ms = nl::ParseValue("--link-jitter-ms", "jitter_ms", a.jitter);
  if (!a.loss.empty()) o.all.loss = nl::ParseValue("--link-loss", "loss", a.loss);
  if (!a.rate.empty()) o.all.rate_kbit = nl::ParseValue("--link-rate-kbit", "rate_kbit", a.rate);
  if (o.all.jitter_ms > o.all.delay_ms) {
    throw nl::LinkSpecError("--link-jitter-ms " + a.jitter + " exceeds --link-delay-ms " +
                            (a.delay.empty() ? std::string("0") : a.delay) +
                            " (each delay is uniform in [delay - jitter, delay + jitter])");
  }
  o.specs = a.links;
  return o;
}

void Print(const nl::LabLayout& layout, const nl::LinkPlan& plan, const Args& a) {
  std::cout << "lab " << layout.tag << " " << layout.subnet << "\n";
  for (const nl::LabNode& n : layout.nodes) {
    std::cout << "node " << n.name << " " << n.netns << " " << n.address << "\n";
  }
  for (const std::string& robot : plan.robots()) {
    for (const nl::Direction d : {nl::Direction::kUp, nl::Direction::kDown}) {
      const nl::WallLink w = nl::ToWall(plan.At(robot, d), a.rtf, nl::LinkSeed(a.seed, robot, d));
      std::cout << "link " << robot << " " << nl::to_string(d) << " " << w.delay_us << " "
                << w.jitter_us << " " << std::setprecision(12) << w.loss << " " << w.rate_kbit
                << " " << nl::to_string(w.order) << " " << w.seed << " "
                << (w.NeedsDelayer(d) ? 1 : 0) << "\n";
    }
  }
}

int Run(const Args& a) {
  const std::vector<std::string> robots = Robots(a.robots);
  const nl::LinkPlan plan(robots, Options(a));
  const nl::LabLayout layout = nl::MakeLayout(a.index, robots);
  Print(layout, plan, a);
  if (!a.json.empty()) {
    const auto counters = a.counters.empty() ? std::map<std::string, nl::LinkCounters>{}
                                             : nl::ReadCounters(a.counters);
    std::ofstream out(a.json);
    out << nl::NetworkJson(layout, plan, a.rtf, a.seed, counters).dump(2) << "\n";
    if (!out) throw nl::LinkSpecError(a.json + ": cannot write");
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  Args a;
  CLI::App app{"overwatch_netlab_plan: the lab and link plan of one run"};
  app.add_option("--robots", a.robots, "ROBOT,ROBOT,... in run order")->required();
  app.add_option("--index", a.index, "lab index")->check(CLI::Range(0, nl::kMaxLabIndex));
  app.add_option("--rtf", a.rtf, "real-time factor (sim s per wall s)")
      ->check(CLI::Range(1e-3, 1000.0));
  app.add_option("--seed", a.seed, "the run's seed (jitter seeds derive from it)");
  app.add_option("--link-delay-ms", a.delay, "one-way delay of every link, sim ms");
  app.add_option("--link-jitter-ms", a.jitter, "jitter of every link, sim ms");
  app.add_option("--link-loss", a.loss, "loss probability of every link, [0, 1]");
  app.add_option("--link-rate-kbit", a.rate, "bandwidth of every link, kbit per sim s (0: none)");
  app.add_option("--link", a.links, "SELECTOR:KEY=VALUE,... override (repeatable)");
  app.add_option("--json", a.json, "write the report's network block here");
  app.add_option("--counters", a.counters, "measured counters to put in the block");
  std::string log_level;
  overwatch::log::AddLogLevelOption(app, log_level);
  if (const auto code = overwatch::log::ParseAndInit(app, argc, argv, "overwatch_netlab_plan", log_level)) {
    return *code;
  }
  try {
    return Run(a);
  } catch (const nl::LinkSpecError& e) {
    std::cerr << "overwatch_netlab_plan: " << e.what() << std::endl;
    return 2;
  }
}

// Cost of the simulator's sensors on the lab arena, next to a memcpy of one frame.
//   render_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
// BM_Render*/W/H: one camera frame at W x H (RenderCameraInto reuses the buffer, RenderCamera
// asks for a fresh one as the mission runner does), with x_memcpy = CPU time per frame / CPU
// time of a memcpy of the frame measured in the same run; BM_MemcpyFrame/W/H: memcpy of the same bytes;
// BM_SimSecondLab: one simulated second of every sensor at the runner's rates.
// --log-level=L (else OVERWATCH_LOG_LEVEL, else info): overwatch_log's level, node render_bench.
#include <cstring>
#include <ctime>
#include <fstream>
#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>
#include <opencv2/core.hpp>

#include "overwatch/log/log.hpp"
#include "overwatch/sim/world.hpp"

namespace {

using overwatch::sim::LoadArena;
using overwatch::sim::SimOptions;
using overwatch::sim::World;

// Peak resident set size of this process in MB (VmHWM), 0 if unavailable.
double PeakRssMb() {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line)) {
    if (line.rfind("VmHWM:", 0) == 0) return std::stod(line.substr(6)) / 1024.0;
  }
  return 0.0;
}

World MakeLab(int width, int height) {
  overwatch::robot::RobotConfig robot = overwatch::robot::LoadRobotConfig(OVERWATCH_ROBOT_CONFIG);
  robot.camera.width_px = width;
  robot.camera.height_px = height;
  World world(LoadArena(std::string(OVERWATCH_ARENAS_DIR) + "/lab.yaml"), SimOptions{}, robot, 1);
  world.SetCommand("r4", {0.3, 0.05});
  world.SetPan("r4", 0, -0.2);
  world.Step(2.0);
  return world;
}

double ThreadCpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// CPU time of one memcpy of a W x H RGB frame, measured in this process.
double FrameMemcpySeconds(std::size_t bytes) {
  std::vector<unsigned char> src(bytes, 7), dst(bytes);
  constexpr int kCopies = 2000;
  const double start = ThreadCpuSeconds();
  for (int i = 0; i < kCopies; ++i) {
    std::memcpy(dst.data(), src.data(), bytes);
    benchmark::DoNotOptimize(dst.data());
    benchmark::ClobberMemory();
  }
  return (ThreadCpuSeconds() - start) / kCopies;
}

// Runs `render` once per iteration; counters memcpy_us (a frame's memcpy, measured just before)
// and x_memcpy (render CPU time / memcpy CPU time), both on the thread CPU clock.
template <typename Render>
void RunAgainstMemcpy(benchmark::State& state, Render&& render) {
  const auto bytes = static_cast<std::size_t>(state.range(0) * state.range(1) * 3);
  const double memcpy_s = FrameMemcpySeconds(bytes);
  const double start = ThreadCpuSeconds();
  for (auto _ : state) render();
  const double per_frame_s = (ThreadCpuSeconds() - start) / static_cast<double>(state.iterations());
  state.counters["memcpy_us"] = 1e6 * memcpy_s;
  state.counters["x_memcpy"] = per_frame_s / memcpy_s;
  state.SetBytesProcessed(state.iterations() * static_cast<std::int64_t>(bytes));
}

void BM_RenderCameraInto(benchmark::State& state) {
  World world = MakeLab(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
  overwatch::robot::CameraFrame frame;
  RunAgainstMemcpy(state, [&] {
    world.RenderCameraInto("r4", 0, frame);
    benchmark::DoNotOptimize(frame.rgb.data);
  });
}

void BM_RenderCamera(benchmark::State& state) {
  World world = MakeLab(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
  RunAgainstMemcpy(state, [&] {
    overwatch::robot::CameraFrame frame = world.RenderCamera("r4", 0);
    benchmark::DoNotOptimize(frame.rgb.data);
  });
}

void BM_MemcpyFrame(benchmark::State& state) {
  const std::size_t bytes = static_cast<std::size_t>(state.range(0) * state.range(1) * 3);
  std::vector<unsigned char> src(bytes, 7);
  std::vector<unsigned char> dst(bytes);
  for (auto _ : state) {
    std::memcpy(dst.data(), src.data(), bytes);
    benchmark::DoNotOptimize(dst.data());
    benchmark::ClobberMemory();
  }
  state.SetBytesProcessed(state.iterations() * static_cast<std::int64_t>(bytes));
}

void BM_Sonar(benchmark::State& state) {
  World world = MakeLab(320, 240);
  for (auto _ : state) benchmark::DoNotOptimize(world.Sonar("r4"));
}

void BM_Ladar(benchmark::State& state) {
  World world = MakeLab(320, 240);
  for (auto _ : state) benchmark::DoNotOptimize(world.Ladar("r4"));
}

// One 20 ms physics step of both robots and the intruder (2 sub-steps).
void BM_Step20ms(benchmark::State& state) {
  World world = MakeLab(320, 240);
  for (auto _ : state) {
    world.SetCommand("r4", {0.3, 0.05});
    world.Step(0.02);
  }
}

// One simulated second of lab at the mission runner's default rates: physics 50 Hz, sonar and
// both cameras of both robots at 10 Hz, compass/odometry 20 Hz, LADAR 10 Hz (no behavior).
// Counter sim_x_realtime: simulated seconds per wall-clock second for the simulator alone.
void BM_SimSecondLab(benchmark::State& state) {
  World world = MakeLab(320, 240);
  overwatch::robot::CameraFrame frames[2][2];
  int tick = 0;
  for (auto _ : state) {
    for (int k = 0; k < 50; ++k, ++tick) {
      world.Step(0.02);
      for (int r = 0; r < 2; ++r) {
        const std::string name = r == 0 ? "r4" : "r5";
        if (tick % 5 == 0) {
          benchmark::DoNotOptimize(world.Sonar(name));
          benchmark::DoNotOptimize(world.Ladar(name));
          for (int c = 0; c < 2; ++c) frames[r][c] = world.RenderCamera(name, c);
        }
        if (tick % 5 == 0 || tick % 5 == 2) {  // ~20 Hz, alternating 40/60 ms
          benchmark::DoNotOptimize(world.Compass(name));
          benchmark::DoNotOptimize(world.Odometry(name));
        }
      }
    }
  }
  state.counters["sim_x_realtime"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["peak_rss_mb"] = PeakRssMb();
}

void Sizes(benchmark::internal::Benchmark* b) { b->Args({320, 240})->Args({640, 480}); }

BENCHMARK(BM_RenderCameraInto)->Apply(Sizes);
BENCHMARK(BM_RenderCamera)->Apply(Sizes);
BENCHMARK(BM_MemcpyFrame)->Apply(Sizes);
BENCHMARK(BM_Sonar);
BENCHMARK(BM_Ladar);
BENCHMARK(BM_Step20ms);
BENCHMARK(BM_SimSecondLab)->Unit(benchmark::kMillisecond);

}  // namespace

int main(int argc, char** argv) {
  try {
    overwatch::log::Init("render_bench", overwatch::log::TakeLogLevelFlag(argc, argv));
  } catch (const std::invalid_argument& e) {
    std::cerr << "render_bench: " << e.what() << '\n';
    return 2;
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 2;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}

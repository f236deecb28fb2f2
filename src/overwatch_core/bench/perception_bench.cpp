// Per-frame perception (FindWayPoint + FindNearestWall + LookForMovement) against a memcpy of
// the same frame, at 320x240 and 640x480, on one core.
//
//   <build>/overwatch_core/perception_bench [--simd=all] [--log-level=L] --benchmark_repetitions=5
//       --benchmark_report_aggregates_only=true     (one command line)
//
// Counters: memcpy_us is the CPU time of copying one frame, measured in the same process right
// before the perception loop; x_memcpy is perception CPU time / memcpy CPU time. Both use the
// thread CPU clock, so time the OS gives to other processes does not count.
#include <cstdio>
#include <cstring>
#include <string>
#include <ctime>
#include <iostream>
#include <optional>
#include <stdexcept>
#include <vector>

#include <benchmark/benchmark.h>
#include <spdlog/spdlog.h>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "overwatch/core/vision/movement.hpp"
#include "overwatch/log/log.hpp"
#include "overwatch/core/vision/perception.hpp"
#include "overwatch/core/vision/wall.hpp"
#include "overwatch/core/vision/waypoint.hpp"
// Internal: the kernel level, to compare levels in one run (the benchmark is part of the
// package, so it may reach into its sources).
#include "../src/vision/row_kernels.hpp"

namespace {

using overwatch::vision::FrameAnalysis;
using overwatch::vision::FrameAnalyzer;

double ThreadCpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// An arena view like the simulator's: grey wall over floor, a 4x4 red/blue panel, a yellow cover
// wall, a green intruder at intruder_x (fraction of the width), sensor noise of 3 levels.
cv::Mat ArenaFrame(cv::Size size, double intruder_x, std::uint64_t seed) {
  const auto px = [&](double fx, double fy) {
    return cv::Point(static_cast<int>(fx * size.width), static_cast<int>(fy * size.height));
  };
  cv::Mat rgb(size, CV_8UC3, cv::Scalar(140, 140, 140));
  cv::rectangle(rgb, cv::Rect(px(0, 0.5), px(1, 1)), cv::Scalar(110, 102, 93), cv::FILLED);
  const cv::Rect panel(px(0.40, 0.22), px(0.55, 0.42));
  for (int j = 0; j < 4; ++j) {
    for (int i = 0; i < 4; ++i) {
      const cv::Rect square(panel.x + i * panel.width / 4, panel.y + j * panel.height / 4,
                            panel.width / 4, panel.height / 4);
      const cv::Scalar colour = (i + j) % 2 == 0 ? cv::Scalar(200, 33, 33) : cv::Scalar(33, 51, 195);
      cv::rectangle(rgb, square, colour, cv::FILLED);
    }
  }
  cv::rectangle(rgb, cv::Rect(px(0.65, 0.25), px(0.9, 0.7)), cv::Scalar(220, 190, 37), cv::FILLED);
  cv::rectangle(rgb, cv::Rect(px(intruder_x, 0.35), px(intruder_x + 0.08, 0.65)),
                cv::Scalar(40, 170, 60), cv::FILLED);
  cv::Mat noise(size, CV_16SC3), wide;
  cv::RNG rng(seed);
  rng.fill(noise, cv::RNG::NORMAL, 0.0, 3.0);
  rgb.convertTo(wide, CV_16SC3);
  wide += noise;
  wide.convertTo(rgb, CV_8UC3);
  return rgb;
}

// The worst case for the classifier: every pixel random, so most are saturated colours.
cv::Mat UniformNoiseFrame(cv::Size size, std::uint64_t seed) {
  cv::Mat rgb(size, CV_8UC3);
  cv::RNG rng(seed);
  rng.fill(rgb, cv::RNG::UNIFORM, 0, 256);
  return rgb;
}

double MemcpySeconds(const cv::Mat& frame) {
  std::vector<unsigned char> a(frame.total() * frame.elemSize()), b(a.size());
  std::memcpy(a.data(), frame.data, a.size());
  constexpr int kCopies = 2000;
  const double start = ThreadCpuSeconds();
  for (int i = 0; i < kCopies; ++i) {
    std::memcpy(b.data(), a.data(), a.size());
    benchmark::DoNotOptimize(b.data());
    benchmark::ClobberMemory();
  }
  return (ThreadCpuSeconds() - start) / kCopies;
}

cv::Size SizeOf(const benchmark::State& state) {
  return {static_cast<int>(state.range(0)), static_cast<int>(state.range(1))};
}

// Runs `frame_work` once per iteration and reports the memcpy counters.
template <typename Work>
void RunAgainstMemcpy(benchmark::State& state, const cv::Mat& frame, Work&& frame_work) {
  cv::setNumThreads(1);
  state.SetLabel(std::string(overwatch::vision::SimdImplementation()));
  const double memcpy_s = MemcpySeconds(frame);
  const double start = ThreadCpuSeconds();
  for (auto _ : state) frame_work();
  const double per_frame_s = (ThreadCpuSeconds() - start) / static_cast<double>(state.iterations());
  state.counters["memcpy_us"] = 1e6 * memcpy_s;
  state.counters["x_memcpy"] = per_frame_s / memcpy_s;
}

void BM_Memcpy(benchmark::State& state) {
  const cv::Mat frame = ArenaFrame(SizeOf(state), 0.2, 1);
  std::vector<unsigned char> a(frame.total() * frame.elemSize()), b(a.size());
  std::memcpy(a.data(), frame.data, a.size());
  for (auto _ : state) {
    std::memcpy(b.data(), a.data(), a.size());
    benchmark::DoNotOptimize(b.data());
    benchmark::ClobberMemory();
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * a.size()));
}

// The path a behavior takes: one FrameAnalyzer per camera, FindNearestWall on its wall cells.
void BM_Perception(benchmark::State& state) {
  const cv::Mat previous = ArenaFrame(SizeOf(state), 0.20, 1);
  const cv::Mat current = ArenaFrame(SizeOf(state), 0.22, 2);
  FrameAnalyzer analyzer;
  RunAgainstMemcpy(state, current, [&] {
    const FrameAnalysis a = analyzer.Analyze(current, previous);
    const overwatch::vision::WallSearch search{static_cast<int>(a.waypoint.centroid.x), -1,
                                               a.waypoint.centroid.x};
    benchmark::DoNotOptimize(overwatch::vision::FindNearestWall(a.wall_cells, search));
    benchmark::DoNotOptimize(a.movement);
  });
}

// The three public functions called one by one (each classifies the frame itself).
void BM_PerceptionSeparateCalls(benchmark::State& state) {
  const cv::Mat previous = ArenaFrame(SizeOf(state), 0.20, 1);
  const cv::Mat current = ArenaFrame(SizeOf(state), 0.22, 2);
  RunAgainstMemcpy(state, current, [&] {
    const auto w = overwatch::vision::FindWayPoint(current);
    benchmark::DoNotOptimize(
        overwatch::vision::FindNearestWall(current, {static_cast<int>(w.centroid.x), -1, w.centroid.x}));
    benchmark::DoNotOptimize(overwatch::vision::LookForMovement(previous, current));
  });
}

void BM_PerceptionUniformNoise(benchmark::State& state) {
  const cv::Mat previous = UniformNoiseFrame(SizeOf(state), 1);
  const cv::Mat current = UniformNoiseFrame(SizeOf(state), 2);
  FrameAnalyzer analyzer;
  RunAgainstMemcpy(state, current, [&] {
    benchmark::DoNotOptimize(analyzer.Analyze(current, previous));
  });
}

void Sizes(benchmark::internal::Benchmark* b) {
  b->Args({320, 240})->Args({640, 480})->ArgNames({"w", "h"})->Unit(benchmark::kMicrosecond);
}

using overwatch::vision::detail::SimdLevel;

// The perception benchmarks at one kernel level (capped for the whole process while they run).
template <void (*kBench)(benchmark::State&)>
void AtLevel(benchmark::State& state, SimdLevel level) {
  overwatch::vision::detail::LimitSimdLevel(level);
  kBench(state);
}

}  // namespace

// --simd=LEVEL (scalar, baseline, avx2, avx512 or all; default: the CPU's best) chooses the
// kernels; "all" runs every level this CPU has, so that they compare in one run.
int main(int argc, char** argv) {
  const SimdLevel best = overwatch::vision::detail::BestSimdLevel();
  std::vector<SimdLevel> levels{best};
  try {
    overwatch::log::Init("perception_bench", overwatch::log::TakeLogLevelFlag(argc, argv));
  } catch (const std::invalid_argument& e) {
    std::cerr << "perception_bench: " << e.what() << '\n';
    return 2;
  }
  std::vector<char*> rest;
  std::optional<std::string> simd;  // --simd=: which SIMD levels to run
  for (int i = 0; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg.rfind("--simd=", 0) == 0) {
      simd = arg.substr(7);
    } else {
      rest.push_back(argv[i]);
    }
  }
  if (simd) {
    const std::string& want = *simd;
    levels.clear();
    for (int l = static_cast<int>(best); l >= 0; --l) {
      const auto level = static_cast<SimdLevel>(l);
      if (want == "all" || want == overwatch::vision::detail::to_string(level)) levels.push_back(level);
    }
    if (levels.empty()) {
      spdlog::error("--simd: '{}' is not all or a level <= {}", want,
                    overwatch::vision::detail::to_string(best));
      return 2;
    }
  }
  benchmark::RegisterBenchmark("BM_Memcpy", BM_Memcpy)->Apply(Sizes);
  for (const SimdLevel level : levels) {
    const std::string suffix = "/" + std::string(overwatch::vision::detail::to_string(level));
    benchmark::RegisterBenchmark(("BM_Perception" + suffix).c_str(), AtLevel<BM_Perception>, level)
        ->Apply(Sizes)->MeasureProcessCPUTime();
    benchmark::RegisterBenchmark(("BM_PerceptionSeparateCalls" + suffix).c_str(),
                                 AtLevel<BM_PerceptionSeparateCalls>, level)
        ->Apply(Sizes)->MeasureProcessCPUTime();
    benchmark::RegisterBenchmark(("BM_PerceptionUniformNoise" + suffix).c_str(),
                                 AtLevel<BM_PerceptionUniformNoise>, level)
        ->Apply(Sizes)->MeasureProcessCPUTime();
  }
  int rest_argc = static_cast<int>(rest.size());
  benchmark::Initialize(&rest_argc, rest.data());
  if (benchmark::ReportUnrecognizedArguments(rest_argc, rest.data())) return 2;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}

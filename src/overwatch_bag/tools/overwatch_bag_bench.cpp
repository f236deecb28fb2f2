// overwatch_bag_bench: write and read speed of overwatch_bag, as ratios to memcpy of the same
// bytes measured in the same run, and the writer's peak memory (bounded by one chunk). Not a
// test. Usage: overwatch_bag_bench [--dir DIR] [--mib N]   (defaults: the temp dir, 256 MiB)
#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "overwatch/bag/mcap_reader.hpp"
#include "overwatch/log/log.hpp"
#include "overwatch/bag/ros2_bag.hpp"

namespace {

using namespace overwatch::bag;
using Clock = std::chrono::steady_clock;

double Seconds(Clock::time_point since) {
  return std::chrono::duration<double>(Clock::now() - since).count();
}

long PeakRssKiB() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss;
}

// A 640x480 rgb8 frame as CDR: smooth gradients and seeded sensor noise (compresses as camera
// frames do, not as random bytes or zeros).
Bytes Frame(std::mt19937& rng, int index) {
  Bytes f(4 + 640 * 480 * 3);
  f[1] = 1;
  std::uniform_int_distribution<int> noise(-3, 3);
  for (int y = 0; y < 480; ++y) {
    for (int x = 0; x < 640; ++x) {
      std::uint8_t* p = &f[4 + (y * 640 + x) * 3];
      p[0] = static_cast<std::uint8_t>((x + index) / 3 + noise(rng));
      p[1] = static_cast<std::uint8_t>(y / 2 + noise(rng));
      p[2] = static_cast<std::uint8_t>(128 + noise(rng));
    }
  }
  return f;
}

struct Row {
  std::string name;
  double write_mib_s;
  double read_mib_s;
  double size_ratio;
};

Row Run(const std::filesystem::path& file, Compression c, const std::vector<Bytes>& frames,
        std::size_t count) {
  McapWriterOptions options;
  options.compression = c;
  const auto t0 = Clock::now();
  std::uint64_t bytes = 0;
  {
    Ros2BagWriter writer(file, options);
    const ChannelId ch = writer.AddTopic("/r4/camera/left/image_raw", "sensor_msgs/msg/Image", "", {});
    for (std::size_t i = 0; i < count; ++i) {
      const Bytes& f = frames[i % frames.size()];
      writer.Write(ch, 1'000'000'000ull + i * 33'000'000ull, 0, f.data(), f.size());
      bytes += f.size();
    }
    writer.Close();
  }
  const double write_s = Seconds(t0);
  const auto t1 = Clock::now();
  std::uint64_t read = 0;
  const McapReader reader = McapReader::Open(file);
  auto cursor = reader.Messages();
  while (auto m = cursor.Next()) read += m->message.data.size();
  const double read_s = Seconds(t1);
  const double mib = static_cast<double>(bytes) / (1 << 20);
  if (read != bytes) std::fprintf(stderr, "read %llu of %llu bytes\n", (unsigned long long)read, (unsigned long long)bytes);
  const double size_ratio = static_cast<double>(std::filesystem::file_size(file)) / static_cast<double>(bytes);
  std::filesystem::remove(file);
  return Row{std::string(to_string(c)), mib / write_s, mib / read_s, size_ratio};
}

}  // namespace

int main(int argc, char** argv) {
  std::filesystem::path dir = std::filesystem::temp_directory_path();
  double total_mib = 256;
  std::string log_level;
  CLI::App app("overwatch_bag_bench: MCAP write and read speed against memcpy");
  app.add_option("--dir", dir, "where the bench's file is written")->check(CLI::ExistingDirectory);
  app.add_option("--mib", total_mib, "MiB of frames per run")->check(CLI::Range(1.0, 65536.0));
  overwatch::log::AddLogLevelOption(app, log_level);
  if (const auto code = overwatch::log::ParseAndInit(app, argc, argv, "overwatch_bag_bench", log_level)) {
    return *code;
  }
  std::mt19937 rng(589);
  std::vector<Bytes> frames;
  for (int i = 0; i < 8; ++i) frames.push_back(Frame(rng, i));
  const auto count = static_cast<std::size_t>(total_mib * (1 << 20) / static_cast<double>(frames[0].size()));

  // memcpy of the same bytes into a chunk-sized buffer: the floor any writer pays.
  Bytes sink(1 << 20);
  const auto t0 = Clock::now();
  std::uint64_t copied = 0;
  for (std::size_t i = 0; i < count; ++i) {
    const Bytes& f = frames[i % frames.size()];
    for (std::size_t at = 0; at < f.size(); at += sink.size()) {
      const std::size_t n = std::min(sink.size(), f.size() - at);
      std::memcpy(sink.data(), f.data() + at, n);
      copied += n + sink[n / 2];
    }
  }
  const double memcpy_mib_s = static_cast<double>(copied) / (1 << 20) / Seconds(t0);
  const long rss_before = PeakRssKiB();

  std::printf("%zu frames of 640x480 rgb8 (%.0f MiB), chunk 1 MiB, file in %s\n", count, total_mib, dir.c_str());
  // One 30 Hz 640x480 rgb8 camera: what a recorder must keep up with per camera.
  const double camera_mib_s = 30.0 * static_cast<double>(frames[0].size()) / (1 << 20);
  std::printf("| compression | write MiB/s | write / memcpy | write / one 30 Hz camera | read MiB/s | file / data |\n"
              "|---|---|---|---|---|---|\n");
  for (Compression c : {Compression::kNone, Compression::kLz4, Compression::kZstd}) {
    const Row r = Run(dir / "overwatch_bag_bench.mcap", c, frames, count);
    std::printf("| %s | %.0f | %.3f | %.1f | %.0f | %.3f |\n", r.name.c_str(), r.write_mib_s,
                r.write_mib_s / memcpy_mib_s, r.write_mib_s / camera_mib_s, r.read_mib_s, r.size_ratio);
  }
  std::printf("memcpy: %.0f MiB/s; peak RSS %ld KiB before the runs, %ld KiB after (%.0f MiB written per run)\n",
              memcpy_mib_s, rss_before, PeakRssKiB(), total_mib);
  return 0;
}

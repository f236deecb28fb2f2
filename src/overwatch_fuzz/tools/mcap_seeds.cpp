// Writes the MCAP seed files of the mcap_reader corpus (docs/fuzzing.md) into DIR: small bags
// from McapWriter with each compression (chunked, with metadata, an empty topic, messages whose
// log times go back), one closed, one cut inside its last chunk (a killed recorder) and one
// with the summary fields zeroed. Usage: mcap_seeds DIR
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <string>
#include <vector>

#include "overwatch/bag/mcap_writer.hpp"

namespace {

using namespace overwatch::bag;
namespace fs = std::filesystem;

Bytes Slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return Bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

void Spit(const fs::path& p, const Bytes& b) {
  std::ofstream out(p, std::ios::binary);
  out.write(reinterpret_cast<const char*>(b.data()), static_cast<std::streamsize>(b.size()));
}

void WriteBag(const fs::path& file, Compression c) {
  McapWriterOptions o;
  o.profile = "ros2";
  o.compression = c;
  o.chunk_size = 1024;
  McapWriter w(file, o);
  const SchemaId twist = w.AddSchema("geometry_msgs/msg/Twist", "ros2msg", Bytes{'f', '6', '4'});
  const ChannelId a = w.AddChannel("/r4/cmd_vel", "cdr", twist, {{"offered_qos_profiles", "[]"}});
  const ChannelId b = w.AddChannel("/r5/cmd_vel", "cdr", twist, {});
  w.AddChannel("/empty", "cdr", 0, {});
  w.AddMetadata({"rosbag2", {{"ROS_DISTRO", "humble"}}});
  for (std::uint32_t i = 0; i < 40; ++i) {
    const Bytes data(20 + i * 7 % 90, static_cast<std::uint8_t>(i));
    const Timestamp t = 1000 + i * 10 - (i % 5 == 4 ? 35 : 0);
    w.Write(i % 3 ? a : b, i, t, t + 1, data.data(), data.size());
    if (i == 25) w.FlushChunk();
  }
  w.Close();
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: mcap_seeds DIR\n";
    return 2;
  }
  const fs::path dir = argv[1];
  fs::create_directories(dir);
  for (const Compression c : {Compression::kNone, Compression::kZstd, Compression::kLz4}) {
    const std::string name = std::string(to_string(c));
    WriteBag(dir / (name + ".mcap"), c);
    const Bytes whole = Slurp(dir / (name + ".mcap"));
    Spit(dir / (name + "_cut.mcap"), Bytes(whole.begin(), whole.begin() + whole.size() * 2 / 3));
    Bytes unindexed = whole;
    std::fill(unindexed.end() - 28, unindexed.end() - 8, 0);
    Spit(dir / (name + "_no_summary.mcap"), unindexed);
  }
  return 0;
}

#include "overwatch/netlab/link_params.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace overwatch::netlab {

std::string_view to_string(Direction d) {
  switch (d) {
    case Direction::kUp: return "up";
    case Direction::kDown: return "down";
  }
  return "?";
}

std::string_view to_string(Order o) {
  switch (o) {
    case Order::kKeep: return "keep";
    case Order::kReorder: return "reorder";
  }
  return "?";
}

namespace {

std::string Num(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

void Range(const std::string& where, const std::string& key, double v, double lo, double hi) {
  if (!(v >= lo && v <= hi)) {
    throw LinkSpecError(where + ": " + key + " " + Num(v) + " must be in [" + Num(lo) + ", " +
                        Num(hi) + "]");
  }
}

std::uint64_t SplitMix(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

}  // namespace

void ValidateValue(const std::string& key, double v, const std::string& where) {
  if (key == "delay_ms" || key == "jitter_ms") Range(where, key, v, 0, kMaxDelayMs);
  if (key == "loss") Range(where, key, v, 0, 1);
  if (key == "rate_kbit" && v != 0 && !(v >= 1 && v <= kMaxRateKbit)) {
    throw LinkSpecError(where + ": rate_kbit " + Num(v) + " must be 0 (unlimited) or in [1, " +
                        Num(kMaxRateKbit) + "]");
  }
}

void Validate(const LinkParams& p, const std::string& where) {
  ValidateValue("delay_ms", p.delay_ms, where);
  ValidateValue("jitter_ms", p.jitter_ms, where);
  ValidateValue("loss", p.loss, where);
  ValidateValue("rate_kbit", p.rate_kbit, where);
  if (p.jitter_ms > p.delay_ms) {
    throw LinkSpecError(where + ": jitter_ms " + Num(p.jitter_ms) + " exceeds delay_ms " +
                        Num(p.delay_ms) + " (each delay is uniform in [delay - jitter, delay + jitter])");
  }
}

WallLink ToWall(const LinkParams& p, double rtf, std::uint64_t seed) {
  WallLink w;
  w.delay_us = std::llround(p.delay_ms * 1000.0 / rtf);
  w.jitter_us = std::min(w.delay_us, static_cast<std::int64_t>(std::llround(p.jitter_ms * 1000.0 / rtf)));
  w.loss = p.loss;
  w.rate_kbit = p.rate_kbit == 0 ? 0 : std::max<std::int64_t>(1, std::llround(p.rate_kbit * rtf));
  w.order = p.order;
  w.seed = seed;
  return w;
}

std::uint64_t LinkSeed(std::uint64_t run_seed, const std::string& robot, Direction d) {
  std::uint64_t h = 0xcbf29ce484222325ULL;  // FNV-1a of "robot/direction"
  for (const char c : robot + "/" + std::string(to_string(d))) {
    h = (h ^ static_cast<unsigned char>(c)) * 0x100000001b3ULL;
  }
  return SplitMix(SplitMix(run_seed) ^ h);
}

}  // namespace overwatch::netlab

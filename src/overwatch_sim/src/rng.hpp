#pragma once
// Seeded randomness for the simulator: one independent std::mt19937_64 stream per sensor and
// robot, derived from the run's seed, so that the order in which sensors are sampled never
// changes what another sensor reads.
#include <cstdint>
#include <random>

namespace overwatch::sim {

// SplitMix64 of (seed, stream): well-mixed distinct seeds for distinct streams.
inline std::uint64_t StreamSeed(std::uint64_t seed, std::uint64_t stream) {
  std::uint64_t z = seed + 0x9E3779B97F4A7C15ull * (stream + 1);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

// Zero-mean Gaussian sample; exactly 0 when sigma <= 0 (std::normal_distribution needs sigma > 0).
inline double Gauss(std::mt19937_64& rng, double sigma) {
  if (!(sigma > 0)) return 0.0;
  return std::normal_distribution<double>(0.0, sigma)(rng);
}

inline double Uniform(std::mt19937_64& rng, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}

}  // namespace overwatch::sim

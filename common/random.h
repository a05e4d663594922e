#pragma once

// Seeded random streams for every noise source of the simulation.
//
// Determinism rule (docs/architecture.md; [cpp11: 26.5.8.1 para. 3]): std::mt19937_64
// is fully specified by the standard, std::normal_distribution is not. So the
// engine is mt19937_64 and the samplers are our own. Each noise source gets its own
// stream, derived from the master seed and a stable name, so that adding a sensor
// does not perturb the numbers any other sensor draws.

#include <cmath>
#include <cstdint>
#include <random>
#include <string_view>

namespace wb {

// SplitMix64 finaliser: spreads nearby seeds over the whole 64-bit space.
inline uint64_t SplitMix64(uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

// FNV-1a over the stream name: stable across compilers, unlike std::hash.
inline uint64_t Fnv1a64(std::string_view text) {
  uint64_t h = 0xcbf29ce484222325ULL;
  for (unsigned char c : text) {
    h ^= c;
    h *= 0x100000001b3ULL;
  }
  return h;
}

class RandomStream {
 public:
  // `stream_name` names the noise source ("odometry/encoder/FR", "hall/17", ...);
  // `index` distinguishes units of one kind without building strings in loops.
  RandomStream(uint64_t master_seed, std::string_view stream_name, uint64_t index = 0)
      : engine_(SplitMix64(SplitMix64(master_seed) ^ Fnv1a64(stream_name) ^
                           SplitMix64(index + 0x51ed270b27ULL))) {}

  uint64_t NextU64() { return engine_(); }

  // Uniform in [0, 1) with 53 random bits.
  double Uniform01() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }

  double Uniform(double lo, double hi) { return lo + (hi - lo) * Uniform01(); }

  // Standard normal by Marsaglia's polar method; the second value is cached.
  double Gaussian() {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    double u, v, s;
    do {
      u = 2.0 * Uniform01() - 1.0;
      v = 2.0 * Uniform01() - 1.0;
      s = u * u + v * v;
    } while (s >= 1.0 || s == 0.0);
    const double factor = std::sqrt(-2.0 * std::log(s) / s);
    spare_ = v * factor;
    has_spare_ = true;
    return u * factor;
  }

  double Gaussian(double mean, double stddev) { return mean + stddev * Gaussian(); }

 private:
  std::mt19937_64 engine_;
  bool has_spare_ = false;
  double spare_ = 0.0;
};

}  // namespace wb

#pragma once
/// @file
/// The one random number generator type of rbso. Every stochastic part takes an Rng (or a seed)
/// from the mission; there is no global generator.

#include <cstdint>
#include <random>

namespace rbso {

/// A seeded 64-bit Mersenne Twister with its own distribution code: the standard library's
/// distributions differ between implementations, and results must not depend on the platform.
class Rng {
 public:
  explicit Rng(std::uint64_t seed) : engine_(seed) {}

  /// Uniform in [0, 1), 53 random bits.
  double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  /// Uniform in [lo, hi).
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  /// Uniform integer in [0, n), n > 0, without modulo bias.
  std::uint64_t index(std::uint64_t n);
  /// Standard normal (Marsaglia polar method).
  double normal();
  /// A seed for a child generator, so that sub-components get independent streams.
  std::uint64_t split() { return engine_(); }

 private:
  std::mt19937_64 engine_;
  bool hasSpare_ = false;
  double spare_ = 0.0;
};

/// Mixes several integers into one well-spread seed (splitmix64 finaliser); used to derive per-run
/// seeds from a run's identity so results do not depend on run order or thread count.
std::uint64_t mixSeed(std::uint64_t a, std::uint64_t b);

}  // namespace rbso

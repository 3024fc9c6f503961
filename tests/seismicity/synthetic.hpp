#pragma once
// Deterministic synthetic samples for the seismicity tests (the raw mt19937_64 stream is fixed
// by the standard; the distributions of <random> are not, so the transforms are done here).
#include <cmath>
#include <cstdint>
#include <random>

namespace crackle::test {

class Sampler {
 public:
  explicit Sampler(std::uint64_t seed) : rng_(seed) {}
  double uniform() { return (static_cast<double>(rng_() >> 11) + 0.5) * 0x1p-53; }  // (0, 1)
  double normal() {                                                                 // Box-Muller
    const double u = uniform(), v = uniform();
    return std::sqrt(-2.0 * std::log(u)) * std::cos(6.283185307179586 * v);
  }
  double exponential(double rate) { return -std::log(uniform()) / rate; }

 private:
  std::mt19937_64 rng_;
};

}  // namespace crackle::test

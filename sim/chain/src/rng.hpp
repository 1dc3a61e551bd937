// A small, fast generator (xoshiro256**, Blackman & Vigna) for the trigger-chain Monte Carlo:
// the simulation draws a few hundred thousand numbers per simulated second, so the cost of
// std::mt19937_64 plus std::exponential_distribution would dominate the run.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>

namespace topo::chain {

// ln(x) for positive normal doubles, several times faster than std::log: the exponent from
// the bit pattern, the mantissa m in [1, 2) split at its top 8 bits into a table point c and
// a remainder d = (m - c) / c with |d| < 2^-9, ln(m) = ln(c) + ln(1 + d) by five terms of the
// series (truncation error below d^6 / 6 ~ 1e-17). test_chain checks it against std::log.
class FastLog {
 public:
  FastLog() {
    for (int i = 0; i < size; ++i) {
      const double c = centre(i);
      log_c_[static_cast<std::size_t>(i)] = std::log(c);
      inv_c_[static_cast<std::size_t>(i)] = 1 / c;
    }
  }
  double operator()(double x) const {
    std::uint64_t b;
    std::memcpy(&b, &x, sizeof b);
    const int exponent = static_cast<int>(b >> 52) - 1023;
    const std::size_t i = (b >> (52 - bits)) & (size - 1);
    const std::uint64_t mb = (b & 0x000FFFFFFFFFFFFFULL) | 0x3FF0000000000000ULL;
    double m;
    std::memcpy(&m, &mb, sizeof m);
    const double d = (m - centre(static_cast<int>(i))) * inv_c_[i];
    const double series = d * (1 - d * (0.5 - d * (1.0 / 3 - d * (0.25 - d * 0.2))));
    return exponent * 0.69314718055994530942 + log_c_[i] + series;
  }

 private:
  static constexpr int bits = 8;
  static constexpr int size = 1 << bits;
  static double centre(int i) { return 1 + (i + 0.5) / size; }
  std::array<double, size> log_c_{};
  std::array<double, size> inv_c_{};
};

class Rng {
 public:
  // Independent streams for one seed: each random process gets its own, so that changing one
  // (e.g. the gamma rate) leaves the others' draws unchanged.
  Rng(std::uint64_t seed, std::uint64_t stream) {
    std::uint64_t x = seed ^ (0x9E3779B97F4A7C15ULL * (stream + 1));
    for (std::uint64_t& w : s_) w = splitmix(x);
  }

  std::uint64_t next() {
    const std::uint64_t result = rotl(s_[1] * 5, 7) * 9;
    const std::uint64_t t = s_[1] << 17;
    s_[2] ^= s_[0];
    s_[3] ^= s_[1];
    s_[1] ^= s_[2];
    s_[0] ^= s_[3];
    s_[2] ^= t;
    s_[3] = rotl(s_[3], 45);
    return result;
  }
  // Uniform in [0, 1).
  double uniform() { return static_cast<double>(static_cast<std::int64_t>(next() >> 11)) * 0x1.0p-53; }
  // Uniform in (0, 1]: safe for log.
  // (Signed conversions: the unsigned 64-bit one costs a branch on x86-64.)
  double uniform_open0() {
    return static_cast<double>(static_cast<std::int64_t>((next() >> 11) + 1)) * 0x1.0p-53;
  }
  double exponential(double mean) { return -mean * log_(uniform_open0()); }
  bool chance(double p) { return uniform() < p; }
  // Uniform integer in [0, n).
  int below(int n) { return static_cast<int>(uniform() * n); }

 private:
  static std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  static std::uint64_t splitmix(std::uint64_t& x) {
    std::uint64_t z = (x += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
  }
  std::uint64_t s_[4];
  FastLog log_;
};

}  // namespace topo::chain

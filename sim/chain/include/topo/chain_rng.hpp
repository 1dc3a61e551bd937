// A small, fast generator (xoshiro256**, Blackman & Vigna) for the trigger-chain Monte Carlo,
// and exponential variates by the ziggurat method: the simulation draws one exponential gap
// per L1 (some twelve million per simulated minute at the reduced-threshold rates), so the
// cost of std::mt19937_64 plus std::exponential_distribution, or even of one logarithm per
// draw, would dominate the run.
#pragma once

#include <algorithm>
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
  // Exponential with the given mean (ExponentialZiggurat below).
  double exponential(double mean);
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
};

// Exp(1) variates by the ziggurat method (Marsaglia & Tsang, "The Ziggurat Method for
// Generating Random Variables", J. Stat. Softw. 5(8), 2000), 256 layers of equal area v under
// the density e^-x: the base layer (the strip [0, r] x [0, e^-r] plus the tail beyond r) and
// 255 rectangles stacked on it. A draw picks a layer uniformly and a uniform point x across
// it; where the rectangle lies wholly under the curve (x below the right edge of the layer
// above, ~98.9% of draws) x is returned after one random number and a multiplication. Else
// the exact test follows: in the tail, r + Exp(1) (the tail of an exponential is an
// exponential); in a wedge, a uniform height against e^-x; on a miss, a fresh draw. This is
// the rejection method, so the result has exactly the exponential distribution, up to the
// 53-bit resolution of the uniforms (as -log(U) has). The layer comes from the low 8 bits of
// the random number and x from its top 53 bits, so the two are independent (Doornik's remark
// on the original, which took both from one 32-bit word).
class ExponentialZiggurat {
 public:
  ExponentialZiggurat() {
    // r closes the top layer: with v = e^-r (r + 1) the 255 rectangles built downwards from
    // r end at x = 0 to 1.3e-13 (relative, in the top layer's area; test_rng checks it).
    double x = tail_start;
    const double v = area();
    const double q = v / std::exp(-x);  // the base layer as a rectangle of height e^-r
    k_[0] = static_cast<std::uint64_t>((x / q) * scale);
    k_[1] = 0;
    w_[0] = q / scale;
    w_[layers - 1] = x / scale;
    f_[0] = 1;
    f_[layers - 1] = std::exp(-x);
    for (int i = layers - 2; i >= 1; --i) {
      const double below = -std::log(v / x + std::exp(-x));  // left-hand neighbour's edge
      k_[static_cast<std::size_t>(i + 1)] = static_cast<std::uint64_t>((below / x) * scale);
      x = below;
      f_[static_cast<std::size_t>(i)] = std::exp(-x);
      w_[static_cast<std::size_t>(i)] = x / scale;
    }
  }

  // The one table every generator shares (built on first use).
  static const ExponentialZiggurat& shared() {
    static const ExponentialZiggurat table;
    return table;
  }

  double operator()(Rng& rng) const {
    for (;;) {
      const std::uint64_t bits = rng.next();
      const std::size_t i = bits & (layers - 1);
      const std::uint64_t u = bits >> 11;
      const double x = static_cast<double>(static_cast<std::int64_t>(u)) * w_[i];
      if (__builtin_expect(u < k_[i], 1)) return x;
      if (i == 0) return tail_start - log_(rng.uniform_open0());
      if (in_wedge(i, x, rng.uniform())) return x;
    }
  }

  // The right edge of layer i (layer 0: where the tail begins) and the area of every layer.
  double edge(int i) const { return i == 0 ? tail_start : w_[static_cast<std::size_t>(i)] * scale; }
  static double area() { return std::exp(-tail_start) * (tail_start + 1); }

  static constexpr int layers = 256;
  static constexpr double tail_start = 7.69711747013104972;  // r, Marsaglia & Tsang's value

  // x in layer i, right of the part wholly under the curve: a uniform height between the
  // layer's bottom and top against the density. e^-x is convex, so over the layer it lies
  // below the chord between the layer's corners and above its tangents there: these settle
  // most points without computing e^-x (with a margin far above their rounding, so that they
  // never decide a point the exact test would decide otherwise). Public for test_rng, which
  // checks the shortcuts against e^-x.
  bool in_wedge(std::size_t i, double x, double height) const {
    constexpr double margin = 1e-12;
    const double left = i == 1 ? 0 : edge(static_cast<int>(i) - 1), right = edge(static_cast<int>(i));
    const double y = f_[i] + height * (f_[i - 1] - f_[i]);
    const double chord = f_[i - 1] + (x - left) * (f_[i] - f_[i - 1]) / (right - left);
    if (y > chord * (1 + margin)) return false;
    const double tangent = std::max(f_[i - 1] * (1 - (x - left)), f_[i] * (1 - (x - right)));
    if (y < tangent * (1 - margin)) return true;
    return y < std::exp(-x);
  }

 private:
  static constexpr double scale = 0x1.0p53;  // the uniforms are 53-bit integers
  std::array<std::uint64_t, layers> k_{};  // u below k_[i]: wholly under the curve
  std::array<double, layers> w_{};         // x = u * w_[i]
  std::array<double, layers> f_{};         // e^-(right edge): layer i's bottom, f_[i - 1] its top
  FastLog log_;
};

inline double Rng::exponential(double mean) { return mean * ExponentialZiggurat::shared()(*this); }

}  // namespace topo::chain

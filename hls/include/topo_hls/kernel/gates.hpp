// Small building blocks of the kernel, written once over the bit-vector type B (bits<W>
// natively, sym<W> recorded): a bit spread over a vector, bits packed into one, a balanced OR,
// a compare with a constant as gates, and registers with an enable.
// Each is declared inline, the hint a function defined in its class has: without it GCC left
// pack() out of line in the native build, 70 instructions a cycle more.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <type_traits>

#include "topo_hls/bits.hpp"
#include "topo_hls/kernel/registers.hpp"

namespace topo::hls {

// The kernel runs natively (bits<W>), not recorded into a netlist.
template <template <int> class B>
inline constexpr bool runs_natively = std::is_same_v<B<1>, bits<1>>;

// A one-bit condition spread over W bits: an AND, not a choice of 0 (a choice of 0 becomes a
// synchronous reset in synthesis, see stage_out in decision.hpp).
template <int W, template <int> class B>
inline B<W> spread(const B<1>& b) {
  return mux(b, B<W>(~std::uint64_t{0}), B<W>(0));
}

// W bits, bit i set when b is: b placed at bit i.
template <int W, template <int> class B>
inline B<W> bit_at(const B<1>& b, int i) {
  return mux(b, B<W>(std::uint64_t{1} << i), B<W>(0));
}

// Single bits into a vector, b[0] the lowest.
template <int N, template <int> class B>
inline B<N> pack(const B<1>* b) {
  if constexpr (N == 1)
    return b[0];
  else
    return concat(pack<N - 1, B>(b + 1), b[0]);
}

// The OR of all terms, computed apart (OR-ed into a sum as they were computed, the native
// build's muxes waited for each other: a chain of conditional moves that made the decision's
// row OR a third of its step). Natively a loop; recorded, a balanced tree (the netlist, and so
// the placement measured in board/synth/README.md, is that of the tree).
template <template <int> class B, int W, std::size_t N>
inline B<W> or_tree(std::array<B<W>, N> terms) {
  if constexpr (runs_natively<B>) {
    B<W> all = terms[0];
    for (std::size_t i = 1; i < N; ++i) all = all | terms[i];
    return all;
  }
  for (std::size_t n = N; n > 1;) {
    const std::size_t half = n / 2;
    for (std::size_t i = 0; i < half; ++i) terms[i] = terms[2 * i] | terms[2 * i + 1];
    if (n % 2) terms[half] = terms[n - 1];
    n = half + n % 2;
  }
  return terms[0];
}

// x > c (or x >= c when or_equal) for a constant c, written as gates from the top bit down
// rather than as a subtraction: synthesis maps it to a small LUT tree instead of a carry
// chain hanging off a register with a dozen such compares. Natively the same compare is one
// operation (it runs every step; the lockstep run holds the two forms together).
template <template <int> class B, int W>
inline B<1> above_constant(const B<W>& x, std::uint64_t c, bool or_equal) {
  if constexpr (runs_natively<B>) return B<1>(or_equal ? x.v >= c : x.v > c);
  B<1> lower = B<1>(or_equal ? 1 : 0);  // the compare of the bits below, from bit 0 up
  for (int i = 0; i < W; ++i)
    lower = ((c >> i) & 1) ? bit(x, i) & lower : bit(x, i) | lower;
  return lower;
}

// Registers with an enable: the registers of d load what `update` writes into them when
// `load` is set, and hold (d = q) otherwise. Natively the update is skipped while `load` is
// low (the one branch on a signal in the kernel); recorded, every register's next state is
// enable(load, new, q), which the Verilog writer prints inside an `if (load)`.
template <template <int> class B, class S, class F>
inline void when(const B<1>& load, const S& q, S& d, F&& update) {
  if constexpr (runs_natively<B>) {
    if (load.v)
      update();
    else
      d = q;
  } else {
    update();
    d.visit([&](const std::string&, auto& reg, const std::string&, RegKind) {
      // The same member of q: at the same offset in the same type.
      using R = std::decay_t<decltype(reg)>;
      const std::ptrdiff_t at =
          reinterpret_cast<const char*>(&reg) - reinterpret_cast<const char*>(&d);
      const R& held = *reinterpret_cast<const R*>(reinterpret_cast<const char*>(&q) + at);
      reg = enable(load, reg, held);
    });
  }
}

}  // namespace topo::hls

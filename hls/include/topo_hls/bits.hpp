// Fixed-width bit vectors for the kernel run natively: bits<W> is an unsigned W-bit value
// (W <= 64) whose operations wrap modulo 2^W exactly as the generated Verilog does.
//
// The kernel (kernel.hpp) is written once over a bit-vector type; bits<W> runs it natively,
// sym<W> (sym.hpp) records it into a netlist. Both provide the same free functions:
//   & | ^ ~ + -            same width in, same width out
//   == != < <= > >=        same width in, bits<1> out (unsigned comparison)
//   bit(x, i)              bit i of x (i a compile-time-known loop constant)
//   slice<N>(x, lo)        bits lo .. lo + N - 1 of x
//   concat(hi, lo)         {hi, lo}
//   any(x)                 OR of all bits of x
//   mux(sel, a, b)         sel ? a : b
//   enable(load, x, q)     load ? x : q, the next state of a register q with an enable
//   shl(x, n)              x << n, of x's width (n unsigned, of any width; n >= W gives 0)
//   name("label", x)       x, labelled for the generated Verilog
#pragma once

#include <cstdint>

namespace topo::hls {

template <int W>
struct bits {
  static_assert(W >= 1 && W <= 64, "bits<W> supports 1 to 64 bits");
  static constexpr int width = W;
  static constexpr std::uint64_t mask = W == 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << W) - 1;

  std::uint64_t v = 0;  // always within mask

  constexpr bits() = default;
  constexpr explicit bits(std::uint64_t value) : v(value & mask) {}
  constexpr std::uint64_t value() const { return v; }
};

template <int W> constexpr bits<W> operator&(bits<W> a, bits<W> b) { return bits<W>(a.v & b.v); }
template <int W> constexpr bits<W> operator|(bits<W> a, bits<W> b) { return bits<W>(a.v | b.v); }
template <int W> constexpr bits<W> operator^(bits<W> a, bits<W> b) { return bits<W>(a.v ^ b.v); }
template <int W> constexpr bits<W> operator~(bits<W> a) { return bits<W>(~a.v); }
template <int W> constexpr bits<W> operator+(bits<W> a, bits<W> b) { return bits<W>(a.v + b.v); }
template <int W> constexpr bits<W> operator-(bits<W> a, bits<W> b) { return bits<W>(a.v - b.v); }

template <int W> constexpr bits<1> operator==(bits<W> a, bits<W> b) { return bits<1>(a.v == b.v); }
template <int W> constexpr bits<1> operator!=(bits<W> a, bits<W> b) { return bits<1>(a.v != b.v); }
template <int W> constexpr bits<1> operator<(bits<W> a, bits<W> b) { return bits<1>(a.v < b.v); }
template <int W> constexpr bits<1> operator<=(bits<W> a, bits<W> b) { return bits<1>(a.v <= b.v); }
template <int W> constexpr bits<1> operator>(bits<W> a, bits<W> b) { return bits<1>(a.v > b.v); }
template <int W> constexpr bits<1> operator>=(bits<W> a, bits<W> b) { return bits<1>(a.v >= b.v); }

template <int W>
constexpr bits<1> bit(bits<W> x, int i) {
  return bits<1>(x.v >> i);
}

template <int N, int W>
constexpr bits<N> slice(bits<W> x, int lo) {
  static_assert(N <= W, "slice wider than its source");
  return bits<N>(x.v >> lo);
}

template <int H, int L>
constexpr bits<H + L> concat(bits<H> hi, bits<L> lo) {
  return bits<H + L>((hi.v << L) | lo.v);
}

template <int W> constexpr bits<1> any(bits<W> x) { return bits<1>(x.v != 0); }

template <int W>
constexpr bits<W> mux(bits<1> sel, bits<W> a, bits<W> b) {
  return sel.v ? a : b;
}

template <int W>
constexpr bits<W> enable(bits<1> load, bits<W> x, bits<W> q) {
  return load.v ? x : q;
}

template <int W, int N>
constexpr bits<W> shl(bits<W> x, bits<N> n) {
  return bits<W>(n.v >= static_cast<std::uint64_t>(W) ? 0 : x.v << n.v);
}

template <int W>
constexpr bits<W> name(const char*, bits<W> x) {
  return x;
}

}  // namespace topo::hls

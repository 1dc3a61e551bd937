// Fixed-width bit vectors for the kernel run natively: bits<W> is an unsigned W-bit value
// (W <= 64) whose operations wrap modulo 2^W exactly as the generated Verilog does. Each
// operation is a row of the op table (ops.hpp), which the netlist and its interpreter use too.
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

#include "topo_hls/ops.hpp"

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

namespace detail {
// One operation of the table (ops.hpp) on bit vectors: the result's width from the row's rule,
// its value from the row's evaluation, both resolved at compile time.
template <Op op, int W>
constexpr bits<op_result_width(op, W)> apply(bits<W> a, bits<W> b) {
  constexpr int R = op_result_width(op, W);
  return bits<R>(op_eval<op>({a.v, b.v, 0, R, W, 0}));
}
}  // namespace detail

template <int W> constexpr bits<W> operator&(bits<W> a, bits<W> b) { return detail::apply<Op::and_>(a, b); }
template <int W> constexpr bits<W> operator|(bits<W> a, bits<W> b) { return detail::apply<Op::or_>(a, b); }
template <int W> constexpr bits<W> operator^(bits<W> a, bits<W> b) { return detail::apply<Op::xor_>(a, b); }
template <int W> constexpr bits<W> operator~(bits<W> a) { return detail::apply<Op::not_>(a, a); }
template <int W> constexpr bits<W> operator+(bits<W> a, bits<W> b) { return detail::apply<Op::add>(a, b); }
template <int W> constexpr bits<W> operator-(bits<W> a, bits<W> b) { return detail::apply<Op::sub>(a, b); }

// The comparisons the table has (==, !=, <) and the others as the recorder writes them:
// a > b is b < a, a <= b is ~(b < a), a >= b is ~(a < b).
template <int W> constexpr bits<1> operator==(bits<W> a, bits<W> b) { return detail::apply<Op::eq>(a, b); }
template <int W> constexpr bits<1> operator!=(bits<W> a, bits<W> b) { return detail::apply<Op::ne>(a, b); }
template <int W> constexpr bits<1> operator<(bits<W> a, bits<W> b) { return detail::apply<Op::lt>(a, b); }
template <int W> constexpr bits<1> operator>(bits<W> a, bits<W> b) { return detail::apply<Op::lt>(b, a); }
template <int W> constexpr bits<1> operator<=(bits<W> a, bits<W> b) { return ~(b < a); }
template <int W> constexpr bits<1> operator>=(bits<W> a, bits<W> b) { return ~(a < b); }

template <int W>
constexpr bits<1> bit(bits<W> x, int i) {
  return bits<1>(op_eval<Op::slice>({x.v, 0, 0, 1, 0, i}));
}

template <int N, int W>
constexpr bits<N> slice(bits<W> x, int lo) {
  static_assert(N <= W, "slice wider than its source");
  return bits<N>(op_eval<Op::slice>({x.v, 0, 0, N, 0, lo}));
}

template <int H, int L>
constexpr bits<H + L> concat(bits<H> hi, bits<L> lo) {
  return bits<H + L>(op_eval<Op::concat>({hi.v, lo.v, 0, H + L, L, 0}));
}

template <int W> constexpr bits<1> any(bits<W> x) { return bits<1>(op_eval<Op::any>({x.v, 0, 0, 1, 0, 0})); }

template <int W>
constexpr bits<W> mux(bits<1> sel, bits<W> a, bits<W> b) {
  return bits<W>(op_eval<Op::mux>({sel.v, a.v, b.v, W, W, 0}));
}

// A mux, marked only when recorded (sym.hpp).
template <int W>
constexpr bits<W> enable(bits<1> load, bits<W> x, bits<W> q) {
  return mux(load, x, q);
}

template <int W, int N>
constexpr bits<W> shl(bits<W> x, bits<N> n) {
  return bits<W>(op_eval<Op::shl>({x.v, n.v, 0, W, N, 0}));
}

template <int W>
constexpr bits<W> name(const char*, bits<W> x) {
  return x;
}

}  // namespace topo::hls

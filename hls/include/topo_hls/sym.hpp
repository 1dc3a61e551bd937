// Symbolic bit vectors: sym<W> stands for a W-bit signal of the netlist being recorded
// (netlist.hpp). Running the kernel's step() once over sym<W> records its logic; the operations
// and their meaning are exactly those of bits<W> (bits.hpp).
//
// A sym has no value, so it cannot steer C++ control flow: there is no conversion to bool, and
// a kernel that branches on a signal instead of using mux() does not compile for sym.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>

#include "topo_hls/netlist.hpp"
#include "topo_hls/rom.hpp"

namespace topo::hls {

template <int W>
struct sym {
  static_assert(W >= 1 && W <= 64, "sym<W> supports 1 to 64 bits");
  static constexpr int width = W;

  int id = -1;  // node in current_netlist(); -1 = never assigned

  sym() = default;
  explicit sym(std::uint64_t value) : id(current_netlist().constant(W, value)) {}
  static sym of_node(int node) {
    sym s;
    s.id = node;
    return s;
  }
};

namespace detail {
template <int W>
int use(const sym<W>& s) {
  if (s.id < 0) throw std::logic_error("kernel read a signal that was never assigned");
  return s.id;
}
// A binary operation of the table (ops.hpp), its result width from the row's rule.
template <Op op, int W>
sym<op_result_width(op, W)> apply(const sym<W>& a, const sym<W>& b) {
  constexpr int R = op_result_width(op, W);
  return sym<R>::of_node(current_netlist().binary(op, R, use(a), use(b)));
}
}  // namespace detail

template <int W> sym<W> operator&(const sym<W>& a, const sym<W>& b) { return detail::apply<Op::and_>(a, b); }
template <int W> sym<W> operator|(const sym<W>& a, const sym<W>& b) { return detail::apply<Op::or_>(a, b); }
template <int W> sym<W> operator^(const sym<W>& a, const sym<W>& b) { return detail::apply<Op::xor_>(a, b); }
template <int W> sym<W> operator+(const sym<W>& a, const sym<W>& b) { return detail::apply<Op::add>(a, b); }
template <int W> sym<W> operator-(const sym<W>& a, const sym<W>& b) { return detail::apply<Op::sub>(a, b); }
template <int W> sym<W> operator~(const sym<W>& a) {
  return sym<W>::of_node(
      current_netlist().unary(Op::not_, op_result_width(Op::not_, W), detail::use(a)));
}

template <int W> sym<1> operator==(const sym<W>& a, const sym<W>& b) { return detail::apply<Op::eq>(a, b); }
template <int W> sym<1> operator!=(const sym<W>& a, const sym<W>& b) { return detail::apply<Op::ne>(a, b); }
template <int W> sym<1> operator<(const sym<W>& a, const sym<W>& b) { return detail::apply<Op::lt>(a, b); }
template <int W> sym<1> operator>(const sym<W>& a, const sym<W>& b) { return detail::apply<Op::lt>(b, a); }
template <int W> sym<1> operator>=(const sym<W>& a, const sym<W>& b) { return ~(a < b); }
template <int W> sym<1> operator<=(const sym<W>& a, const sym<W>& b) { return ~(b < a); }

template <int W>
sym<1> bit(const sym<W>& x, int i) {
  return sym<1>::of_node(current_netlist().slice(1, detail::use(x), i));
}

template <int N, int W>
sym<N> slice(const sym<W>& x, int lo) {
  static_assert(N <= W, "slice wider than its source");
  return sym<N>::of_node(current_netlist().slice(N, detail::use(x), lo));
}

template <int H, int L>
sym<H + L> concat(const sym<H>& hi, const sym<L>& lo) {
  return sym<H + L>::of_node(current_netlist().concat(detail::use(hi), detail::use(lo)));
}

template <int W>
sym<1> any(const sym<W>& x) {
  return sym<1>::of_node(
      current_netlist().unary(Op::any, op_result_width(Op::any, W), detail::use(x)));
}

template <int W>
sym<W> mux(const sym<1>& sel, const sym<W>& a, const sym<W>& b) {
  return sym<W>::of_node(
      current_netlist().mux(detail::use(sel), detail::use(a), detail::use(b)));
}

// The next state of a register q with an enable: a mux the netlist marks, so that the Verilog
// writer prints an enable.
template <int W>
sym<W> enable(const sym<1>& load, const sym<W>& x, const sym<W>& q) {
  return sym<W>::of_node(
      current_netlist().enable_mux(detail::use(load), detail::use(x), detail::use(q)));
}

template <int W, int N>
sym<W> shl(const sym<W>& x, const sym<N>& n) {
  return sym<W>::of_node(current_netlist().shift_left(detail::use(x), detail::use(n)));
}

template <int W>
sym<W> name(const char* label, const sym<W>& x) {
  current_netlist().label(detail::use(x), label);
  return x;
}

template <int A, int D>
sym<D> rom_read(const Rom<A, D>& rom, const sym<A>& addr) {
  RomInfo info{rom.name, rom.comment, A, D, {}, {}};
  for (int i = 0; i < Rom<A, D>::depth; ++i) {
    info.words.push_back(rom.words[i]);
    info.word_labels.push_back(rom.word_label ? rom.word_label(i) : std::string());
  }
  Netlist& net = current_netlist();
  const int index = net.add_rom(std::move(info));
  return sym<D>::of_node(net.rom_read(index, detail::use(addr)));
}

}  // namespace topo::hls

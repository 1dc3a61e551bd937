// A memory of the kernel: 2^A words of D bits with one write port, for state that would cost
// many flip-flops as registers (block RAM on the FPGA). Natively the words are held in the
// State; recorded (sym), the State holds the netlist's memory and the Verilog writer prints an
// array that synthesis maps to block RAM.
//
// The semantics are those of a register array with one write per step:
//   ram_read(q.mem, a)                  the word at a before this clock edge (combinational; a
//                                       block RAM's synchronous read is this into a register
//                                       without reset, see below)
//   ram_write(q.mem, d.mem, we, a, x)   d.mem is q.mem with word a replaced by x when we
// There is no reset: a word counts only with a valid bit the kernel keeps in registers.
//
// Rule for block RAM: read a word only into a register without reset (pipe_reg), and never in
// the step that writes the same address. Synthesis then maps the read and its register onto the
// block RAM's read port, whose output on a read-during-write collision is undefined; the writer
// marks the array no_rw_check for that reason, so the kernel must make the collision impossible
// by construction (and say why beside its ram_write).
#pragma once

#include <array>
#include <cstdint>
#include <string>

#include "topo_hls/bits.hpp"
#include "topo_hls/netlist.hpp"
#include "topo_hls/sym.hpp"

namespace topo::hls {

template <template <int> class B, int A, int D>
struct Ram {
  static constexpr int addr_bits = A;
  static constexpr int data_bits = D;
  static constexpr int depth = 1 << A;
  static_assert(A >= 1 && A <= 8, "a kernel memory has 2 to 256 words");

  std::array<B<D>, depth> words{};  // native: the contents (unused when recorded)
  int index = -1;                   // recorded: the memory in current_netlist()
};

template <int A, int D>
bits<D> ram_read(const Ram<bits, A, D>& mem, const bits<A>& addr) {
  return mem.words[addr.v];
}

template <int A, int D>
void ram_write(const Ram<bits, A, D>& q, Ram<bits, A, D>& d, const bits<1>& we,
               const bits<A>& addr, const bits<D>& data) {
  d.words = q.words;
  if (we.v) d.words[addr.v] = data;
}

template <int A, int D>
sym<D> ram_read(const Ram<sym, A, D>& mem, const sym<A>& addr) {
  if (mem.index < 0) throw std::logic_error("kernel read a memory that was never declared");
  return sym<D>::of_node(current_netlist().mem_read(mem.index, detail::use(addr)));
}

template <int A, int D>
void ram_write(const Ram<sym, A, D>& q, Ram<sym, A, D>& d, const sym<1>& we, const sym<A>& addr,
               const sym<D>& data) {
  if (q.index < 0) throw std::logic_error("kernel wrote a memory that was never declared");
  current_netlist().set_write(q.index, detail::use(we), detail::use(addr), detail::use(data));
  d.index = q.index;
}

namespace detail {
template <class S, class F>
auto visit_memories(S& s, F&& f, int) -> decltype(s.visit_memories(f), void()) {
  s.visit_memories(f);
}
template <class S, class F>
void visit_memories(S&, F&&, long) {}
}  // namespace detail

// Calls s.visit_memories(f) when the state has memories, else nothing: the recorder declares
// each one as a netlist memory.
template <class S, class F>
void visit_memories(S& s, F&& f) {
  detail::visit_memories(s, f, 0);
}

}  // namespace topo::hls

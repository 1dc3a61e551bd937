// An interpreter for a recorded netlist (netlist.hpp): the circuit's meaning, cycle by cycle,
// independent of the Verilog writer. It evaluates every node with the op table (ops.hpp) and
// clocks registers and memories as the generated Verilog does:
//   - a register with a reset loads its reset value at a clock edge with rst high, else its
//     next state; a register without reset always loads its next state (an enable is the mux
//     its next state already is);
//   - a memory's write port writes at every clock edge at which its enable is high, reset or
//     not; reads (mem_read) see the words before the edge, also at the address being written.
// Before the first clock every register holds its reset value (0 without a reset) and every
// memory word 0, which is the native kernel's reset_state().
#pragma once

#include <cstdint>
#include <vector>

#include "topo_hls/netlist.hpp"

namespace topo::hls {

class Interpreter {
 public:
  // Keeps a reference: the netlist must outlive the interpreter. Throws std::logic_error if
  // the netlist fails Netlist::check().
  explicit Interpreter(const Netlist& net);

  // The inputs of this cycle, in the netlist's port order, each masked to its width.
  void set_inputs(const std::vector<std::uint64_t>& values);
  // The outputs of this cycle: the registers, memories and inputs as they are now.
  std::vector<std::uint64_t> outputs();
  // One rising clock edge, with the synchronous reset high or low.
  void clock(bool rst);

  std::uint64_t reg(int index) const { return regs_.at(index); }
  void set_reg(int index, std::uint64_t value);
  std::uint64_t word(int memory, int address) const { return memories_.at(memory).at(address); }
  // The value of a node in this cycle (after outputs() or clock() evaluated the cycle).
  std::uint64_t value(int node) const { return values_.at(node); }
  // Evaluates every node for the current inputs and state.
  void evaluate();

 private:
  std::uint64_t leaf(const Node& n) const;
  std::uint64_t operation(const Node& n) const;

  const Netlist& net_;
  std::vector<std::uint64_t> inputs_;
  std::vector<std::uint64_t> regs_;
  std::vector<std::vector<std::uint64_t>> memories_;
  std::vector<std::uint64_t> values_;  // per node, of the last evaluate()
};

}  // namespace topo::hls

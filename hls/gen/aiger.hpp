// The netlist as an and-inverter graph in the binary AIGER format (aiger 1.9's "aig", as
// ABC's read_aiger takes it), for the proofs that ABC runs on a miter: every operation
// bit-blasted, every register bit and memory bit a latch, every latch starting at 0 (the
// iCE40's power-up, the one Yosys's `write_aiger -zinit` gives), the synchronous reset an
// input of its own after the netlist's inputs. What it computes is what the interpreter
// (interpret.hpp) computes, cycle for cycle from that power-up: test_hls_aiger checks it.
#pragma once

#include <string>
#include <vector>

#include "topo_hls/netlist.hpp"

namespace topo::hls {

// The AIG's inputs, in order: each input port's bits (LSB first, the ports in the netlist's
// order), then the reset. Its latches: each register's bits (in the netlist's order), then
// each memory's words (word 0 first, LSB first). Its outputs: the bits of the named output
// ports, in the order given (LSB first). Throws std::invalid_argument for a name the
// netlist has no output of.
std::string write_aiger(const Netlist& net, const std::vector<std::string>& outputs);

}  // namespace topo::hls

// Mutants of the recorded core: deliberately broken copies of its netlist, for the tests that
// show that a check can fail (the formal *_detects_* proofs, the co-simulation's corrupted-ROM
// test). `topo-rtlgen --mutate NAME` writes them. Each mutant changes exactly one thing, and
// throws MutationError if the thing it changes is not in the netlist, so that no test can run
// on an unmodified copy.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "topo_hls/netlist.hpp"

namespace topo::hls {

// The netlist lacks what a mutant changes (or has it more than once).
struct MutationError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Builds a replacement in the copy `out`; `map` takes a node id of the original to its id in
// the copy (-1 for a node not copied yet).
using Rebuild = std::function<int(Netlist& out, const std::vector<int>& map)>;

// Edits applied while a netlist is copied (copy_netlist).
struct CopyEdits {
  // Node id of the original -> its replacement, built when the copy reaches that node (so it
  // may use only nodes of lower ids); every use of the node then uses the replacement.
  std::map<int, Rebuild> nodes;
  // Register index -> its next state, built after every node is copied.
  std::map<int, Rebuild> next_states;
  // Applied to the ROMs before they are added to the copy.
  std::function<void(std::vector<RomInfo>&)> roms;
  // Register index -> the reset value it loads instead of its own.
  std::map<int, std::uint64_t> reset_values;

  // A selectable copy (mutants.hpp): edits that apply only while the mutant of their number is
  // selected. `selected(out, k)` builds the one-bit condition "mutant k is selected"; each such
  // edit becomes mux(condition, replacement, what the copy has without it).
  std::map<int, std::vector<std::pair<int, Rebuild>>> selected_nodes;
  std::map<int, std::vector<std::pair<int, Rebuild>>> selected_next_states;
  std::function<int(Netlist& out, int k)> selected;
  // Optional: `selected_any(out, ks)` builds the condition "one of the mutants ks is
  // selected", for ks numbered k, k + 1, ... A node or next state with more than one selected
  // edit so numbered is then mux(it, the edits' muxes, what the copy has without them): a
  // simulation of the copy tests one condition there while none of them is selected.
  std::function<int(Netlist& out, const std::vector<int>& ks)> selected_any;
  // Wraps every ROM read of the copy: (out, the read, its address in the copy, ROM index) ->
  // the value used in its place.
  std::function<int(Netlist& out, int read, int addr, int rom)> rom_reads;
};

// The netlist copied node by node, in order, through its own constructors (so folded and shared
// as when it was recorded), with the edits. Without edits the copy is the same netlist: the same
// nodes with the same ids (tests/hls checks that its Verilog is the same).
Netlist copy_netlist(const Netlist& net, const CopyEdits& edits = {});

// Node `i` of `net` built in `out` as `net` has it (its operation, width and constants), with
// its operands taken through `at` (a node id of `net` -> its id in `out`).
int copy_node(const Netlist& net, Netlist& out, int i, const std::function<int(int)>& at);

struct Mutant {
  std::string name;
  std::string summary;  // one line: what is broken
  // The edits that make it (MutationError if its target is not in the netlist); they may refer
  // to `net`, which must outlive them.
  CopyEdits (*edits)(const Netlist& net);

  Netlist apply(const Netlist& net) const { return copy_netlist(net, edits(net)); }
};

// Every mutant of the core, in the order `topo-rtlgen --help` lists them.
const std::vector<Mutant>& core_mutants();

// The mutant of that name; throws std::invalid_argument naming the known ones otherwise.
const Mutant& find_core_mutant(const std::string& name);

}  // namespace topo::hls

// Mutants of the recorded core: deliberately broken copies of its netlist, for the tests that
// show that a check can fail (the formal *_detects_* proofs, the co-simulation's corrupted-ROM
// test). `topo-rtlgen --mutate NAME` writes them. Each mutant changes exactly one thing, and
// throws MutationError if the thing it changes is not in the netlist, so that no test can run
// on an unmodified copy.
#pragma once

#include <functional>
#include <map>
#include <stdexcept>
#include <string>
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
};

// The netlist copied node by node, in order, through its own constructors (so folded and shared
// as when it was recorded), with the edits. Without edits the copy is the same netlist: the same
// nodes with the same ids (tests/hls checks that its Verilog is the same).
Netlist copy_netlist(const Netlist& net, const CopyEdits& edits = {});

struct Mutant {
  std::string name;
  std::string summary;  // one line: what is broken
  Netlist (*apply)(const Netlist& net);
};

// Every mutant of the core, in the order `topo-rtlgen --help` lists them.
const std::vector<Mutant>& core_mutants();

// The mutant of that name; throws std::invalid_argument naming the known ones otherwise.
const Mutant& find_core_mutant(const std::string& name);

}  // namespace topo::hls

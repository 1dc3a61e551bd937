// The board's mutants (tests/board/mutants/): Yosys's `mutate` draws single-point mutations of
// the hand-written board modules (the board top, its counter, the DDR input register; the
// generated core is not mutated here), all in one netlist behind the selector `mutsel` (id;
// 0: unmutated), Verilated once (gen_board_mutants.cmake, CMakeLists.txt beside this file).
//   board_mutants()              the drawn list, id 1..N in order
//   run_board_mutant(id)         the board bench's checks (board_bench.hpp, the checks of
//                                tests/board/test_board_regs.cpp as a fixed set of stimuli) on
//                                mutant id, stopped at the first mismatch
//   prove_board_mutant_equivalent(id)
//                                Yosys: mutant id against the unmutated board, from power-up
//                                through a reset (board_mutants_equiv.cpp)
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace topo::board_mutants {

struct BoardMutant {
  int id;              // 1..N, the value of mutsel that selects it
  std::string module;  // the module mutated (parametrised ones as <module>_<param><value>)
  std::string kind;    // Yosys's mutation mode: inv, const0, const1, cnot0, cnot1
  std::string signal;  // the wire bit (wire[bit]) or the cell port bit (cell.port[bit]) it touches
};

// The drawn list (tests/board/mutants/CMakeLists.txt: count and seed).
const std::vector<BoardMutant>& board_mutants();

struct MutantResult {
  bool killed = false;
  std::string check;   // the check that killed it (empty when it survived)
  std::string detail;  // what differed
  std::int64_t cycles = 0;  // board clock cycles simulated
};

// The names of the checks, in the order they run.
const std::vector<std::string>& board_checks();

// Runs the checks on mutant `id` (0: the unmutated board, which must pass them all); stops at the
// first check that fails. `only_check`: run that check alone (empty: all). Throws
// std::out_of_range for an id not in the list.
MutantResult run_board_mutant(int id, const std::string& only_check = {});

struct EquivResult {
  enum class Verdict { equivalent, undetected, unknown } verdict = Verdict::unknown;
  std::string method;  // "induction" (every reachable state) or "bounded N" (N cycles from reset)
  std::string detail;  // for undetected: the counterexample's summary (which output, which step)
  std::string log;     // where Yosys's log is
};

// The Yosys proof that mutant `id` (mutsel tied to id) equals the unmutated board (mutsel 0):
// see board_mutants_equiv.cpp. `depth`: the cycles of the bounded check.
EquivResult prove_board_mutant_equivalent(int id, int depth = 0);

// The local proof (seconds, no whole board): the mutated cell alone, cut out of its module
// (Yosys submod) from the drawing's own netlist, equals the unmutated cell for every input.
// Then the mutant is the board: equivalent (method "local"). Else the cell with its
// combinational input cone, up to flip-flops, submodules and ports (method "cone"); a cell of
// the board top, the top alone with the core's guarantee (prove_board_top_mutant, method
// "assume-guarantee"); a counter's cell, the counter alone (method "module"). Otherwise
// unknown: the whole board's proof may still conclude. `with_board_top` false: without the
// board top's step (seconds more per mutant of the top), for the tests of the other steps.
EquivResult prove_board_mutant_locally(int id, bool with_board_top = true);

// The guarantee the board top's proof assumes of its core: decision_m1_o and decision_m2_o are
// 0 in every cycle in which decision_valid_o is 0, from the iCE40's power-up (every register
// 0), rst_i and every input free on every cycle. Proven here on the board's core by ABC's PDR
// with the formal tests' harness and script (tests/formal: patterns_gated_aiger_top.sv,
// proof_patterns_gated.ys.in; the tests formal_induct_patterns_gated* prove it at every
// clock); `mutation`: a Yosys script run on the core first (its line @MUTATION@), as
// run_proof.cmake -DMUTATION does.
struct GuaranteeProof {
  bool proven = false;
  std::string detail;  // what was proven and how, or why not
  std::string log;     // ABC's log (Yosys's when ABC did not run)
};
GuaranteeProof prove_core_guarantee(const std::string& mutation = {});

// A mutant of the board top, the top alone (the local proof's step after the cone, method
// "assume-guarantee"): its submodules cut out (their inputs compared, their outputs free), the
// unmutated top against the mutated one from power-up by ABC's PDR; with `assume_guarantee`,
// the core's patterns constrained to the guarantee's form (pattern AND valid), and only when
// prove_core_guarantee() passed on the board's core in this process (else the proof runs
// without it, method "top", and says why). Throws std::invalid_argument for a mutant of
// another module.
EquivResult prove_board_top_mutant(int id, bool assume_guarantee = true);

const char* to_string(EquivResult::Verdict v);

}  // namespace topo::board_mutants

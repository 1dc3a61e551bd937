// The mutation run of the core (topo-mutants): every single-point mutant of the recorded core
// (hls/gen/mutants.hpp, the list of topo-rtlgen --list-mutants) runs in one Verilated model
// that holds them all behind a selector (topo-rtlgen --mutants-model), in lockstep with the
// golden cycle reference on a fixed set of discriminating stimuli. A mutant is killed by the
// first output that differs from the reference's.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "topo/tables.hpp"

namespace topo::tb {

// One mutant as the run reports it.
struct MutantRecord {
  int id = 0;
  std::string kind;
  std::string signal;
  std::string change;
};

// What one mutant did against the checks.
struct MutantVerdict {
  bool killed = false;
  std::string check;      // the stimulus that killed it (empty when it survived)
  std::string detail;     // the first mismatch: step, fields, inputs, expected, got
  std::int64_t steps = 0;  // clock steps run, over every stimulus
};

// The core's mutants at one supported clock, and the checks they run against. Thread-safe:
// run() may be called from several threads at once (each call builds its own models).
class CoreMutationRun {
 public:
  virtual ~CoreMutationRun() = default;
  virtual int clock_mhz() const = 0;
  virtual const std::vector<MutantRecord>& mutants() const = 0;
  // id 0 is the unmutated core: it must survive every check, or the checks are wrong.
  virtual MutantVerdict run(int id) const = 0;
  // The first few checks of run(id) only (the cheapest, which kill most mutants that any check
  // kills): a survivor of these may still be killed by run(id).
  virtual MutantVerdict run_first_checks(int id) const = 0;
  // The checks a mutant may run, in order, each with its steps (a ROM bit's own pair, then
  // those a logic mutant runs first, then the list every mutant runs).
  virtual std::vector<std::pair<std::string, std::int64_t>> check_steps() const = 0;
  // The equivalence miter of the core and mutant `id` (hls/gen/mutants.hpp miter_netlist) as
  // Verilog, module `miter`: the core's inputs, the outputs differ_o and converged_o.
  // `any_reset_value` (a reset_value mutant only): its register resets to any value instead.
  virtual std::string miter_verilog(int id, bool any_reset_value = false) const = 0;
  // The same miter as a binary AIGER graph (hls/gen/aiger.hpp) for ABC: its one output
  // differ_after_reset, every latch starting at 0 (the iCE40's power-up), rst_i its last input.
  virtual std::string miter_aiger(int id, bool any_reset_value) const = 0;
  // The same for several reset_value mutants at once (hls/gen/mutants.hpp reset_values_miter):
  // proven, it proves each of them equivalent.
  virtual std::string reset_values_miter_aiger(const std::vector<int>& ids) const = 0;
  // The same for several logic mutants (the node kinds and register_hold) behind a selector
  // free in every cycle (hls/gen/mutants.hpp logic_mutants_miter).
  virtual std::string logic_mutants_miter_aiger(const std::vector<int>& ids) const = 0;
  // The candidate outputs of that miter (same_<register>_o) that are 0 in some cycle of
  // `steps` cycles of seeded random inputs after a reset, from power-ups at 0 and at random
  // values, the same in both copies (the netlist interpreter, hls/gen/interpret.hpp): reachable
  // states refute them, so that the candidate induction need not find that out one round at a
  // time.
  virtual std::vector<std::string> refuted_by_simulation(int id, bool any_reset_value,
                                                         int steps) const = 0;

  // Mutant `id` (0: the core) as the core's own module (topo_veto_core_<f>mhz, its ports
  // unchanged), and its generated instantiation include (topo_veto_core_<f>mhz_inst.vh), for
  // the proofs that instantiate the core (tests/formal).
  virtual std::string module_name() const = 0;
  virtual std::string core_verilog(int id) const = 0;
  virtual std::string instance_include(int id) const = 0;
  // Whether mutant `id`'s change can reach one of these registers (by the kernel's name,
  // without _q) or outputs (without _o); for id 0, whether any is in the core.
  virtual bool reaches(int id, const std::vector<std::string>& registers,
                       const std::vector<std::string>& outputs) const = 0;
  // The Az age proofs' checker parameters (a Yosys chparam command) and their induction's
  // largest length, at this clock (hls/gen/formal_params.hpp).
  virtual std::string az_age_checker_chparam() const = 0;
  virtual int az_age_proof_steps() const = 0;
};

// Throws std::invalid_argument naming the supported clocks for any other.
std::unique_ptr<CoreMutationRun> core_mutation_run(int clock_mhz, const Tables& tables);

}  // namespace topo::tb

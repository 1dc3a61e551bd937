// The coverage build's (-DTOPO_COVERAGE=ON) collection of Verilator's line and toggle counts.
//
// A Verilated model's counters live in the model itself, so each harness hands its context's
// coverage to collect_verilated_coverage() before it destroys the model. The process adds up
// every model it ran and, at exit, writes two files in Verilator's coverage.dat format into
// build-cov/coverage/raw/ (one pair per process, the tests running in parallel):
//   <program>-<pid>.dat  the counts summed over the models (verilator_coverage, lcov, genhtml);
//   <program>-<pid>.max  per point, the largest count of any one model.
// The toggle figure needs the second: Verilator counts a toggle point's changes, starting from
// 0 (its shadow copy of the signal is reset to 0 with the signal), so a bit's changes alternate
// 0->1, 1->0, ... and one model counting 2 or more saw both directions; a sum over models
// cannot tell (two models that each only raise a bit to its reset value 1 sum to 2).
#pragma once

class VerilatedContext;

namespace topo::tb {

// Adds the coverage points of `context` (its models still alive) to the process's totals.
void collect_verilated_coverage(VerilatedContext& context);

}  // namespace topo::tb

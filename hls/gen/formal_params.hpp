// The formal proofs' parameters at one clock (tests/formal), from the configuration: the
// parameters of props_checker.sv and decision_miter.v and the depths of their bounded proofs
// (ABC bmc3 -F). `topo-rtlgen --formal-params DIR` writes them as DIR/formal_params_<f>mhz.cmake,
// which tests/formal/run_proof.cmake includes when the proof runs. Nothing here is read back from
// generated text.
#pragma once

#include <cstdint>
#include <sstream>
#include <string>

#include "topo_hls/config.hpp"

namespace topo::hls {

// The Az age proofs' parameters (az_age_checker.sv), also for topo-mutants, which runs those
// proofs on a mutant of the core: the checker's chparam command and the induction's largest
// length (past the age's lag to az_stale).
template <class Cfg>
std::string az_age_checker_chparam() {
  std::ostringstream s;
  s << "chparam -set CYCLES_PER_MS " << Cfg::cycles_per_age_unit << " -set MS_CYCLE_BITS "
    << Cfg::ms_cycle_count_bits << " -set MS_WRAP_BITS " << Cfg::ms_wrap_count_bits
    << " -set AGE_BITS " << Cfg::az_age_bits << " -set STALE_LAG " << Cfg::az_stale_lag_cycles
    << " az_age_checker";
  return s.str();
}
template <class Cfg>
constexpr int az_age_proof_steps() {
  return Cfg::az_stale_lag_cycles + 3;
}

template <class Cfg>
std::string formal_params_cmake(const std::string& module) {
  // props_checker.sv and decision_miter.v take the core's ports as two samples a step.
  static_assert(Cfg::samples_per_cycle == 2, "the formal harnesses take 2 samples per cycle");
  static_assert(Cfg::table_control_stages >= 3, "change_recent has table_control_stages - 3 bits");
  // The checker's front latency is the core's own (ports to edge detector), not
  // front_latency_cycles, which counts the DDR input register outside the core too.
  constexpr int core_front = Cfg::core_sync_stages + Cfg::line_stages;
  constexpr int window = Cfg::window_samples;     // samples
  constexpr int coinc = Cfg::coincidence_samples; // samples
  constexpr int hold = Cfg::veto_hold_cycles;
  constexpr int max_delay = Cfg::max_delay_cycles;
  constexpr int stages = Cfg::decision_stages;
  constexpr int table_stages = Cfg::table_control_stages;
  // The miter's control history: a decision shown at step t used the controls presented at
  // t - (decision stages + table control stages) and the az_stale shown at t - decision stages.
  constexpr int ctl_lag = stages + table_stages;
  // (a) The decision proof runs until the decision on the outputs depends only on steps of the
  // run (the control history), and is proved at its last step.
  constexpr int decision_seq = ctl_lag + 1;
  constexpr int decision_skip = ctl_lag;
  // The table control's later stages (all but the input register and the two compare stages)
  // load while lookup_load is set, and change_recent, one bit per stage, remembers a change:
  // all set after a reset.
  constexpr long refresh_all = (1L << (table_stages - 3)) - 1;
  // (c) The bounded proofs run until the latest decision of a pair whose earlier L1 rises in
  // the first step (step 0), with the largest delay and edge distance. That rise is latest in
  // the falling-edge sample (raw sample 1; one in sample 0 is decided no later); with delay
  // MAX_DELAY it is edge sample e = 2 (CORE_FRONT + MAX_DELAY) + 1, the later edge is
  // e + COINC, its window completes at step floor((e + COINC + WINDOW - 1) / 2) =
  // CORE_FRONT + MAX_DELAY + floor((COINC + WINDOW) / 2), the decision is on the outputs
  // STAGES + 1 steps after that, and the depth counts steps from 1 (bmc3 -F N checks frames
  // 0 to N - 1).
  constexpr int bounded_seq = core_front + max_delay + (coinc + window) / 2 + stages + 2;

  // The Az age proofs (az_age_checker.sv): the millisecond, the core's two counters of it and
  // the age's width and lag, from the configuration; the induction's largest length.
  constexpr std::int64_t cycles_per_ms = Cfg::cycles_per_age_unit;
  constexpr int stale_lag = Cfg::az_stale_lag_cycles;
  constexpr int az_age_steps = az_age_proof_steps<Cfg>();

  std::ostringstream s;
  s << "# The formal proofs' parameters for " << module << " (" << Cfg::clock_mhz
    << " MHz). Generated file: do not edit.\n"
    << "# Written by topo-rtlgen --formal-params (hls/gen/formal_params.hpp) from BoardConfig<"
    << Cfg::clock_mhz << ">\n"
    << "# (hls/include/topo_hls/config.hpp, sim/include/topo/timing_contract.hpp); included by\n"
    << "# tests/formal/run_proof.cmake, which fills in the @formal_...@ of the proof scripts.\n";
  auto set = [&](const std::string& name, const auto& value, const std::string& comment) {
    s << "set(formal_" << name << " " << value << ")  # " << comment << "\n";
  };
  set("clock_mhz", Cfg::clock_mhz, "board clock");
  set("core", module, "the core's module");
  set("core_front", core_front, "CORE_FRONT: core front latency, ports -> edge detector, cycles");
  set("window", window, "WINDOW: capture window, samples");
  set("coinc", coinc, "COINC: coincidence window, +- samples");
  set("hold", hold, "HOLD: veto hold, cycles");
  set("max_delay", max_delay, "MAX_DELAY: largest input delay, cycles");
  set("stages", stages, "STAGES (D): decision stages after the pairing register");
  set("table_stages", table_stages, "TABLE_STAGES (S): slow control presented -> table rows");
  set("ctl_lag", ctl_lag, "CTL_LAG = D + S");
  set("decision_seq", decision_seq, "(a) ABC bmc3 -F: CTL_LAG + 1");
  set("decision_skip", decision_skip, "(a) the step ok_o is checked at (decision_aiger_top CHECK_STEP): CTL_LAG");
  set("refresh_all", refresh_all, "(a) change_recent after a reset: table_stages - 3 ones");
  set("bounded_seq", bounded_seq,
      "(c) ABC bmc3 -F: CORE_FRONT + MAX_DELAY + (COINC + WINDOW) / 2 + D + 2");
  set("cycles_per_ms", cycles_per_ms, "steps per millisecond of Az age");
  set("stale_lag", stale_lag, "steps from the Az age to az_stale");
  set("az_age_steps", az_age_steps, "Az age proofs: sat -tempinduct -maxsteps, STALE_LAG + 3");
  std::ostringstream checker, miter;
  checker << "\"chparam -set CORE_FRONT " << core_front << " -set WINDOW " << window
          << " -set COINC " << coinc << " -set HOLD " << hold << " -set MAX_DELAY " << max_delay
          << " -set STAGES " << stages << " -set TABLE_STAGES " << table_stages
          << " -set HOLD_BITS " << Cfg::hold_bits << " props_checker\"";
  miter << "\"chparam -set CTL_LAG " << ctl_lag << " -set STALE_LAG " << stages
        << " decision_miter\"";
  set("checker_params", checker.str(), "props_checker's parameters");
  set("az_age_params", "\"" + az_age_checker_chparam<Cfg>() + "\"", "az_age_checker's parameters");
  set("miter_params", miter.str(), "decision_miter's parameters");
  return s.str();
}

}  // namespace topo::hls

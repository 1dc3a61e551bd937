// The lockstep driver: samples a Stimulus step by step, steps every model of the board with
// the same inputs, compares every output field of each model with the golden reference, and
// on the first mismatch stops with a report (inputs, expected, got, preceding inputs). Along
// the way it feeds the prescaler model and gathers the run's Summary.
//
// Running the reference alone:
//
//   topo::Tables tables = topo::load_tables(topo::TableFiles::project_defaults());
//   topo::CycleTiming timing = topo::cycle_timing_of(200);
//   topo::ScenarioConfig scenario;             // "mixed", 1000 events, seed 1
//   topo::Stimulus stimulus = topo::generate_stimulus(scenario, tables.geometry, timing);
//   topo::CycleReference reference(tables, timing);
//   topo::Summary summary = topo::run_lockstep({&reference}, stimulus, timing);
//   std::cout << summary.to_json().dump(2) << "\n";
//
// With more models, pass them after the reference: run_lockstep({&reference, &kernel, &rtl},
// ...). summary.first_mismatch then holds the first disagreement; its step is where a
// waveform replay should stop (LockstepOptions::max_steps = step + 1).
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "topo/board_io.hpp"
#include "topo/cycle_reference.hpp"
#include "topo_tb/prescaler.hpp"
#include "topo_tb/stimulus.hpp"

namespace topo {

struct LockstepOptions {
  std::int64_t max_steps = 0;  // 0: until the stimulus ends (Sampler::end_step)
  // Called every progress_interval steps and once at the end with (steps done, steps planned).
  std::function<void(std::int64_t, std::int64_t)> progress;
  std::int64_t progress_interval = std::int64_t{1} << 22;
  std::size_t history_steps = 8;  // inputs of this many preceding steps in a mismatch report
  PrescalerConfig prescaler;
  // Fingerprints of the run (Summary::checksums): FNV-1a 64 over every step's outputs and
  // inputs. Off by default: it costs a little on every step.
  bool checksums = false;
};

// FNV-1a 64 (topo/checksum.hpp) over every step of a run: the reference's outputs (the other
// models' are equal on every step that is checked, or the run stops) and the inputs.
struct RunChecksums {
  std::uint64_t outputs = 0;
  std::uint64_t inputs = 0;
};

struct MismatchReport {
  std::int64_t step = 0;  // the step whose outputs differ: replay up to and including it
  std::string model;
  std::vector<std::string> fields;  // the output fields that differ
  RawInputs inputs;
  BoardOutputs expected;  // the reference's
  BoardOutputs got;
  std::vector<std::pair<std::int64_t, RawInputs>> preceding;  // oldest first

  // Human-readable: the step, the differing fields, inputs, expected, got, preceding inputs.
  std::string text() const;
  nlohmann::json to_json() const;
};

struct Summary {
  std::int64_t cycles = 0;  // steps run
  std::int64_t l1_m1 = 0;   // stimulus L1 pulses sampled high at least once
  std::int64_t l1_m2 = 0;
  std::int64_t pairs = 0;  // decisions of the reference
  std::int64_t accepted = 0;
  std::int64_t vetoed = 0;
  std::int64_t recorded = 0;             // prescaler: L3s latched with the veto line low
  std::int64_t vetoed_by_prescaler = 0;  // prescaler: L3s latched with the veto line high
  std::int64_t l3 = 0;
  std::int64_t l3_undecided = 0;
  std::int64_t timing_violations = 0;
  std::int64_t mismatches = 0;  // 0 or 1: the run stops at the first
  std::optional<double> latency_ns_min;  // decision time - later raw L1 edge of the pair
  std::optional<double> latency_ns_max;
  // Decisions later than the deadline after their later raw L1 edge (TimingContract); the
  // deadline itself, copied from the timing, for the JSON.
  std::int64_t deadline_misses = 0;
  std::int64_t decision_deadline_ps = 0;
  std::int64_t gamma_total = 0;   // showers whose two L1s the board saw
  std::int64_t gamma_vetoed = 0;  // showers one of whose L1s is in a pair the reference vetoed
  // Pairs with a shower's L1 that the reference accepts and another model vetoes (each model
  // counts): must be 0. The run stops at the first mismatch, so this is 0 or 1 per model.
  std::int64_t gammas_lost = 0;
  std::int64_t az_stale_cycles = 0;  // steps with the az_stale status high
  // Steps with the delay_out_of_contract status high (an input delay above the largest one in
  // contract, max_contract_delay_cycles, copied from the timing); decisions after the latch
  // that failed open for it (not timing violations, PrescalerCounts::late_out_of_contract).
  std::int64_t delay_out_of_contract_cycles = 0;
  std::int64_t late_out_of_contract = 0;
  int max_contract_delay_cycles = 0;
  double cycles_per_second = 0;
  double seconds = 0;

  std::optional<MismatchReport> first_mismatch;
  std::vector<TimingViolation> violation_details;  // the first few, see PrescalerConfig
  std::optional<RunChecksums> checksums;           // with LockstepOptions::checksums

  // The run passed (topo-cosim's PASS): every model agreed with the reference on every step,
  // every decision was on the veto line at the prescaler's latch and within the decision
  // deadline, and no shower the reference keeps was vetoed. Decisions after the latch that
  // failed open for a delay out of contract (late_out_of_contract) do not fail it.
  bool passed() const {
    return mismatches == 0 && timing_violations == 0 && deadline_misses == 0 && gammas_lost == 0;
  }

  // The fields above but the details, by these names (scripts rely on them); null latencies
  // without pairs; the checksums as "0x" and 16 hex digits, null when not computed.
  nlohmann::json to_json() const;
  // to_json() plus "first_mismatch" and "timing_violation_details".
  nlohmann::json to_json_with_details() const;
};

// The output fields in which two outputs differ, by name ("veto", "decision_m1", ...).
std::vector<std::string> differing_fields(const BoardOutputs& expected, const BoardOutputs& got);

// models[0] must be the golden CycleReference; the others are compared with it. Throws
// std::invalid_argument if models is empty, holds a null pointer or models[0] is not a
// CycleReference, or if the reference's timing differs from `timing`.
Summary run_lockstep(const std::vector<BoardModel*>& models, const Stimulus& stimulus,
                     const CycleTiming& timing, const LockstepOptions& options = {});

nlohmann::json to_json(const TimingViolation& v);

}  // namespace topo

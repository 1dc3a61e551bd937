// The board's stimulus in continuous time: the L1 trigger pulses of both telescopes with their
// macrocell pulses, the slow-control settings over time and reset pulses. The Sampler turns it
// into per-step RawInputs at a given clock; the Prescaler model reads the same pulses.
//
// Generators (all deterministic for a seed, std::mt19937_64, one named stream per random
// process) build the scenarios used by the lockstep runs. scenarios() is their one list, with a
// line on each (tb/src/stimulus/scenarios.cpp; random_processes.cpp, edge_cases.cpp and
// faults.cpp hold what they are built from). `events` counts MAGIC-I L1 triggers, except in
// "gamma" (showers) and "edges" (timing-edge cases; the sweep repeats with new macrocells);
// MAGIC-II runs at its own rate over the same time (so at 78 / 125 kHz, 1000 events are
// 12.8 ms and about 23 accidental stereo coincidences). The fault scenarios put their faults
// on top of "mixed" traffic without its slow-control changes.
//
// Every L1 pulse and its macrocell pulse are ScenarioConfig::pulse_width_ps wide (default the
// paper's 5.5 ns LVDS), in every scenario ("edge-aligned" rounds it to whole periods, at
// least one); what stays fixed is what is defined against the clock: the glitches, and the
// short-pulse cases of "edges" (1 ps up to one period and a bit).
// "edges" sizes its slots and its macrocell-before-L1 cases from the width. From about the L1
// busy (100 ns) on, consecutive L1s of a telescope may overlap and merge into one pulse (in
// pile-up they may at any width).
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "topo/tables.hpp"
#include "topo/timing_contract.hpp"
#include "topo/trigger_signals.hpp"

namespace topo {

// Figures of the stimulus that the TimingContract does not hold (it is the board's contract,
// these describe the signals arriving at it).
struct StimulusDefaults {
  static constexpr std::int64_t pulse_width_ps = TriggerSignals::pulse_width_ps;
  static constexpr double two_macrocell_fraction = TriggerSignals::two_macrocell_fraction;
  static constexpr double l1_rate_m1_hz = TriggerSignals::l1_rate_m1_hz;
  static constexpr double l1_rate_m2_hz = TriggerSignals::l1_rate_m2_hz;
  static constexpr double pileup_rate_hz = 3e6;               // per telescope
  static constexpr double gamma_rate_hz = 10e3;               // "mixed": gammas among L1s
  static constexpr std::int64_t gamma_max_dt_ps = TriggerSignals::gamma_max_dt_ps;
  static constexpr double gamma_second_cell_fraction = 0.1;   // showers on 2 adjacent cells
  static constexpr std::int64_t gamma_min_gap_ps = 300'000;   // showers never overlap
  static constexpr std::int64_t gamma_mean_extra_gap_ps = 700'000;  // random part of the gap
  static constexpr std::int64_t start_ps = 1'000'000;         // quiet lead-in
  static constexpr std::int64_t drain_ps = 2'000'000;         // quiet tail after the last L1
  static constexpr double default_az_deg = 0.0;
  // "mixed": mean time between slow-control events, and how long a temporary one lasts.
  static constexpr std::int64_t control_mean_interval_ps = 500'000'000;  // 0.5 ms
  static constexpr std::int64_t valid_drop_ps = 5'000'000;
  static constexpr std::int64_t mode_change_ps = 20'000'000;
};

// One L1 trigger of one telescope: the L1 pulse [t_ps, t_ps + width_ps) and the pulse of the
// macrocells in `mc`, [t_ps + mc_offset_ps, t_ps + mc_offset_ps + width_ps).
struct L1Trigger {
  std::int64_t t_ps = 0;
  Pattern mc;
  std::int64_t mc_offset_ps = 0;
  std::int64_t width_ps = StimulusDefaults::pulse_width_ps;
  std::int64_t id = 0;  // unique within the stimulus (both telescopes)
};

// The slow-control registers and mode, as the board's inputs show them: every held field of
// the core's port list (topo/board_interface.def; the Az strobe comes from the writes).
struct ControlState {
#define TOPO_CONTROL(port, field, type, width, format, doc) type field{};
#include "topo/board_interface.def"

  // A valid Az (0) from the start, so that the board decides; every other field 0.
  ControlState() { az_valid = true; }
};

// A line of one telescope forced high or low for a while, over what the triggers put on it:
// a stuck or dead channel, or (short, high) a glitch.
struct LineFault {
  static constexpr int l1_line = -1;  // `line` of the L1 trigger line; 0..18 are macrocells
  TelescopeId telescope = TelescopeId::m1;
  int line = l1_line;
  bool level = true;        // forced value
  std::int64_t from_ps = 0;  // [from_ps, to_ps)
  std::int64_t to_ps = 0;
};

struct ControlChange {
  std::int64_t t_ps = 0;  // the state holds from t_ps (inclusive) to the next change
  ControlState state;
};

struct ResetPulse {
  std::int64_t t_ps = 0;
  std::int64_t width_ps = 0;
};

// A shower seen by both telescopes: the ids of its two L1 triggers.
struct GammaEvent {
  std::int64_t m1_id = 0;
  std::int64_t m2_id = 0;
};

struct Stimulus {
  std::string scenario;
  std::array<std::vector<L1Trigger>, 2> triggers;  // by TelescopeId; sorted by t_ps
  ControlState initial;                            // before the first change
  std::vector<ControlChange> controls;             // sorted by t_ps
  std::vector<ResetPulse> resets;                  // sorted by t_ps
  std::vector<GammaEvent> gammas;
  std::vector<std::int64_t> az_writes;             // Az register writes (strobes), sorted
  std::vector<LineFault> faults;                   // sorted by from_ps
  // When set, a line that changes exactly at a clock edge is sampled before or after the
  // change at random (this seed): the synchronizer's first flop may resolve either way.
  std::optional<std::uint64_t> edge_resolution_seed;
  std::int64_t end_ps = 0;  // the run covers [0, end_ps)

  const std::vector<L1Trigger>& of(TelescopeId t) const {
    return triggers[static_cast<std::size_t>(t)];
  }
  // Adds a trigger with a fresh id and returns the id.
  std::int64_t add(TelescopeId t, L1Trigger trigger);
  // Sorts everything by time and checks it (positive widths, unique ids, end_ps after every
  // pulse start, delays within max_delay_cycles of TimingContract, mode within 2 bits); throws
  // std::invalid_argument naming the problem. Builds the id index.
  void finalize();
  // Position of a trigger in of(t), by id (after finalize).
  std::optional<std::size_t> index_of(TelescopeId t, std::int64_t id) const;

 private:
  std::int64_t next_id_ = 0;
  std::array<std::unordered_map<std::int64_t, std::size_t>, 2> index_;
};

struct ScenarioConfig {
  std::string scenario = "mixed";  // a name in scenarios()
  std::int64_t events = 1000;      // see the header comment
  std::uint64_t seed = 1;
  std::optional<double> l1_rate_m1_hz;  // default per scenario (reduced DT; pile-up 3 MHz)
  std::optional<double> l1_rate_m2_hz;
  double gamma_rate_hz = StimulusDefaults::gamma_rate_hz;  // "mixed" only
  // Width of every L1 pulse and of its macrocell pulse (see the header comment); > 0.
  std::int64_t pulse_width_ps = StimulusDefaults::pulse_width_ps;
  // Fixed pointing Az. When given it is never changed; when absent the default is used and
  // "mixed" changes it from time to time.
  std::optional<double> az_deg;
  // When set, a toy shower's MAGIC-II pattern is redrawn, if the Az table of the pointing at
  // its time does not accept it, from what that table accepts for one of its MAGIC-I
  // macrocells (always the same or a neighbouring macrocell): the tables were made from
  // simulated showers, so showers land on them. Without it the toy picks the same or any
  // neighbouring macrocell.
  const Tables* shower_tables = nullptr;
};

// One scenario: its name (topo-cosim --scenario), a line on what it is, and its builder (an
// unfinalized stimulus; generate_stimulus() checks the figures and finalizes it).
struct Scenario {
  const char* name;
  const char* summary;
  Stimulus (*build)(const ScenarioConfig&, const Geometry&, const CycleTiming&);
};

// Every scenario, in the order of the help text; nullptr for an unknown name.
const std::vector<Scenario>& scenarios();
const Scenario* find_scenario(const std::string& name);
// Their names, and the same as "a, b, c" for messages.
const std::vector<std::string>& scenario_names();
std::string scenario_list();

// Builds and finalizes a scenario; throws std::invalid_argument for an unknown scenario or
// nonsensical figures (events < 1, rates <= 0, pulse_width_ps <= 0). The timing is needed by
// "edges" and the faults only, whose cases are placed relative to the clock period.
Stimulus generate_stimulus(const ScenarioConfig& config, const Geometry& geometry,
                           const CycleTiming& timing);

// The largest input delay, of one telescope or of either, that the stimulus sets at any time.
unsigned largest_delay(const Stimulus& stimulus, TelescopeId telescope);
unsigned largest_delay(const Stimulus& stimulus);
// Sets one telescope's input delay for the whole run (initially and at every control change).
void fix_delay(Stimulus& stimulus, TelescopeId telescope, unsigned delay);
// For a delay above the largest one in contract at this clock (CycleTiming::
// max_contract_delay_cycles): "<subject> is out of contract at <f> MHz: ...", naming the limit
// and what the board does; nothing for a delay in contract. A delay out of contract is legal for
// the register, so the tools warn rather than refuse it.
std::optional<std::string> delay_contract_warning(const std::string& subject, unsigned delay,
                                                  const CycleTiming& timing);
// The same for the largest delay of each telescope that a stimulus sets (its subject names the
// scenario), for the telescopes whose delay is not in `fixed`.
std::vector<std::string> stimulus_delay_warnings(const Stimulus& stimulus,
                                                 const CycleTiming& timing,
                                                 std::vector<TelescopeId> fixed = {});

}  // namespace topo

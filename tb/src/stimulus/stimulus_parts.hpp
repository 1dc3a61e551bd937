// The stimulus generators' shared pieces (private to tb/src/stimulus/): the named random
// streams, the small random draws, and what each file gives the scenario table (scenarios.cpp).
#pragma once

#include <cstdint>
#include <random>
#include <string>

#include "topo/tables.hpp"
#include "topo/timing_contract.hpp"
#include "topo_tb/stimulus.hpp"

namespace topo::stimulus_parts {

using Rng = std::mt19937_64;

// The random streams of the generators, one per random process, so that a longer run extends a
// shorter one and a process can change without moving the others: std::mt19937_64 seeded with
// (seed's low 32 bits, its high 32 bits, stream). Not a stream: the sampler's resolution of
// edges that fall on a clock edge ("edge-aligned") is seeded with the seed itself
// (Stimulus::edge_resolution_seed).
enum class RngStream : std::uint32_t {
  m1_accidentals = 1,  // MAGIC-I accidental L1s: times and patterns
  m2_accidentals = 2,  // MAGIC-II's
  showers = 3,         // toy showers: times, cells, MAGIC-II's time offset
  control_events = 4,  // "mixed": the slow-control changes
  shower_redraw = 5,   // ScenarioConfig::shower_tables: MAGIC-II patterns redrawn from a table
  edge_cases = 6,      // "edges": the macrocells of each case (5 until it got a stream of its own)
  glitches = 7,        // "glitches": their times, lines and widths
};

Rng stream(std::uint64_t seed, RngStream process);
std::int64_t exponential_ps(Rng& rng, double mean_ps);
bool chance(Rng& rng, double p);
int uniform_cell(Rng& rng);
int random_neighbour(Rng& rng, const Geometry& g, int cell);
Pattern cell_pattern(int cell);
// Throws std::invalid_argument(message) unless ok.
void require(bool ok, const std::string& message);

// random_processes.cpp: traffic of accidental L1s and toy showers, with the base controls and
// an end a drain after the last L1.
struct TrafficPlan {
  bool pileup = false;        // the pile-up rates by default, and no L1 busy
  bool showers = false;       // showers among the accidentals, at ScenarioConfig::gamma_rate_hz
  bool count_gammas = false;  // showers alone at a fixed rate; events counts them
};
Stimulus traffic(const ScenarioConfig& cfg, const Geometry& g, const TrafficPlan& plan);
// The scenario's controls before any change: its Az, valid, the Az tables.
ControlState base_control(const ScenarioConfig& cfg);
std::int64_t last_trigger_ps(const Stimulus& s);
// "mixed": now and then the Az moves, az_valid drops or the mode changes for a while.
void add_control_events(Stimulus& s, const ScenarioConfig& cfg, std::int64_t until_ps);
// See ScenarioConfig::shower_tables.
void follow_tables(Stimulus& s, const Tables& tables, std::uint64_t seed);

// edge_cases.cpp: the "edges" sweep.
Stimulus edges(const ScenarioConfig& cfg, const Geometry& g, const CycleTiming& tm);

// faults.cpp: what each fault scenario puts on top of the mixed traffic.
void add_stuck_macrocell(Stimulus& s, const ScenarioConfig& cfg, const CycleTiming& tm);
void add_l1_faults(Stimulus& s, const ScenarioConfig& cfg, const CycleTiming& tm);
void add_az_outage(Stimulus& s, const ScenarioConfig& cfg, const CycleTiming& tm);
void add_glitches(Stimulus& s, const ScenarioConfig& cfg, const CycleTiming& tm);
void align_edges(Stimulus& s, const ScenarioConfig& cfg, const CycleTiming& tm);

}  // namespace topo::stimulus_parts

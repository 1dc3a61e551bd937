// Selection tables derived from gamma-ray events, as the paper did (Sec. 3): the events are
// counted per Az bin and (MAGIC-I, MAGIC-II) macrocell pair into a hit map, hit maps of shards
// are summed, and per bin the pairs that hold the most gammas are kept until a target fraction
// of the bin's gammas is kept.
//
// Hit-map file format (text, one record per line, '#' starts a comment line):
//
//   topo-hitmap 1
//   bins <n> <label> ... <label>                   the Az bins, in order (e.g. 19-49)
//   bin <label> <events 1-1> <weight 1-1> <events multi> <weight multi>
//   pair <label> <m1> <m2> <events> <weight> <multi weight>
//
// "1-1" events fired exactly one macrocell in each camera; "multi" events fired more in at
// least one camera, and their weight is shared equally among their (m1, m2) pairs. Only pairs
// with something in them are listed. Weights are written in the shortest form that reads back
// as the same number to the bit.
#pragma once

#include <array>
#include <cstdint>
#include <istream>
#include <stdexcept>
#include <string>
#include <vector>

#include "topo/event_file.hpp"
#include "topo/tables.hpp"

namespace topo::derive {

// What one Az bin holds.
struct BinCounts {
  std::array<std::array<std::int64_t, n_macrocells>, n_macrocells> events{};  // 1-1, per pair
  std::array<std::array<double, n_macrocells>, n_macrocells> weight{};        // 1-1, per pair
  std::array<std::array<double, n_macrocells>, n_macrocells> multi_weight{};  // shared
  std::int64_t one_events = 0, multi_events = 0;
  double one_weight = 0, multi_weight_total = 0;
};

struct HitMap {
  std::vector<std::string> bin_labels;  // those of the Az bins the events were binned with
  std::vector<BinCounts> bins;          // same order

  static HitMap empty_for(const AzBins& az_bins);
};

// A problem in an input file, as "<file>:<line>: <what>" (line 0: the file as a whole).
class InputError : public std::runtime_error {
 public:
  InputError(const std::string& file, long line, const std::string& message);
};

// Adds one event; `name` and the event's line name it in errors (an event without a valid
// Az or with no macrocell in a camera cannot be placed).
void add_event(HitMap& map, const AzBins& az_bins, const chain::RecordedEvent& event,
               double weight, const std::string& name);

// Reads gamma events: the topo-filter event format with an optional fifth field, the event's
// weight (finite and >= 0; 1 when absent).
HitMap read_events(std::istream& in, const std::string& name, const AzBins& az_bins);

// Reads and writes hit-map files.
HitMap read_hitmap(std::istream& in, const std::string& name);
std::string hitmap_text(const HitMap& map, const std::vector<std::string>& comments);

// True when the text's first line that is no comment starts a hit map ("topo-hitmap").
bool is_hitmap(const std::string& text);

// The sum of the maps (all with the same bins, else InputError naming the first that
// differs). Every cell is summed in ascending order of its values, so the result is the same
// to the bit in whatever order the maps come.
HitMap merge(const std::vector<HitMap>& maps, const std::vector<std::string>& names);

// The paper's rule.
struct Rule {
  double efficiency = 0.99;    // fraction of a bin's gamma weight to keep, in (0, 1]
  bool include_multi = false;  // also count the events with more than one macrocell
  // The target's base: false = all the bin's gammas (the paper's rule), true = only those on
  // same-or-neighbouring pairs, the ones a table can select (the paper found no others).
  bool target_ring_only = false;
};

// One bin's derived row set.
struct DerivedBin {
  SelectionTable table;
  std::int64_t events = 0;     // events counted (1-1, plus multi with include_multi)
  double weight = 0;           // their weight
  double kept = 0;             // fraction of the weight on selected pairs
  double outside_ring = 0;     // fraction on pairs that are neither the same nor neighbours
};

// Per bin, the same-or-neighbouring pairs ordered by weight, largest first, are kept until
// their weight reaches `efficiency` of the bin's whole weight (pairs outside the ring count in
// the whole but can never be selected: the table format allows only same or neighbouring
// macrocells; with target_ring_only they do not count in the target either). Tie rule: pairs of equal weight are kept or dropped together, so that when the
// target is reached within a group of equal weight the whole group is kept; the result never
// depends on how the macrocells are numbered. Pairs of zero weight are never kept. Throws
// InputError (naming `name`, line 0) for a bin without gamma weight.
std::vector<DerivedBin> derive(const HitMap& map, const Geometry& geometry, const Rule& rule,
                               const std::string& name);

// selection.txt of the derived bins: `header` (comment lines, without '#') first, then one
// line per bin and MAGIC-I macrocell in the project's format.
std::string selection_text(const std::vector<DerivedBin>& bins, const AzBins& az_bins,
                           const std::vector<std::string>& header);

// Percentage of the 1-1 gammas with MAGIC-I macrocell m1 that fired each MAGIC-II macrocell,
// in bin `bin` (-1: all bins together): the paper's Fig. 5.
std::array<double, n_macrocells> row_percentages(const HitMap& map, int m1, int bin);

}  // namespace topo::derive

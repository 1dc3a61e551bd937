// The seeded sample of the mutation run (topo-mutants --sample N --seed S). Each mutant gets a
// score, a hash of the seed and of what the mutant is (module, clock, kind, signal, change; not
// its id, which moves whenever the netlist does), and each stratum gives its smallest scores.
// A mutant's score depends on nothing else, so that a change to the list (a new output, a
// generator change) redraws only the mutants it touches: a changed, added or removed entry
// enters or leaves the sample, and at most one other entry at the edge of its stratum with it.
#pragma once

#include <algorithm>
#include <cstdint>
#include <map>
#include <string>
#include <tuple>
#include <vector>

#include "topo_tb/checksum.hpp"  // Fnv1a64

namespace topo::tb {

struct DrawEntry {
  std::string stratum;  // the sample is drawn in equal parts from each stratum
  std::string key;      // what the mutant is, without its id
};

// FNV-1a 64 of the seed's eight bytes and the key, then SplitMix64's finaliser (FNV alone keeps
// the low bits of similar keys close).
inline std::uint64_t draw_score(std::uint64_t seed, const std::string& key) {
  Fnv1a64 fnv;
  fnv.add(seed);
  for (const char c : key) fnv.add(static_cast<unsigned char>(c), 1);
  std::uint64_t h = fnv.value();
  h ^= h >> 30;
  h *= 0xbf58476d1ce4e5b9ull;
  h ^= h >> 27;
  h *= 0x94d049bb133111ebull;
  h ^= h >> 31;
  return h;
}

// The indices of the drawn entries, ascending: `n` in all, in equal parts from the strata
// (a stratum with fewer entries gives all of them, the others share what it leaves; strata in
// name order), each part the stratum's smallest scores. Entries with the same key (two mutants
// the list names alike) are told apart by their order among themselves. n <= 0: every entry.
inline std::vector<std::size_t> draw_sample(const std::vector<DrawEntry>& entries, std::int64_t n,
                                            std::uint64_t seed) {
  std::vector<std::size_t> chosen;
  if (n <= 0) {
    for (std::size_t i = 0; i < entries.size(); ++i) chosen.push_back(i);
    return chosen;
  }
  std::map<std::string, std::vector<std::pair<std::uint64_t, std::size_t>>> strata;
  std::map<std::string, int> seen;  // occurrences of each key so far
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const DrawEntry& e = entries[i];
    const int occurrence = seen[e.stratum + '\n' + e.key]++;
    strata[e.stratum].push_back(
        {draw_score(seed, e.key + '\n' + std::to_string(occurrence)), i});
  }
  std::int64_t left = n;
  std::int64_t remaining = static_cast<std::int64_t>(strata.size());
  for (auto& [name, scored] : strata) {
    const std::int64_t want = std::min<std::int64_t>(static_cast<std::int64_t>(scored.size()),
                                                     (left + remaining - 1) / remaining);
    std::sort(scored.begin(), scored.end());
    for (std::int64_t k = 0; k < want; ++k) chosen.push_back(scored[static_cast<std::size_t>(k)].second);
    left -= want;
    --remaining;
  }
  std::sort(chosen.begin(), chosen.end());
  return chosen;
}

}  // namespace topo::tb

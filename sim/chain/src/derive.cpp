#include "topo/derive.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <map>
#include <sstream>

namespace topo::derive {

namespace {

constexpr const char* magic = "topo-hitmap";
constexpr int format_version = 1;

std::vector<int> cells_of(chain::Mask mask) {
  std::vector<int> cells;
  for (int i = 0; i < n_macrocells; ++i)
    if (mask >> i & 1u) cells.push_back(i);
  return cells;
}

// The shortest text that reads back as exactly v.
std::string number_text(double v) {
  char text[32];
  for (int digits = 15; digits <= 17; ++digits) {
    std::snprintf(text, sizeof text, "%.*g", digits, v);
    if (std::strtod(text, nullptr) == v) break;
  }
  return text;
}

// Calls f(m1, m2) for every pair of the 19 x 19.
void for_pairs(const std::function<void(int, int)>& f) {
  for (int m1 = 0; m1 < n_macrocells; ++m1)
    for (int m2 = 0; m2 < n_macrocells; ++m2) f(m1, m2);
}

}  // namespace

InputError::InputError(const std::string& file, long line, const std::string& message)
    : std::runtime_error(file + ":" + std::to_string(line) + ": " + message) {}

HitMap HitMap::empty_for(const AzBins& az_bins) {
  HitMap map;
  for (const AzBin& bin : az_bins.bins) map.bin_labels.push_back(bin.label());
  map.bins.resize(az_bins.bins.size());
  return map;
}

void add_event(HitMap& map, const AzBins& az_bins, const chain::RecordedEvent& event,
               double weight, const std::string& name) {
  const int bin = az_bins.bin_of(event.az_deg);
  if (bin < 0) throw InputError(name, event.line, "event " + event.id + " has no valid Az");
  if (event.m1 == 0 || event.m2 == 0)
    throw InputError(name, event.line, "event " + event.id + " fired no macrocell in " +
                                           (event.m1 == 0 ? "MAGIC-I" : "MAGIC-II"));
  BinCounts& counts = map.bins.at(static_cast<std::size_t>(bin));
  const std::vector<int> c1 = cells_of(event.m1), c2 = cells_of(event.m2);
  if (c1.size() == 1 && c2.size() == 1) {
    ++counts.events[c1[0]][c2[0]];
    counts.weight[c1[0]][c2[0]] += weight;
    ++counts.one_events;
    counts.one_weight += weight;
    return;
  }
  const double share = weight / static_cast<double>(c1.size() * c2.size());
  for (int a : c1)
    for (int b : c2) counts.multi_weight[a][b] += share;
  ++counts.multi_events;
  counts.multi_weight_total += weight;
}

HitMap read_events(std::istream& in, const std::string& name, const AzBins& az_bins) {
  const chain::EventFile file = chain::read_events(in, name, false, {}, true);
  HitMap map = HitMap::empty_for(az_bins);
  for (const chain::RecordedEvent& e : file.events) add_event(map, az_bins, e, e.weight, name);
  return map;
}

// ---------------------------------------------------------------------------------------------
// Hit-map files

bool is_hitmap(const std::string& text) {
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    const std::size_t start = line.find_first_not_of(" \t\r");
    if (start == std::string::npos || line[start] == '#') continue;
    return line.compare(start, std::string(magic).size(), magic) == 0;
  }
  return false;
}

std::string hitmap_text(const HitMap& map, const std::vector<std::string>& comments) {
  std::ostringstream out;
  out << "# topo-derive hit map: gamma events per Az bin and (MAGIC-I, MAGIC-II) macrocell pair\n"
      << "# (format: sim/chain/include/topo/derive.hpp).\n";
  for (const std::string& c : comments) out << "# " << c << "\n";
  out << magic << " " << format_version << "\nbins " << map.bin_labels.size();
  for (const std::string& label : map.bin_labels) out << " " << label;
  out << "\n";
  for (std::size_t b = 0; b < map.bins.size(); ++b) {
    const BinCounts& c = map.bins[b];
    const std::string& label = map.bin_labels[b];
    out << "bin " << label << " " << c.one_events << " " << number_text(c.one_weight) << " "
        << c.multi_events << " " << number_text(c.multi_weight_total) << "\n";
    for_pairs([&](int m1, int m2) {
      if (c.events[m1][m2] == 0 && c.weight[m1][m2] == 0 && c.multi_weight[m1][m2] == 0) return;
      out << "pair " << label << " " << m1 << " " << m2 << " " << c.events[m1][m2] << " "
          << number_text(c.weight[m1][m2]) << " " << number_text(c.multi_weight[m1][m2]) << "\n";
    });
  }
  return out.str();
}

namespace {

// Reads one hit-map file line by line; each problem names the file and the line.
class HitmapReader {
 public:
  explicit HitmapReader(const std::string& name) : name_(name) {}

  HitMap read(std::istream& in) {
    std::string text;
    for (long number = 1; std::getline(in, text); ++number) {
      line_ = number;
      std::istringstream words(text);
      std::string keyword;
      if (!(words >> keyword) || keyword[0] == '#') continue;
      record(keyword, words);
    }
    if (!header_seen_) fail(0, "not a hit map (no '" + std::string(magic) + "' line)");
    if (map_.bin_labels.empty()) fail(0, "no 'bins' line");
    return map_;
  }

 private:
  [[noreturn]] void fail(long line, const std::string& what) const {
    throw InputError(name_, line, what);
  }
  [[noreturn]] void fail(const std::string& what) const { fail(line_, what); }

  template <class T>
  T value(std::istringstream& words, const char* what) {
    T v{};
    if (!(words >> v)) fail(std::string("expected ") + what);
    return v;
  }

  double weight(std::istringstream& words) {
    const double w = value<double>(words, "a weight");
    if (!std::isfinite(w) || w < 0) fail("weight " + number_text(w) + " is not finite and >= 0");
    return w;
  }

  std::int64_t count(std::istringstream& words) {
    const auto n = value<std::int64_t>(words, "an event count");
    if (n < 0) fail("event count " + std::to_string(n) + " is negative");
    return n;
  }

  int cell(std::istringstream& words) {
    const int m = value<int>(words, "a macrocell number");
    if (m < 0 || m >= n_macrocells) fail("macrocell " + std::to_string(m) + " is not in 0-18");
    return m;
  }

  BinCounts& bin(std::istringstream& words) {
    const auto label = value<std::string>(words, "an Az bin label");
    const auto at = std::find(map_.bin_labels.begin(), map_.bin_labels.end(), label);
    if (at == map_.bin_labels.end()) fail("Az bin '" + label + "' is not in the 'bins' line");
    return map_.bins[static_cast<std::size_t>(at - map_.bin_labels.begin())];
  }

  void record(const std::string& keyword, std::istringstream& words) {
    if (keyword == magic) return header(words);
    if (!header_seen_) fail("expected '" + std::string(magic) + " 1' first");
    if (keyword == "bins") return bins(words);
    if (map_.bin_labels.empty()) fail("expected the 'bins' line before '" + keyword + "'");
    if (keyword == "bin") return bin_totals(words);
    if (keyword == "pair") return pair(words);
    fail("unknown record '" + keyword + "'");
  }

  void header(std::istringstream& words) {
    if (header_seen_) fail("a second '" + std::string(magic) + "' line");
    if (value<int>(words, "the format version") != format_version)
      fail("unknown format version (this tool reads version 1)");
    header_seen_ = true;
    finish(words);
  }

  void bins(std::istringstream& words) {
    if (!map_.bin_labels.empty()) fail("a second 'bins' line");
    const int n = value<int>(words, "the number of bins");
    if (n < 1 || n > 360) fail("number of bins " + std::to_string(n) + " is not in 1-360");
    for (int i = 0; i < n; ++i) map_.bin_labels.push_back(value<std::string>(words, "a label"));
    map_.bins.resize(map_.bin_labels.size());
    finish(words);
  }

  void bin_totals(std::istringstream& words) {
    BinCounts& c = bin(words);
    c.one_events = count(words);
    c.one_weight = weight(words);
    c.multi_events = count(words);
    c.multi_weight_total = weight(words);
    finish(words);
  }

  void pair(std::istringstream& words) {
    BinCounts& c = bin(words);
    const int m1 = cell(words), m2 = cell(words);
    c.events[m1][m2] = count(words);
    c.weight[m1][m2] = weight(words);
    c.multi_weight[m1][m2] = weight(words);
    finish(words);
  }

  void finish(std::istringstream& words) {
    std::string extra;
    if (words >> extra) fail("unexpected '" + extra + "' at the end of the line");
  }

  std::string name_;
  long line_ = 0;
  bool header_seen_ = false;
  HitMap map_;
};

}  // namespace

HitMap read_hitmap(std::istream& in, const std::string& name) {
  return HitmapReader(name).read(in);
}

// ---------------------------------------------------------------------------------------------
// Merging

namespace {

// The sum of the values, smallest first: the same whatever their order.
double ordered_sum(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  double sum = 0;
  for (double v : values) sum += v;
  return sum;
}

// One double of bin b summed over the maps in a fixed order.
double sum_over(const std::vector<HitMap>& maps, std::size_t b,
                const std::function<double(const BinCounts&)>& value) {
  std::vector<double> values;
  for (const HitMap& map : maps) values.push_back(value(map.bins[b]));
  return ordered_sum(std::move(values));
}

BinCounts merged_bin(const std::vector<HitMap>& maps, std::size_t b) {
  BinCounts out;
  out.one_weight = sum_over(maps, b, [](const BinCounts& c) { return c.one_weight; });
  out.multi_weight_total =
      sum_over(maps, b, [](const BinCounts& c) { return c.multi_weight_total; });
  for_pairs([&](int m1, int m2) {
    out.weight[m1][m2] = sum_over(maps, b, [&](const BinCounts& c) { return c.weight[m1][m2]; });
    out.multi_weight[m1][m2] =
        sum_over(maps, b, [&](const BinCounts& c) { return c.multi_weight[m1][m2]; });
  });
  for (const HitMap& map : maps) {  // integers: exact in any order
    const BinCounts& c = map.bins[b];
    out.one_events += c.one_events;
    out.multi_events += c.multi_events;
    for_pairs([&](int m1, int m2) { out.events[m1][m2] += c.events[m1][m2]; });
  }
  return out;
}

}  // namespace

HitMap merge(const std::vector<HitMap>& maps, const std::vector<std::string>& names) {
  if (maps.empty()) throw std::invalid_argument("merge: no hit maps");
  for (std::size_t i = 1; i < maps.size(); ++i)
    if (maps[i].bin_labels != maps[0].bin_labels)
      throw InputError(names.at(i), 0, "its Az bins differ from those of " + names.at(0));
  HitMap out;
  out.bin_labels = maps[0].bin_labels;
  for (std::size_t b = 0; b < out.bin_labels.size(); ++b) out.bins.push_back(merged_bin(maps, b));
  return out;
}

// ---------------------------------------------------------------------------------------------
// The rule

namespace {

struct Candidate {
  double weight = 0;
  int m1 = 0, m2 = 0;
};

// The same-or-neighbouring pairs with weight, largest first.
std::vector<Candidate> candidates(const BinCounts& c, const Geometry& geometry, bool multi) {
  std::vector<Candidate> list;
  for_pairs([&](int m1, int m2) {
    const double w = c.weight[m1][m2] + (multi ? c.multi_weight[m1][m2] : 0.0);
    if (w > 0 && geometry.neighbourhood(m1).test(m2)) list.push_back({w, m1, m2});
  });
  std::stable_sort(list.begin(), list.end(),
                   [](const Candidate& a, const Candidate& b) { return a.weight > b.weight; });
  return list;
}

DerivedBin derive_bin(const BinCounts& c, const Geometry& geometry, const Rule& rule) {
  DerivedBin out;
  out.events = c.one_events + (rule.include_multi ? c.multi_events : 0);
  out.weight = c.one_weight + (rule.include_multi ? c.multi_weight_total : 0.0);
  const std::vector<Candidate> list = candidates(c, geometry, rule.include_multi);
  double ring_weight = 0, kept = 0;
  for (const Candidate& p : list) ring_weight += p.weight;
  const double target = rule.efficiency * (rule.target_ring_only ? ring_weight : out.weight);
  for (std::size_t i = 0; i < list.size(); ++i) {
    // A group of equal weight is taken whole once its first member is taken.
    const bool same_group = i > 0 && list[i].weight == list[i - 1].weight;
    if (kept >= target && !same_group) break;
    out.table.rows[list[i].m1].set(list[i].m2);
    kept += list[i].weight;
  }
  out.kept = kept / out.weight;
  out.outside_ring = std::max(0.0, 1.0 - ring_weight / out.weight);
  return out;
}

}  // namespace

std::vector<DerivedBin> derive(const HitMap& map, const Geometry& geometry, const Rule& rule,
                               const std::string& name) {
  if (!(rule.efficiency > 0 && rule.efficiency <= 1))
    throw std::invalid_argument("the efficiency must be in (0, 1]");
  std::vector<DerivedBin> bins;
  for (std::size_t b = 0; b < map.bins.size(); ++b) {
    const BinCounts& c = map.bins[b];
    const double weight = c.one_weight + (rule.include_multi ? c.multi_weight_total : 0.0);
    if (!(weight > 0))
      throw InputError(name, 0, "Az bin " + map.bin_labels[b] + " has no gamma events" +
                                    (rule.include_multi ? "" : " with one macrocell per camera"));
    bins.push_back(derive_bin(c, geometry, rule));
  }
  return bins;
}

std::string selection_text(const std::vector<DerivedBin>& bins, const AzBins& az_bins,
                           const std::vector<std::string>& header) {
  std::ostringstream out;
  for (const std::string& line : header) out << (line.empty() ? "#" : "# " + line) << "\n";
  for (std::size_t b = 0; b < bins.size(); ++b) {
    out << "\n";
    for (int m1 = 0; m1 < n_macrocells; ++m1) {
      char head[32];
      std::snprintf(head, sizeof head, "%-8s %2d :", az_bins.bins.at(b).label().c_str(), m1);
      std::string list;
      for (int m2 = 0; m2 < n_macrocells; ++m2)
        if (bins[b].table.selected(m1, m2)) list += (list.empty() ? " " : ", ") + std::to_string(m2);
      out << head << (list.empty() ? " -" : list) << "\n";
    }
  }
  return out.str();
}

std::array<double, n_macrocells> row_percentages(const HitMap& map, int m1, int bin) {
  std::array<double, n_macrocells> weight{};
  double total = 0;
  for (std::size_t b = 0; b < map.bins.size(); ++b) {
    if (bin >= 0 && static_cast<std::size_t>(bin) != b) continue;
    for (int m2 = 0; m2 < n_macrocells; ++m2) {
      weight[static_cast<std::size_t>(m2)] += map.bins[b].weight[m1][m2];
      total += map.bins[b].weight[m1][m2];
    }
  }
  for (double& w : weight) w = total > 0 ? 100 * w / total : 0;
  return weight;
}

}  // namespace topo::derive

// topo::derive: the paper's rule on synthetic hit maps with known answers, the tie rule, hit-map
// files, merging in any order, and the errors on bad input.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <sstream>

#include "topo/derive.hpp"

namespace {

using namespace topo::derive;

const topo::Tables& project() {
  static const topo::Tables tables = topo::load_tables(topo::TableFiles::project_defaults());
  return tables;
}

// A map over the project's bins with every bin holding one 1-1 event on (0, 0), so that no bin
// is empty; tests then fill bin 0.
HitMap base_map() {
  HitMap map = HitMap::empty_for(project().az_bins);
  for (BinCounts& c : map.bins) {
    c.events[0][0] = 1;
    c.weight[0][0] = 1;
    c.one_events = 1;
    c.one_weight = 1;
  }
  return map;
}

void put(HitMap& map, int m1, int m2, double weight) {
  BinCounts& c = map.bins[0];
  c.one_weight += weight - c.weight[m1][m2];
  c.weight[m1][m2] = weight;
  c.events[m1][m2] = 1;
  c.one_events = 1;
}

// Bin 0 with the given weights on pairs of macrocell 0's row (0 and its neighbours 1-6).
HitMap row0(const std::vector<double>& weights) {
  HitMap map = base_map();
  map.bins[0] = BinCounts{};
  for (std::size_t i = 0; i < weights.size(); ++i) put(map, 0, static_cast<int>(i), weights[i]);
  return map;
}

topo::Pattern kept_row0(const HitMap& map, double efficiency) {
  const auto bins = derive(map, project().geometry, {efficiency, false, false}, "map");
  return bins[0].table.rows[0];
}

topo::Pattern cells(std::initializer_list<int> ids) {
  topo::Pattern p;
  for (int i : ids) p.set(i);
  return p;
}

TEST(Derive, KeepsTheLargestPairsUntilTheTarget) {
  const HitMap map = row0({50, 30, 15, 4, 1});  // total 100
  EXPECT_EQ(kept_row0(map, 0.99), cells({0, 1, 2, 3}));  // 50+30+15+4 = 99
  EXPECT_EQ(kept_row0(map, 0.95), cells({0, 1, 2}));
  EXPECT_EQ(kept_row0(map, 0.951), cells({0, 1, 2, 3}));
  EXPECT_EQ(kept_row0(map, 1.0), cells({0, 1, 2, 3, 4}));
  EXPECT_EQ(kept_row0(map, 0.1), cells({0}));
  const auto bins = derive(map, project().geometry, {0.95, false, false}, "map");
  EXPECT_DOUBLE_EQ(bins[0].kept, 0.95);
  EXPECT_EQ(bins[0].table.combinations(), 3);
  EXPECT_EQ(bins[1].table.combinations(), 1);  // the other bins: (0, 0) alone
}

TEST(Derive, EqualWeightsAreKeptOrDroppedTogether) {
  // 50, then 25 and 25 tied: a target reached inside the tie keeps both.
  const HitMap map = row0({50, 25, 25});
  EXPECT_EQ(kept_row0(map, 0.6), cells({0, 1, 2}));
  EXPECT_EQ(kept_row0(map, 0.5), cells({0}));  // reached before the tie: it is not entered
  // The same with the tied pairs on other cells: the numbering does not matter.
  HitMap other = row0({50});
  put(other, 0, 4, 25);
  put(other, 0, 6, 25);
  EXPECT_EQ(kept_row0(other, 0.6), cells({0, 4, 6}));
}

TEST(Derive, NeverKeepsEmptyOrNonNeighbouringPairs) {
  HitMap map = row0({90});
  put(map, 0, 12, 10);  // 12 is no neighbour of 0
  EXPECT_EQ(kept_row0(map, 1.0), cells({0}));
  const auto all = derive(map, project().geometry, {1.0, false, false}, "map");
  EXPECT_DOUBLE_EQ(all[0].kept, 0.9);
  EXPECT_DOUBLE_EQ(all[0].outside_ring, 0.1);
  // With the target counting only the selectable gammas, 0.9 of 90 is reached by (0, 0).
  HitMap two = row0({80, 10});
  put(two, 0, 12, 10);
  EXPECT_EQ(kept_row0(two, 0.9), cells({0, 1}));
  const auto ring = derive(two, project().geometry, {0.85, false, true}, "map");
  EXPECT_EQ(ring[0].table.rows[0], cells({0}));
}

TEST(Derive, MultiMacrocellEventsCountOnlyWhenAsked) {
  HitMap map = HitMap::empty_for(project().az_bins);
  const topo::AzBins& bins = project().az_bins;
  for (std::size_t b = 0; b < bins.bins.size(); ++b) {
    topo::chain::RecordedEvent e;
    e.az_deg = bins.bins[b].from_deg + 0.5;
    e.m1 = 1;        // cell 0
    e.m2 = 1u << 1;  // cell 1
    add_event(map, bins, e, 3, "f");
    e.m2 = (1u << 2) | (1u << 3);  // cells 2 and 3: weight 4 shared
    add_event(map, bins, e, 4, "f");
  }
  EXPECT_EQ(map.bins[0].one_events, 1);
  EXPECT_EQ(map.bins[0].multi_events, 1);
  EXPECT_DOUBLE_EQ(map.bins[0].multi_weight[0][2], 2);
  const auto one = derive(map, project().geometry, {1.0, false, false}, "f");
  EXPECT_EQ(one[0].table.rows[0], cells({1}));
  const auto multi = derive(map, project().geometry, {1.0, true, false}, "f");
  EXPECT_EQ(multi[0].table.rows[0], cells({1, 2, 3}));
  EXPECT_EQ(multi[0].events, 2);
}

TEST(Derive, ABinWithoutEventsAndABadEfficiencyAreErrors) {
  HitMap map = base_map();
  map.bins[5] = BinCounts{};
  try {
    derive(map, project().geometry, {}, "shower.txt");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("shower.txt:0: Az bin 169-199 has no gamma events", 0),
              0u)
        << e.what();
  }
  for (double bad : {0.0, -0.5, 1.01, std::nan("")})
    EXPECT_THROW(derive(base_map(), project().geometry, {bad, false, false}, "m"),
                 std::invalid_argument);
}

TEST(Derive, SelectionTextLoadsAsTheDerivedTables) {
  const HitMap map = row0({50, 30, 15, 4, 1});
  const auto bins = derive(map, project().geometry, {}, "m");
  const std::string text = selection_text(bins, project().az_bins, {"header", "", "more"});
  EXPECT_EQ(text.rfind("# header\n#\n# more\n", 0), 0u);
  std::istringstream in(text);
  const auto tables = topo::parse_selection(in, "sel", project().geometry, project().az_bins);
  ASSERT_EQ(tables.size(), bins.size());
  for (std::size_t b = 0; b < bins.size(); ++b) EXPECT_EQ(tables[b].rows, bins[b].table.rows);
}

// A random map with weights that do not add up exactly in floating point.
HitMap random_map(std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<int> cell(0, topo::n_macrocells - 1);
  std::uniform_real_distribution<double> weight(0, 1e3);
  std::uniform_real_distribution<double> az(0, 360);
  HitMap map = HitMap::empty_for(project().az_bins);
  for (int i = 0; i < 3000; ++i) {
    topo::chain::RecordedEvent e;
    e.az_deg = az(rng);
    e.m1 = 1u << cell(rng);
    e.m2 = (1u << cell(rng)) | (i % 7 == 0 ? 1u << cell(rng) : 0u);
    add_event(map, project().az_bins, e, weight(rng) * 1e-3, "r");
  }
  return map;
}

TEST(Merge, TheSumDoesNotDependOnTheOrder) {
  std::vector<HitMap> maps;
  for (std::uint64_t s = 1; s <= 5; ++s) maps.push_back(random_map(s));
  const std::vector<std::string> names(maps.size(), "m");
  const std::string first = hitmap_text(merge(maps, names), {});
  std::vector<std::size_t> order{0, 1, 2, 3, 4};
  std::mt19937 rng(9);
  bool some_sum_order_differs = false;
  for (int trial = 0; trial < 20; ++trial) {
    std::shuffle(order.begin(), order.end(), rng);
    std::vector<HitMap> shuffled;
    for (std::size_t i : order) shuffled.push_back(maps[i]);
    EXPECT_EQ(hitmap_text(merge(shuffled, names), {}), first);
    // The naive sum in this order, for a cell: it does differ in the last bits at times.
    double naive = 0;
    for (const HitMap& m : shuffled) naive += m.bins[3].weight[4][4] + m.bins[0].one_weight;
    double reference = 0;
    for (const HitMap& m : maps) reference += m.bins[3].weight[4][4] + m.bins[0].one_weight;
    some_sum_order_differs = some_sum_order_differs || naive != reference;
  }
  EXPECT_TRUE(some_sum_order_differs) << "the test data would not catch an order-dependent sum";
}

TEST(Merge, SumsCountsAndRejectsOtherBins) {
  const HitMap a = random_map(1), b = random_map(2);
  const HitMap sum = merge({a, b}, {"a", "b"});
  EXPECT_EQ(sum.bins[2].one_events, a.bins[2].one_events + b.bins[2].one_events);
  EXPECT_EQ(sum.bins[2].events[3][4], a.bins[2].events[3][4] + b.bins[2].events[3][4]);
  EXPECT_DOUBLE_EQ(sum.bins[2].weight[3][4], a.bins[2].weight[3][4] + b.bins[2].weight[3][4]);
  HitMap other = b;
  other.bin_labels[0] = "0-49";
  EXPECT_THROW(merge({a, other}, {"a", "b"}), InputError);
}

TEST(HitmapFile, RoundTripsToTheBit) {
  const HitMap map = random_map(4);
  const std::string text = hitmap_text(map, {"a comment"});
  EXPECT_TRUE(is_hitmap(text));
  std::istringstream in(text);
  const HitMap back = read_hitmap(in, "h");
  EXPECT_EQ(hitmap_text(back, {"a comment"}), text);
  EXPECT_EQ(back.bins[7].weight, map.bins[7].weight);
}

std::string hitmap_error(const std::string& text) {
  std::istringstream in(text);
  try {
    read_hitmap(in, "h.txt");
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(HitmapFile, BadLinesNameFileAndLine) {
  const std::string head = "topo-hitmap 1\nbins 2 0-180 180-0\n";
  EXPECT_EQ(hitmap_error(""), "h.txt:0: not a hit map (no 'topo-hitmap' line)");
  EXPECT_EQ(hitmap_error("topo-hitmap 2\n").rfind("h.txt:1: unknown format version", 0), 0u);
  EXPECT_EQ(hitmap_error(head + "pair 0-180 0 19 1 1 0\n"), "h.txt:3: macrocell 19 is not in 0-18");
  EXPECT_EQ(hitmap_error(head + "# c\npair 0-180 0 1 1 -2 0\n"),
            "h.txt:4: weight -2 is not finite and >= 0");
  EXPECT_EQ(hitmap_error(head + "pair 0-180 0 1 1 nan 0\n").rfind("h.txt:3: ", 0), 0u);
  EXPECT_EQ(hitmap_error(head + "bin 90-100 1 1 0 0\n"),
            "h.txt:3: Az bin '90-100' is not in the 'bins' line");
  EXPECT_EQ(hitmap_error(head + "bin 0-180 1 1 0 0 7\n"),
            "h.txt:3: unexpected '7' at the end of the line");
  EXPECT_EQ(hitmap_error("topo-hitmap 1\npair 0-180 0 1 1 1 0\n"),
            "h.txt:2: expected the 'bins' line before 'pair'");
}

std::string events_error(const std::string& text) {
  std::istringstream in(text);
  try {
    read_events(in, "ev.txt", project().az_bins);
  } catch (const std::exception& e) {
    return e.what();
  }
  return "no error";
}

TEST(EventInput, WeightsAndBadLines) {
  std::istringstream in("# gammas\na 30 0 1 2.5\nb 30 0 1\nc 30 0,1 1 0 # two cells\n");
  const HitMap map = read_events(in, "ev.txt", project().az_bins);
  EXPECT_DOUBLE_EQ(map.bins[0].weight[0][1], 3.5);
  EXPECT_EQ(map.bins[0].events[0][1], 2);
  EXPECT_EQ(map.bins[0].multi_events, 1);
  EXPECT_EQ(events_error("a 30 0 1\nb 30 0 1 -1\n"),
            "ev.txt:2: weight '-1' is not a finite number >= 0");
  EXPECT_EQ(events_error("a 30 0 1 inf\n"), "ev.txt:1: weight 'inf' is not a finite number >= 0");
  EXPECT_EQ(events_error("a 30 0 1 1 1\n").rfind("ev.txt:1: unexpected 6th field", 0), 0u);
  EXPECT_EQ(events_error("a 30 0\n").rfind("ev.txt:1: expected 4 fields", 0), 0u);
  EXPECT_EQ(events_error("\n\na - 0 1\n"), "ev.txt:3: event a has no valid Az");
  EXPECT_EQ(events_error("a 30 0 -\n"), "ev.txt:1: event a fired no macrocell in MAGIC-II");
}

}  // namespace

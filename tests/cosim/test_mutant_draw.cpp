// The mutation run's seeded sample (topo_tb/mutant_draw.hpp): the same list and seed give the
// same draw, and a change to one entry of the list (what a netlist change does to the list)
// redraws that entry and at most one other, whatever the ids and positions of the rest.
#include <gtest/gtest.h>

#include <algorithm>
#include <iterator>
#include <set>
#include <string>
#include <vector>

#include "topo_tb/mutant_draw.hpp"

namespace topo::tb {
namespace {

// A list shaped like the run's: two strata of many entries and a small one.
std::vector<DrawEntry> a_list() {
  std::vector<DrawEntry> list;
  for (int i = 0; i < 2000; ++i)
    list.push_back({"logic", "core\t200\toperator\tsignal_" + std::to_string(i) + "_d\tand -> or"});
  for (int i = 0; i < 3000; ++i)
    list.push_back({"rom", "core\t200\trom_bit\tselection_rom[" + std::to_string(i / 19) + "]\tbit " +
                               std::to_string(i % 19) + " flipped"});
  for (int i = 0; i < 30; ++i)
    list.push_back({"board", "board\t200\tcnot0\ttopo_veto_board wire_" + std::to_string(i) + "\tmutate"});
  return list;
}

// The keys of the drawn entries.
std::set<std::string> drawn(const std::vector<DrawEntry>& list, std::int64_t n, std::uint64_t seed) {
  std::set<std::string> keys;
  for (std::size_t i : draw_sample(list, n, seed)) keys.insert(list.at(i).key);
  return keys;
}

std::size_t differing(const std::set<std::string>& a, const std::set<std::string>& b) {
  std::vector<std::string> d;
  std::set_symmetric_difference(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(d));
  return d.size();
}

TEST(MutantDraw, TheSameListAndSeedGiveTheSameDrawInEqualParts) {
  const std::vector<DrawEntry> list = a_list();
  const std::vector<std::size_t> a = draw_sample(list, 150, 1);
  EXPECT_EQ(a, draw_sample(list, 150, 1));
  ASSERT_EQ(a.size(), 150u);
  EXPECT_TRUE(std::is_sorted(a.begin(), a.end()));
  int rom = 0, logic = 0, board = 0;
  for (std::size_t i : a) {
    rom += list[i].stratum == "rom";
    logic += list[i].stratum == "logic";
    board += list[i].stratum == "board";
  }
  EXPECT_EQ(board, 30);  // all of the small stratum; the others share the rest
  EXPECT_EQ(logic, 60);
  EXPECT_EQ(rom, 60);
  EXPECT_GT(differing(drawn(list, 150, 1), drawn(list, 150, 2)), 100u) << "the seed draws";
  EXPECT_EQ(draw_sample(list, 0, 1).size(), list.size());
}

TEST(MutantDraw, AChangedEntryRedrawsOnlyItselfAndOneOther) {
  const std::vector<DrawEntry> list = a_list();
  const std::set<std::string> before = drawn(list, 150, 7);
  const std::vector<std::size_t> indices = draw_sample(list, 150, 7);
  // An entry inserted at the front (every id after it moves by one).
  std::vector<DrawEntry> inserted = list;
  inserted.insert(inserted.begin(), {"logic", "core\t200\tinversion\ta_new_output_d\t~ dropped"});
  EXPECT_LE(differing(before, drawn(inserted, 150, 7)), 2u);
  // A drawn entry and one not drawn, each changed.
  const std::size_t in = indices.front();
  std::size_t out = 0;
  while (std::binary_search(indices.begin(), indices.end(), out)) ++out;
  for (std::size_t touched : {in, out}) {
    std::vector<DrawEntry> changed = list;
    changed[touched].key += " (changed)";
    std::set<std::string> after = drawn(changed, 150, 7);
    after.erase(changed[touched].key);
    std::set<std::string> old = before;
    old.erase(list[touched].key);
    EXPECT_LE(differing(old, after), 1u) << "entry " << touched;
  }
  // An entry removed.
  std::vector<DrawEntry> removed = list;
  removed.erase(removed.begin() + static_cast<std::ptrdiff_t>(in));
  std::set<std::string> old = before;
  old.erase(list[in].key);
  EXPECT_LE(differing(old, drawn(removed, 150, 7)), 1u);
}

TEST(MutantDraw, EntriesNamedAlikeAreToldApart) {
  std::vector<DrawEntry> list(40, {"logic", "core\t100\tconstant_bit\tx_d\tbit 0 flipped"});
  const std::vector<std::size_t> a = draw_sample(list, 10, 3);
  EXPECT_EQ(std::set<std::size_t>(a.begin(), a.end()).size(), 10u);
}

}  // namespace
}  // namespace topo::tb

// The enumerated mutants of the core (hls/gen/mutants.hpp, topo-rtlgen --list-mutants,
// --mutate-id, --mutants-model): the list is complete and stable, every kind changes the core,
// and the selectable core is the core with nothing selected and each mutant with it selected,
// cycle by cycle under the netlist interpreter on random inputs.
#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <map>
#include <random>
#include <set>
#include <stdexcept>
#include <string>

#include "core200.hpp"
#include "interpret.hpp"
#include "mutants.hpp"
#include "run_tool.hpp"
#include "topo_hls/config.hpp"
#include "topo_hls/constant_bits.hpp"
#include "topo_hls/record.hpp"
#include "verilog.hpp"

using topo::hls::CoreMutant;
using topo::hls::MutantKind;
using topo::hls::Netlist;

namespace {

using topo_hls_test::core200;

const std::vector<CoreMutant>& list200() {
  static const std::vector<CoreMutant> list = topo::hls::list_core_mutants(core200());
  return list;
}

std::string verilog(const Netlist& net) {
  return topo::hls::write_verilog(net, {"topo_veto_core_200mhz", {}, "board clock, 200 MHz"});
}

TEST(HlsMutants, IdsRunFromOneAndEveryKindIsThere) {
  std::map<MutantKind, int> per_kind;
  for (std::size_t i = 0; i < list200().size(); ++i) {
    ASSERT_EQ(list200()[i].id, static_cast<int>(i) + 1);
    EXPECT_FALSE(list200()[i].signal.empty()) << "mutant " << i + 1;
    ++per_kind[list200()[i].kind];
  }
  for (MutantKind k : topo::hls::all_kinds())
    EXPECT_GT(per_kind[k], 0) << topo::hls::kind_name(k);
  // Every bit that a read passes on of every word the core can address, and no other: not the
  // table rows' bits that are one value in every table, which the recorder makes constants
  // (topo_hls/constant_bits.hpp).
  int addressable_bits = 0;
  for (std::size_t r = 0; r < core200().roms().size(); ++r) {
    const auto& rom = core200().roms()[r];
    const std::vector<std::uint64_t> read = topo::hls::rom_bits_read(core200(), static_cast<int>(r));
    for (std::size_t w = 0; w < rom.words.size(); ++w)
      if (!rom.word_labels[w].empty())
        for (std::uint64_t b = read[w]; b; b &= b - 1) ++addressable_bits;
  }
  EXPECT_EQ(per_kind[MutantKind::rom_bit], addressable_bits);
  // 12 Az tables and the ring, 19 rows of 19 bits, of which 277 per table (258 always 0, 19
  // always 1) are constants.
  EXPECT_EQ(addressable_bits, 13 * (19 * 19 - 277));
  // A register with a reset: one mutant per bit of its reset value.
  int reset_bits = 0;
  for (const auto& r : core200().regs()) reset_bits += r.reset ? r.width : 0;
  EXPECT_EQ(per_kind[MutantKind::reset_value], reset_bits);
  EXPECT_EQ(per_kind[MutantKind::named], static_cast<int>(topo::hls::core_mutants().size()));
}

TEST(HlsMutants, TheListIsTheSameForTheSameNetlist) {
  const std::vector<CoreMutant> again =
      topo::hls::list_core_mutants(topo::hls::record_kernel<topo::Board200>());
  ASSERT_EQ(again.size(), list200().size());
  for (std::size_t i = 0; i < again.size(); ++i) {
    EXPECT_EQ(again[i].kind, list200()[i].kind);
    EXPECT_EQ(again[i].signal, list200()[i].signal);
    EXPECT_EQ(again[i].change, list200()[i].change);
  }
}

// The first and the last mutant of each kind.
std::vector<CoreMutant> ends_of_each_kind() {
  std::map<MutantKind, std::vector<CoreMutant>> by_kind;
  for (const CoreMutant& m : list200()) by_kind[m.kind].push_back(m);
  std::vector<CoreMutant> picked;
  for (const auto& [kind, list] : by_kind) {
    picked.push_back(list.front());
    if (list.size() > 1) picked.push_back(list.back());
  }
  return picked;
}

TEST(HlsMutants, EachKindChangesTheCore) {
  const std::string original = verilog(core200());
  for (const CoreMutant& m : ends_of_each_kind()) {
    const Netlist mutant = topo::hls::apply_core_mutant(core200(), m);
    EXPECT_NO_THROW(mutant.check());
    EXPECT_NE(verilog(mutant), original)
        << "#" << m.id << " " << topo::hls::kind_name(m.kind) << " " << m.signal;
  }
}

// The index of b's register of that name, or -1.
int reg_named(const Netlist& b, const std::string& name) {
  for (std::size_t r = 0; r < b.regs().size(); ++r)
    if (b.regs()[r].name == name) return static_cast<int>(r);
  return -1;
}

// Random values for the inputs of `net`, in port order, the trigger lines sparse so that
// captures complete and pair.
std::vector<std::uint64_t> random_inputs(const Netlist& net, std::mt19937_64& rng) {
  std::vector<std::uint64_t> in;
  for (const auto& p : net.inputs()) {
    std::uint64_t v = rng();
    if (p.name.find("_l1") != std::string::npos || p.name.find("_mc") != std::string::npos)
      v &= rng() & rng() & rng();
    in.push_back(v);
  }
  return in;
}

// Steps `a` and `b` (b with extra inputs set to `extra`) on the same random inputs, with a
// reset first and at random; returns the first step whose outputs differ, or -1. `latched`:
// b's registers that latch the extra inputs (the selector's) hold them from the start, as
// in a model that sets them before its reset (MutantCoreModel); else they start at 0.
// `from_zero`: every register of both powers up at 0 (ABC's PDR's power-up, the iCE40's), not
// at its reset value.
int first_difference(const Netlist& a, const Netlist& b, const std::vector<std::uint64_t>& extra,
                     int steps, std::uint64_t seed, bool latched = true, bool from_zero = false) {
  topo::hls::Interpreter x(a), y(b);
  for (std::size_t r = 0; from_zero && r < a.regs().size(); ++r) x.set_reg(static_cast<int>(r), 0);
  for (std::size_t r = 0; from_zero && r < b.regs().size(); ++r) y.set_reg(static_cast<int>(r), 0);
  for (std::size_t i = 0; latched && i < extra.size(); ++i) {
    const int r = reg_named(b, b.inputs().at(a.inputs().size() + i).name);
    if (r < 0) throw std::logic_error("no register latches input " + b.inputs()[a.inputs().size() + i].name);
    y.set_reg(r, extra[i]);
  }
  std::mt19937_64 rng(seed);
  for (int step = 0; step < steps; ++step) {
    const std::vector<std::uint64_t> in = random_inputs(a, rng);
    std::vector<std::uint64_t> in_b = in;
    in_b.insert(in_b.end(), extra.begin(), extra.end());
    x.set_inputs(in);
    y.set_inputs(in_b);
    if (x.outputs() != y.outputs()) return step;
    const bool rst = step == 0 || rng() % 997 == 0;
    x.clock(rst);
    y.clock(rst);
  }
  return -1;
}

TEST(HlsMutants, TheSelectableCoreIsTheCoreWithNothingSelected) {
  const Netlist selectable = topo::hls::selectable_core(core200(), list200());
  ASSERT_EQ(selectable.inputs().size(), core200().inputs().size() + 3);
  for (std::size_t i = 0; i < core200().inputs().size(); ++i)
    EXPECT_EQ(selectable.inputs()[i].name, core200().inputs()[i].name);
  EXPECT_EQ(first_difference(core200(), selectable, {0, 0, 0}, 3000, 1), -1);
}

TEST(HlsMutants, TheSelectableCoreIsEachMutantWithItSelected) {
  const Netlist selectable = topo::hls::selectable_core(core200(), list200());
  for (const CoreMutant& m : ends_of_each_kind()) {
    const topo::hls::MutantInputs in = topo::hls::mutant_inputs(core200(), m);
    const Netlist alone = topo::hls::apply_core_mutant(core200(), m);
    EXPECT_EQ(first_difference(alone, selectable, {in.select, in.rom_word, in.rom_mask}, 3000, 2), -1)
        << "#" << m.id << " " << topo::hls::kind_name(m.kind) << " " << m.signal;
  }
}

TEST(HlsMutants, SelectingAMutantChangesWhatTheSelectableCoreDoes) {
  // The reset value of a register that the outputs show at once, before the first clock edge
  // (the interpreter starts every register at its reset value): the veto line.
  const Netlist selectable = topo::hls::selectable_core(core200(), list200());
  for (const CoreMutant& m : list200())
    if (m.kind == MutantKind::reset_value && m.signal == "veto_q") {
      const topo::hls::MutantInputs in = topo::hls::mutant_inputs(core200(), m);
      EXPECT_EQ(first_difference(core200(), selectable, {in.select, in.rom_word, in.rom_mask}, 10, 3), 0);
      // The selector is latched: with its registers at 0, the core until the first clock edge
      // has loaded them.
      EXPECT_EQ(first_difference(core200(), selectable, {in.select, in.rom_word, in.rom_mask}, 10, 3,
                                 false),
                1);
      return;
    }
  FAIL() << "no reset_value mutant of veto_q";
}

// Two reset values of MAGIC-I's first input register that the outputs show (the checks kill
// them), for the miter of several reset values at once.
std::vector<CoreMutant> two_reset_values_of_one_register() {
  std::vector<CoreMutant> two;
  for (const CoreMutant& m : list200())
    if (m.kind == MutantKind::reset_value && m.signal == "m1_sync0_q" && (m.bit == 0 || m.bit == 2))
      two.push_back(m);
  return two;
}

TEST(HlsMutants, TheMiterOfSeveralResetValuesIsEachOneWithItsConstantChosen) {
  const std::vector<CoreMutant> two = two_reset_values_of_one_register();
  ASSERT_EQ(two.size(), 2u);
  const Netlist together = topo::hls::reset_values_miter(core200(), two);
  for (const CoreMutant& m : two) {
    const Netlist alone = topo::hls::miter_netlist(core200(), m);
    ASSERT_EQ(together.inputs().size(), alone.inputs().size() + 1) << "one free constant";
    // From the power-up the proof starts from, every register 0: the free constant is taken
    // at the first reset. With the constant at 0 the set's miter is the core's against itself,
    // which the mutant is not: the comparison below can fail.
    EXPECT_NE(first_difference(alone, together, {0}, 3000, 4, false, true), -1) << "#" << m.id;
    EXPECT_EQ(first_difference(alone, together, {std::uint64_t{1} << m.bit}, 3000, 4, false, true), -1)
        << "#" << m.id << ": the set's miter with its constant at bit " << m.bit;
  }
  // The constant holds the set's bits alone: every bit asked for is both of them.
  const std::uint64_t both = (std::uint64_t{1} << two[0].bit) | (std::uint64_t{1} << two[1].bit);
  topo::hls::Interpreter all_ones(together), set_bits(together);
  for (std::size_t r = 0; r < together.regs().size(); ++r) {
    all_ones.set_reg(static_cast<int>(r), 0);
    set_bits.set_reg(static_cast<int>(r), 0);
  }
  std::mt19937_64 rng(5);
  for (int step = 0; step < 1000; ++step) {
    std::vector<std::uint64_t> in;
    for (std::size_t i = 0; i + 1 < together.inputs().size(); ++i) in.push_back(rng() & rng() & rng());
    std::vector<std::uint64_t> in_ones = in, in_set = in;
    in_ones.push_back(~std::uint64_t{0});
    in_set.push_back(both);
    all_ones.set_inputs(in_ones);
    set_bits.set_inputs(in_set);
    ASSERT_EQ(all_ones.outputs(), set_bits.outputs()) << "step " << step;
    const bool rst = step == 0 || rng() % 101 == 0;
    all_ones.clock(rst);
    set_bits.clock(rst);
  }
}

TEST(HlsMutants, TheMiterOfSeveralResetValuesTakesResetValuesOnly) {
  EXPECT_THROW(topo::hls::reset_values_miter(core200(), {}), std::logic_error);
  std::vector<CoreMutant> mixed = two_reset_values_of_one_register();
  for (const CoreMutant& m : list200())
    if (m.kind == MutantKind::operator_) {
      mixed.push_back(m);
      break;
    }
  EXPECT_THROW(topo::hls::reset_values_miter(core200(), mixed), std::logic_error);
}

// The index of the output of that name.
std::size_t output_named(const Netlist& net, const std::string& name) {
  for (std::size_t o = 0; o < net.outputs().size(); ++o)
    if (net.outputs()[o].name == name) return o;
  throw std::logic_error("no output " + name);
}

// Steps the miter of one mutant and a miter of a set (its selector held at `select`) on the
// same random inputs, with a reset first and at random: the first step at which their
// `differ` outputs disagree, or -1; `shown` tells whether the one mutant's differed at all.
int first_differ_mismatch(const Netlist& alone, const Netlist& set, std::uint64_t select, int steps,
                          std::uint64_t seed, bool& shown) {
  topo::hls::Interpreter x(alone), y(set);
  const std::size_t dx = output_named(alone, "differ"), dy = output_named(set, "differ");
  std::mt19937_64 rng(seed);
  shown = false;
  for (int step = 0; step < steps; ++step) {
    const std::vector<std::uint64_t> in = random_inputs(alone, rng);
    std::vector<std::uint64_t> in_set = in;
    in_set.push_back(select);
    x.set_inputs(in);
    y.set_inputs(in_set);
    const std::uint64_t a = x.outputs()[dx], b = y.outputs()[dy];
    shown = shown || a != 0;
    if (a != b) return step;
    const bool rst = step == 0 || rng() % 997 == 0;
    x.clock(rst);
    y.clock(rst);
  }
  return -1;
}

TEST(HlsMutants, TheMiterOfSeveralLogicMutantsIsEachOneWithItSelected) {
  std::vector<CoreMutant> set;
  for (const CoreMutant& m : ends_of_each_kind())
    if (m.kind != MutantKind::rom_bit && m.kind != MutantKind::reset_value && m.kind != MutantKind::named)
      set.push_back(m);
  ASSERT_GE(set.size(), 8u);
  const Netlist together = topo::hls::logic_mutants_miter(core200(), set);
  int shown = 0;
  for (const CoreMutant& m : set) {
    const Netlist alone = topo::hls::miter_netlist(core200(), m);
    ASSERT_EQ(together.inputs().size(), alone.inputs().size() + 1) << "one selector";
    bool visible = false;
    EXPECT_EQ(first_differ_mismatch(alone, together, static_cast<std::uint64_t>(m.id), 3000, 6, visible), -1)
        << "#" << m.id << " " << topo::hls::kind_name(m.kind) << " " << m.signal;
    shown += visible;
    // With none of the set selected, the set's miter is the core against itself, which a
    // mutant that shows is not.
    bool core_shown = false;
    if (visible) {
      EXPECT_NE(first_differ_mismatch(alone, together, 0, 3000, 6, core_shown), -1) << "#" << m.id;
    }
  }
  EXPECT_GE(shown, 4) << "most of the set shows on random inputs: the comparison can fail";
}

TEST(HlsMutants, TheMiterOfSeveralLogicMutantsTakesLogicMutantsOnly) {
  EXPECT_THROW(topo::hls::logic_mutants_miter(core200(), {}), std::logic_error);
  EXPECT_THROW(topo::hls::logic_mutants_miter(core200(), two_reset_values_of_one_register()),
               std::logic_error);
}

TEST(HlsMutants, ThePartsHoldEachLogicMutantOnceAndEveryRomBit) {
  int roms = 0;
  for (const CoreMutant& m : list200()) roms += m.kind == MutantKind::rom_bit;
  for (int parts : {1, 3, 4}) {
    std::map<int, int> part_of;
    for (int p = 0; p < parts; ++p) {
      int rom_bits = 0, logic = 0;
      for (const CoreMutant& m : topo::hls::part_mutants(list200(), parts, p)) {
        if (m.kind == MutantKind::rom_bit) {
          ++rom_bits;
          continue;
        }
        ++logic;
        EXPECT_TRUE(part_of.emplace(m.id, p).second) << "#" << m.id << " in two parts";
        EXPECT_EQ(topo::hls::mutant_part(list200(), parts, m.id), p) << "#" << m.id;
      }
      EXPECT_EQ(rom_bits, roms);
      EXPECT_NEAR(logic, static_cast<double>(static_cast<int>(list200().size()) - roms) / parts, 1);
    }
    EXPECT_EQ(part_of.size(), list200().size() - static_cast<std::size_t>(roms));
    EXPECT_EQ(topo::hls::mutant_part(list200(), parts, 0), 0);
  }
  // A part is the selectable core of its mutants: its first and last logic mutant selected.
  const std::vector<CoreMutant> part = topo::hls::part_mutants(list200(), 4, 2);
  const Netlist selectable = topo::hls::selectable_core(core200(), part);
  EXPECT_EQ(first_difference(core200(), selectable, {0, 0, 0}, 1000, 4), -1);
  std::vector<CoreMutant> ends;
  for (const CoreMutant& m : part)
    if (m.kind != MutantKind::rom_bit) ends.push_back(m);
  for (const CoreMutant& m : {ends.front(), ends.back()}) {
    const topo::hls::MutantInputs in = topo::hls::mutant_inputs(core200(), m);
    EXPECT_EQ(first_difference(topo::hls::apply_core_mutant(core200(), m), selectable,
                               {in.select, in.rom_word, in.rom_mask}, 1000, 5), -1)
        << "#" << m.id;
  }
}

TEST(HlsMutants, TheGeneratorListsWritesAndRefuses) {
  const std::string rtlgen = TOPO_RTLGEN_BIN;
  const topo_test::ToolRun list = topo_test::run_tool(rtlgen + " --list-mutants --clock 200");
  ASSERT_EQ(list.status, 0) << list.err;
  EXPECT_EQ(std::count(list.out.begin(), list.out.end(), '\n'),
            static_cast<long>(list200().size()) + 1);  // and the header line
  const std::filesystem::path dir = topo_test::make_temp_dir("topo_mutants_test");
  const topo_test::ToolRun one =
      topo_test::run_tool(rtlgen + " --out-dir " + dir.string() + " --mutate-id 5 --clock 200");
  ASSERT_EQ(one.status, 0) << one.err;
  const std::string text = topo_test::slurp(dir / "topo_veto_core_200mhz.v");
  EXPECT_EQ(text.rfind("// DELIBERATELY BROKEN COPY", 0), 0u);
  EXPECT_NE(text.find("Mutant 5: " + std::string(topo::hls::kind_name(list200()[4].kind))),
            std::string::npos);
  EXPECT_NE(text.find(verilog(topo::hls::apply_core_mutant(core200(), list200()[4]))
                          .substr(verilog(core200()).find("/* verilator"))),
            std::string::npos);
  // The selectable core in parts: one file each.
  const topo_test::ToolRun parts =
      topo_test::run_tool(rtlgen + " --mutants-model " + dir.string() + " --parts 3 --clock 200");
  ASSERT_EQ(parts.status, 0) << parts.err;
  for (int p = 0; p < 3; ++p)
    EXPECT_EQ(topo_test::slurp(dir / ("topo_veto_core_200mhz_mutants_" + std::to_string(p) + ".v"))
                  .rfind("// PART " + std::to_string(p) + " OF 3", 0),
              0u);
  EXPECT_FALSE(std::filesystem::exists(dir / "topo_veto_core_200mhz_mutants_3.v"));
  std::filesystem::remove_all(dir);

  const std::filesystem::path empty = topo_test::make_temp_dir("topo_mutants_test_refuse");
  for (const std::string& bad : {std::string(" --mutants-model ") + empty.string() + " --parts 0",
                                 std::string(" --mutants-model ") + empty.string() + " --parts 17",
                                 std::string(" --list-mutants --parts 2")}) {
    const topo_test::ToolRun r = topo_test::run_tool(rtlgen + bad);
    EXPECT_EQ(r.status, 2) << bad;
    EXPECT_NE(r.err.find("--parts"), std::string::npos) << bad << ": " << r.err;
    EXPECT_TRUE(std::filesystem::is_empty(empty)) << bad;
  }
  for (const std::string& bad :
       {std::string(" --mutate-id 0 --clock 200"), " --mutate-id " + std::to_string(list200().size() + 1) + " --clock 200",
        std::string(" --mutate-id 5"), std::string(" --mutate-id 5 --mutate hit_gate --clock 200")}) {
    const topo_test::ToolRun r = topo_test::run_tool(rtlgen + " --out-dir " + empty.string() + bad);
    EXPECT_NE(r.status, 0) << bad;
    EXPECT_NE(r.err.find("--mutate"), std::string::npos) << bad << ": " << r.err;
    EXPECT_TRUE(std::filesystem::is_empty(empty)) << bad;
  }
  std::filesystem::remove_all(empty);
}

}  // namespace

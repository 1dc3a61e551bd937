// The table control (TIMING.md step 2): from the registered controls, the selection table in
// force and its rows, in register stages: the Az against every bin edge (byte by byte, then
// whole), then the table as one-hot, its index and its rows read from the selection ROM. The
// flag that the controls let the tables decide travels beside them, so that both apply from
// the same step; it is 0 after a reset, so the board fails open until controls have come
// through.
#pragma once

#include <array>
#include <cstdint>
#include <string>

#include "topo/board_interface.hpp"
#include "topo_hls/bits.hpp"
#include "topo_hls/config.hpp"
#include "topo_hls/kernel/controls.hpp"
#include "topo_hls/kernel/gates.hpp"
#include "topo_hls/kernel/ports.hpp"
#include "topo_hls/kernel/registers.hpp"
#include "topo_hls/rom.hpp"
#include "topo_hls/rom_data.hpp"  // generated from tables/ at build time

namespace topo::hls {

inline constexpr int row_bits = bits_for(mc_lines - 1);    // ROM row index: 5 bits
inline constexpr int table_bits = bits_for(rom::n_tables - 1);
inline constexpr int rom_addr_bits = table_bits + row_bits;

// ROM word for address {table, row}: the MAGIC-II macrocells accepted with MAGIC-I macrocell
// `row` in selection table `table` (0..n_az_bins-1 the Az bins, rom::ring_table the ring).
constexpr std::uint64_t selection_word(int address) {
  const int table = address >> row_bits;
  const int row = address & ((1 << row_bits) - 1);
  if (table >= rom::n_tables || row >= mc_lines) return 0;
  return rom::rows[table][row];
}

template <int Depth>
constexpr std::array<std::uint64_t, Depth> selection_words() {
  std::array<std::uint64_t, Depth> words{};
  for (int a = 0; a < Depth; ++a) words[a] = selection_word(a);
  return words;
}

inline constexpr auto selection_rom_words = selection_words<(1 << rom_addr_bits)>();

inline std::string selection_word_label(int address) {
  const int table = address >> row_bits;
  const int row = address & ((1 << row_bits) - 1);
  if (table >= rom::n_tables || row >= mc_lines) return std::string();
  std::string label = std::string(rom::table_labels[table]) + ", M1 " + std::to_string(row) + ":";
  for (int m2 = 0; m2 < mc_lines; ++m2)
    if ((rom::rows[table][row] >> m2) & 1) label += " " + std::to_string(m2);
  return label;
}

inline constexpr Rom<rom_addr_bits, mc_lines> selection_rom{
    "selection_rom", "selection tables: word {table, M1 macrocell} = accepted M2 macrocells",
    selection_rom_words.data(), &selection_word_label};

template <class Cfg, template <int> class B>
struct TableLogic {
  using Controls = typename ControlLogic<Cfg, B>::Controls;
  static constexpr int n_edges = rom::n_az_bins;            // one lower edge per Az bin
  static constexpr int one_hot_bits = rom::n_tables - 1;    // tables 1..n-1 (0: no bit set)
  static constexpr int lookup_stages = 3;                   // TableLookup: stages 3 to 5
  static_assert(Cfg::table_control_stages == 3 + lookup_stages,
                "the table control: Controls, AzCompare's two stages, the lookup stages");

  // Stages 1 and 2, loaded every step: the Az against every bin edge and the mode's verdicts.
#define TOPO_HLS_AZ_COMPARE_REGS(REG, REG_IF, REGS)                                             \
  REG(az_high_above_edge, n_edges, state_reg, "Az high byte above each bin edge's")             \
  REG(az_high_equal_edge, n_edges, state_reg, "Az high byte equal to each bin edge's")          \
  REG(az_low_at_least_edge, n_edges, state_reg, "Az low byte at or above each bin edge's")      \
  REG(az_at_least_edge, n_edges, state_reg, "Az at or above each bin's lower edge (stage 2)")   \
  REG(tables_decide1, 1, state_reg,                                                             \
      "controls let the tables decide (mode 0/1, Az valid), stage 1")                           \
  REG(ring_selected1, 1, state_reg, "ring selection, stage 1")
  struct AzCompare {
    TOPO_HLS_REGISTERS(TOPO_HLS_AZ_COMPARE_REGS)
  };
#undef TOPO_HLS_AZ_COMPARE_REGS

  // Stages 3 to 5, the table lookup: registers with an enable. They load only while
  // LookupEnable says that the controls changed a few steps ago, and hold otherwise, so that
  // a simulator does no work for slow control that has not changed. The outcome is that of
  // loading every step: while the enable is low, each stage's input equals what the stage
  // holds. No reset: they count only once tables_decide (TableFlags, loaded every step) has
  // come through beside them; after a reset they load as after a change.
#define TOPO_HLS_TABLE_LOOKUP_REGS(REG, REG_IF, REGS)                                           \
  REG(one_hot, one_hot_bits, pipe_reg,                                                          \
      "selection table, one-hot (bit t - 1: table t; none: table 0)")                           \
  REG(index, table_bits, pipe_reg, "selection table in use (Az bin or ring)")                   \
  REGS(row, mc_lines, 0, mc_lines, pipe_reg, "MAGIC-II cells accepted with MAGIC-I cell #")
  struct TableLookup {
    TOPO_HLS_REGISTERS(TOPO_HLS_TABLE_LOOKUP_REGS)
  };
#undef TOPO_HLS_TABLE_LOOKUP_REGS

  // The flags beside stages 2 to 5, loaded every step.
#define TOPO_HLS_TABLE_FLAG_REGS(REG, REG_IF, REGS)                                             \
  REGS(tables_decide, 1 + lookup_stages, 2, 1, state_reg,                                       \
       "controls let the tables decide (mode 0/1, Az valid), stage #")                          \
  REG(ring_selected2, 1, state_reg, "ring selection, stage 2")
  struct TableFlags {
    TOPO_HLS_REGISTERS(TOPO_HLS_TABLE_FLAG_REGS)
  };
#undef TOPO_HLS_TABLE_FLAG_REGS

  // When the lookup stages load. A change of the Az, its valid flag or the mode is seen as a
  // difference between the inputs and Controls (controls_changed, in three parts, then
  // change_seen); the stages then load for lookup_stages steps and one more as a margin
  // (change_recent remembers the change, lookup_load is the enable). Each flag is one LUT from
  // registers. A reset sets them all, as if every control had just changed: the compare stages
  // then start from the reset value of Controls, and the lookup stages load until that has come
  // through.
#define TOPO_HLS_LOOKUP_ENABLE_REGS(REG, REG_IF, REGS)                                          \
  REG(controls_changed, 3, reset_to(7), "Az low byte, high byte, mode or Az valid changed")     \
  REG(change_seen, 1, reset_to(1), "the decision's controls changed")                           \
  REG(change_recent, lookup_stages, reset_to((std::uint64_t{1} << lookup_stages) - 1),          \
      "change_seen of 1 .. " + std::to_string(lookup_stages) + " steps ago, one bit each")      \
  REG(lookup_load, 1, reset_to(1), "table lookup stages 3 to 5 load this step")
  struct LookupEnable {
    TOPO_HLS_REGISTERS(TOPO_HLS_LOOKUP_ENABLE_REGS)
  };
#undef TOPO_HLS_LOOKUP_ENABLE_REGS

  // The Az's bin, in stages: compare with every lower edge (ascending), the bin as one-hot
  // (an Az below the first edge is in the bin through North), then the table index and rows.
  static void compare_next(const Controls& ctrl, const AzCompare& q, AzCompare& d) {
    // Az >= edge, byte by byte: high byte above, or equal with the low byte at least as high.
    const B<8>& az_high_a = ctrl.az_high[0];
    const B<8>& az_high_b = ctrl.az_high[1];
    const B<8>& az_low = ctrl.az_low;
    B<n_edges> high_above = B<n_edges>(0);
    B<n_edges> high_equal = B<n_edges>(0);
    B<n_edges> low_at_least = B<n_edges>(0);
    for (int i = 0; i < n_edges; ++i) {
      const std::uint64_t edge = rom::az_threshold[i];
      high_above = high_above | bit_at<n_edges>(above_constant(az_high_a, edge >> 8, false), i);
      high_equal = high_equal | bit_at<n_edges>(az_high_b == B<8>(edge >> 8), i);
      low_at_least =
          low_at_least | bit_at<n_edges>(above_constant(az_low, edge & 0xff, true), i);
    }
    d.az_high_above_edge = high_above;
    d.az_high_equal_edge = high_equal;
    d.az_low_at_least_edge = low_at_least;
    d.az_at_least_edge =
        q.az_high_above_edge | (q.az_high_equal_edge & q.az_low_at_least_edge);
    const B<1> ring = ctrl.mode == B<2>(static_cast<unsigned>(ModeCode::ring));
    const B<1> tables = ctrl.mode == B<2>(static_cast<unsigned>(ModeCode::az_tables));
    d.tables_decide1 = (ring | tables) & ctrl.az_valid;
    d.ring_selected1 = ring;
  }

  static void lookup_next(const AzCompare& compare, const TableFlags& flags,
                          const TableLookup& q, TableLookup& d) {
    const B<n_edges>& at_least = compare.az_at_least_edge;
    // The table one-hot: the ring, or the Az's bin (between two edges, or below the first: the
    // bin through North). Table 0 needs no bit of its own: it is the index with none set.
    const B<1> ring_now = flags.ring_selected2;
    B<one_hot_bits> one_hot = table_bit(ring_now, rom::ring_table);
    one_hot = one_hot | table_bit(~bit(at_least, 0) & ~ring_now, rom::wrap_bin);
    for (int i = 0; i < n_edges; ++i) {
      const B<1> above = i + 1 < n_edges ? bit(at_least, i + 1) : B<1>(0);
      one_hot = one_hot |
                table_bit(bit(at_least, i) & ~above & ~ring_now, rom::az_threshold_bin[i]);
    }
    d.one_hot = one_hot;
    B<table_bits> index = B<table_bits>(0);
    for (int t = 1; t < rom::n_tables; ++t)
      index = index | mux(bit(q.one_hot, t - 1), B<table_bits>(t), B<table_bits>(0));
    d.index = index;
    for (int row = 0; row < mc_lines; ++row)
      d.row[row] = rom_read(selection_rom, concat(q.index, B<row_bits>(row)));
  }

  static void flags_next(const AzCompare& compare, const TableFlags& q, TableFlags& d) {
    d.tables_decide[0] = compare.tables_decide1;
    for (std::size_t i = 1; i < d.tables_decide.size(); ++i)
      d.tables_decide[i] = q.tables_decide[i - 1];
    d.ring_selected2 = compare.ring_selected1;
  }

  // The lookup stages' enable. The controls change at step i exactly when controls_changed is
  // set at step i (it compares the inputs of step i - 1 with the Controls they replace);
  // az_at_least_edge holds the new compare from step i + 2, so stage s (3 .. 5) must load at
  // step i + s - 1: lookup_load is set at steps i + 2 .. i + lookup_stages + 2.
  static void enable_next(const KernelInputs<B>& in, const Controls& ctrl, const LookupEnable& q,
                          LookupEnable& d) {
    const B<1> low_changed = slice<8>(in.az_turn, 0) != ctrl.az_low;
    const B<1> high_changed = slice<8>(in.az_turn, 8) != ctrl.az_high[0];
    const B<1> mode_changed = (in.mode != ctrl.mode) | (in.az_valid != ctrl.az_valid);
    d.controls_changed = concat(mode_changed, concat(high_changed, low_changed));
    d.change_seen = any(q.controls_changed);
    d.change_recent = concat(slice<lookup_stages - 1>(q.change_recent, 0), q.change_seen);
    d.lookup_load = q.change_seen | any(q.change_recent);
  }

 private:
  // The one-hot bit of table t (none for table 0), set by b.
  static B<one_hot_bits> table_bit(const B<1>& b, int t) {
    if (t == 0) return B<one_hot_bits>(0);
    return bit_at<one_hot_bits>(b, t - 1);
  }
};

}  // namespace topo::hls

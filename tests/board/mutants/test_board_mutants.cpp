// The board's mutants (board_mutants.hpp): the list, the runner's checks on the unmutated board
// (they must pass: this shows the checks themselves are right) and on mutants (they must kill
// them), and the equivalence check both ways.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>

#include "board_mutants.hpp"

namespace bm = topo::board_mutants;

namespace {

TEST(BoardMutants, ListHasAtLeast500WithStableIds) {
  const auto& list = bm::board_mutants();
  ASSERT_GE(list.size(), 500u);
  const std::set<std::string> kinds = {"inv", "const0", "const1", "cnot0", "cnot1"};
  std::map<std::string, int> per_module;
  for (std::size_t i = 0; i < list.size(); ++i) {
    EXPECT_EQ(list[i].id, static_cast<int>(i) + 1);
    EXPECT_TRUE(kinds.count(list[i].kind)) << list[i].id << ": " << list[i].kind;
    EXPECT_FALSE(list[i].signal.empty()) << list[i].id;
    ++per_module[list[i].module];
  }
  // Every hand-written module has mutants (the counter at both of its widths).
  for (const char* m : {"topo_veto_board", "topo_veto_board_counter_w32",
                        "topo_veto_board_counter_w16", "topo_ddr_in_w20"})
    EXPECT_GT(per_module[m], 10) << m;
  EXPECT_EQ(per_module.size(), 4u);
  EXPECT_THROW(bm::run_board_mutant(static_cast<int>(list.size()) + 1), std::out_of_range);
}

TEST(BoardMutants, UnmutatedBoardPassesEveryCheck) {
  const bm::MutantResult r = bm::run_board_mutant(0);
  EXPECT_FALSE(r.killed) << r.check << ": " << r.detail;
  EXPECT_GT(r.cycles, 300000);
}

// Mutants of every module, each killed by a different check (found by the full run; named by
// their records, so that a changed list shows here rather than testing other mutants).
TEST(BoardMutants, KnownMutantsAreKilled) {
  struct Known {
    const char* module;
    const char* kind;
    const char* signal;
    const char* check;
  };
  const Known known[] = {
      {"topo_veto_board", "const1", "g_lo[2].miss_p_q[0]", "registers"},
      {"topo_veto_board_counter_w32", "inv", "seg_q[18]", "registers"},
      {"topo_ddr_in_w20", "cnot0", "q_rise_o[6]", "trigger_path"},
      {"topo_veto_board_counter_w16", "const0", "step[0]", "ddr_edges"},
      {"topo_veto_board_counter_w32", "const0", "g_align[0].g_delay.delay_q[23]", "counters_wide"},
      {"topo_veto_board", "const0", "az_wr_q[0]", "az_timeout"},
      // A counter bit that CLEAR's cycle leaves set (the clear's mux arm inverted): seen only
      // by a read in the cycles right after CLEAR.
      {"topo_veto_board_counter_w32", "inv", "$procmux$1183.B[7]", "counters_after_clear"},
      // LAST's load enable stuck at 1: LAST reloads the decision right after a CLEAR.
      {"topo_veto_board", "const1", "last_ld_q[0]", "clear_during_traffic"},
      // One bit of LAST's load: MAGIC-I's enable stuck at 1 on bit 14, MAGIC-II's pattern bit
      // 11 replaced: seen only when a CLEAR meets a decision whose pattern holds that cell (the
      // full mutation run's escapes; the check's case with every cell set).
      {"topo_veto_board", "const1", "$and$board/topo_veto_board.v:257$877.B[14]",
       "clear_during_traffic"},
      {"topo_veto_board", "cnot1", "$and$board/topo_veto_board.v:258$883.A[11]",
       "clear_during_traffic"},
      // The L1 counter's event stuck at 0; an unmapped address of L1_M2's group of four read as
      // L1_M2 (seen only with the 32-bit counters preloaded).
      {"topo_veto_board", "const0", "l1_m1_inc_q[0]", "ddr_edges"},
      {"topo_veto_board", "const0", "g_lo[4].idx_q[1]", "counters_wide"},
      // A read offset moved out of range (bit 24 of MC_M2's 16 * idx): x in Yosys, which the
      // model reads as 0 (gen_board_mutants.cmake), not as the in-range word Verilator's own
      // part-select gives.
      {"topo_veto_board", "inv", "$mul$board/topo_veto_board.v:339$1077.Y[24]", "ddr_edges"},
  };
  for (const Known& k : known) {
    const auto& list = bm::board_mutants();
    const auto it = std::find_if(list.begin(), list.end(), [&](const bm::BoardMutant& m) {
      return m.module == k.module && m.kind == k.kind && m.signal == k.signal;
    });
    ASSERT_NE(it, list.end()) << k.module << " " << k.kind << " " << k.signal
                              << " is not in the list any more: the list changed, pick others";
    const bm::MutantResult r = bm::run_board_mutant(it->id);
    EXPECT_TRUE(r.killed) << it->id << " " << k.signal;
    EXPECT_EQ(r.check, k.check) << it->id << " " << k.signal << ": " << r.detail;
  }
}

// A mutant that sets a constant bit to its own value (the netlist: `_n_ = <enable> ? 1'h0 :
// 1'h0`, Yosys's const0 on a bit that is 0) is proven equivalent; a mutant the runner kills is
// not.
TEST(BoardMutants, EquivalenceProvesAHarmlessMutantAndRejectsAKilledOne) {
  std::ifstream in(TOPO_BOARD_MUTANTS_NETLIST);
  std::stringstream s;
  s << in.rdbuf();
  const std::string text = s.str();
  std::map<std::string, int> enable_of;  // enable net -> id
  const std::regex enable(R"(assign (\S+) = mutsel == \d+'h([0-9a-f]+);)");
  for (std::sregex_iterator it(text.begin(), text.end(), enable), end; it != end; ++it)
    enable_of[(*it)[1].str()] = std::stoi((*it)[2].str(), nullptr, 16);
  const std::regex same(R"(assign \S+ = (\S+) \? 1'h0 : 1'h0;)");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(text, m, same)) << "no mutant of a constant to itself";
  ASSERT_TRUE(enable_of.count(m[1].str()));
  const int harmless = enable_of[m[1].str()];
  EXPECT_FALSE(bm::run_board_mutant(harmless).killed) << harmless;
  const bm::EquivResult eq = bm::prove_board_mutant_equivalent(harmless);
  EXPECT_EQ(eq.verdict, bm::EquivResult::Verdict::equivalent) << harmless << ": " << eq.detail
                                                              << ", " << eq.log;
  // The first mutant that the register check kills.
  int killed = 0;
  for (const bm::BoardMutant& b : bm::board_mutants())
    if (b.module == "topo_veto_board" && bm::run_board_mutant(b.id, "registers").killed) {
      killed = b.id;
      break;
    }
  ASSERT_GT(killed, 0);
  const bm::EquivResult ne = bm::prove_board_mutant_equivalent(killed);
  EXPECT_EQ(ne.verdict, bm::EquivResult::Verdict::undetected) << killed << ": " << ne.detail
                                                              << ", " << ne.log;
}

// The local proof (the mutated cell alone): a mutant of a combinational cell that the register
// check kills is not proven; and a Yosys cnot1 (a bit XOR another bit of the same signal) that
// leaves its cell the same for every input is proven: a product's bit with its bit 0, where a
// constant factor 32 (the read mux's 32 * index) keeps bit 0 at 0, or an address compare's bit
// with one that the compare needs to be 0 anyway. The seeded draw (which changes with the
// board) holds a few cnot1 mutants of products and compares; the first one proven must
// survive the checks.
TEST(BoardMutants, LocalProofProvesAMaskedMutantAndRejectsAKilledOne) {
  // One that adds a cell (inv, cnot) on a combinational one.
  int rejected = 0;
  for (const bm::BoardMutant& b : bm::board_mutants())
    if (b.module == "topo_veto_board" && b.kind != "const0" && b.kind != "const1" &&
        b.signal.rfind("$", 0) == 0 && b.signal.rfind("$procdff", 0) != 0 &&
        bm::run_board_mutant(b.id, "registers").killed) {
      // The cell's and the cone's steps (the board top's is AssumeGuarantee...'s).
      const bm::EquivResult r = bm::prove_board_mutant_locally(b.id, false);
      EXPECT_EQ(r.verdict, bm::EquivResult::Verdict::unknown) << b.id << ": " << r.detail << ", " << r.log;
      rejected = b.id;
      break;
    }
  ASSERT_GT(rejected, 0) << "no mutant of the board top that the register check kills";
  // And a constant one (const0 / const1 rewire a port bit; the local proof applies them behind
  // a selector of its own): one that the register check kills must not be proven either.
  int rejected_constant = 0;
  for (const bm::BoardMutant& b : bm::board_mutants())
    if (b.module == "topo_veto_board" && (b.kind == "const0" || b.kind == "const1") &&
        b.signal.rfind("$", 0) == 0 && b.signal.rfind("$procdff", 0) != 0 &&
        bm::run_board_mutant(b.id, "registers").killed) {
      const bm::EquivResult r = bm::prove_board_mutant_locally(b.id, false);
      EXPECT_EQ(r.verdict, bm::EquivResult::Verdict::unknown) << b.id << ": " << r.detail << ", " << r.log;
      rejected_constant = b.id;
      break;
    }
  ASSERT_GT(rejected_constant, 0) << "no constant mutant of the board top that the register check kills";
  // And a counter's (the module proof, ABC's PDR on the counter alone): a killed inversion in a
  // 32-bit counter must not be proven (its counterexample is a few steps deep).
  int rejected_counter = 0;
  for (const bm::BoardMutant& b : bm::board_mutants())
    if (b.module == "topo_veto_board_counter_w32" && b.kind == "inv" && bm::run_board_mutant(b.id).killed) {
      const bm::EquivResult r = bm::prove_board_mutant_locally(b.id);
      EXPECT_EQ(r.verdict, bm::EquivResult::Verdict::unknown) << b.id << ": " << r.detail << ", " << r.log;
      rejected_counter = b.id;
      break;
    }
  ASSERT_GT(rejected_counter, 0) << "no inversion in a 32-bit counter that the checks kill";
  int proven = 0, tried = 0;
  for (const bm::BoardMutant& b : bm::board_mutants()) {
    if (b.kind != "cnot1" || (b.signal.rfind("$mul$", 0) != 0 && b.signal.rfind("$eq$", 0) != 0))
      continue;
    ++tried;
    const bm::EquivResult r = bm::prove_board_mutant_locally(b.id, false);
    if (r.verdict == bm::EquivResult::Verdict::equivalent) {
      EXPECT_EQ(r.method, "local");
      EXPECT_FALSE(bm::run_board_mutant(b.id).killed) << b.id << " proven, yet killed";
      proven = b.id;
      break;
    }
  }
  EXPECT_GT(proven, 0) << "none of the " << tried
                       << " cnot1 mutants of a product or a compare proven locally";
}

// The local proof's second part, the mutated cell with its combinational input cone: a read
// multiplexer's data bit that its group's index (16 * (4g + idx), idx two bits) can never
// select, forced to 1, is proven (it survives every check, and the cell alone is refused: its
// offset input is free there); the same mutant on a bit that its group does read, which the
// register check kills, is not. Named by their records (the list changes with the board).
TEST(BoardMutants, ConeProofProvesAnUnreachableReadBitAndRejectsAReadOne) {
  const auto find = [](const std::string& signal) {
    const auto& list = bm::board_mutants();
    const auto it = std::find_if(list.begin(), list.end(), [&](const bm::BoardMutant& m) {
      return m.module == "topo_veto_board" && m.kind == "const1" && m.signal == signal;
    });
    return it == list.end() ? 0 : it->id;
  };
  const int unread = find("$shiftx$board/topo_veto_board.v:0$1061.A[268]");
  const int read = find("$shiftx$board/topo_veto_board.v:0$981.A[236]");
  ASSERT_GT(unread, 0) << "not in the list any more: the list changed, pick others";
  ASSERT_GT(read, 0) << "not in the list any more: the list changed, pick others";
  const bm::EquivResult proven = bm::prove_board_mutant_locally(unread);
  EXPECT_EQ(proven.verdict, bm::EquivResult::Verdict::equivalent) << unread << ": " << proven.detail
                                                                  << ", " << proven.log;
  EXPECT_EQ(proven.method, "cone");
  EXPECT_FALSE(bm::run_board_mutant(unread).killed) << unread << " proven, yet killed";
  EXPECT_TRUE(bm::run_board_mutant(read, "registers").killed) << read;
  const bm::EquivResult refused = bm::prove_board_mutant_locally(read, false);
  EXPECT_EQ(refused.verdict, bm::EquivResult::Verdict::unknown) << read << ": " << refused.detail
                                                                << ", " << refused.log;
}

}  // namespace

namespace {

// The board top's proof with the core's guarantee (the local proof's step after the cone):
// LAST's load enable with its decision operand stuck at 1 (last_ld_q <= 1 & ~cnt_clr_q) ORs
// the delayed patterns into LAST on every cycle, which is harmless only because the core's
// patterns are 0 without a decision: no check kills it (mutants_sample runs it), and the cell
// and its cone are refused (the patterns are free there). The top alone is proven with the
// guarantee and refused without it (a counterexample: a pattern without a decision); a killed
// mutant of the top is refused with it. Named by their records (the list changes with the
// board).
TEST(BoardMutants, AssumeGuaranteeProofProvesTheLastLoadMutantOnlyWithTheGuarantee) {
  const auto& list = bm::board_mutants();
  const auto it = std::find_if(list.begin(), list.end(), [](const bm::BoardMutant& m) {
    return m.module == "topo_veto_board" && m.kind == "const1" &&
           m.signal == "$and$board/topo_veto_board.v:256$876.A[0]";
  });
  ASSERT_NE(it, list.end()) << "not in the list any more: the list changed, pick another";
  const int id = it->id;
  const bm::EquivResult proven = bm::prove_board_top_mutant(id);
  EXPECT_EQ(proven.verdict, bm::EquivResult::Verdict::equivalent) << id << ": " << proven.detail << ", "
                                                                  << proven.log;
  EXPECT_EQ(proven.method, "assume-guarantee");
  // The verdict names what it rests on: the guarantee and its proof.
  EXPECT_NE(proven.detail.find("decision_valid_o is 0"), std::string::npos) << proven.detail;
  EXPECT_NE(proven.detail.find("formal_induct_patterns_gated"), std::string::npos) << proven.detail;
  const bm::EquivResult refused = bm::prove_board_top_mutant(id, false);
  EXPECT_EQ(refused.verdict, bm::EquivResult::Verdict::unknown) << id << ": " << refused.detail << ", "
                                                                << refused.log;
  EXPECT_EQ(refused.method, "top");
  // A mutant of the top that the register check kills (a read multiplexer's data bit that its
  // group reads, forced to 1) is refused with the guarantee too.
  const auto killed = std::find_if(list.begin(), list.end(), [](const bm::BoardMutant& m) {
    return m.module == "topo_veto_board" && m.kind == "const1" &&
           m.signal == "$shiftx$board/topo_veto_board.v:0$981.A[236]";
  });
  ASSERT_NE(killed, list.end()) << "not in the list any more: the list changed, pick another";
  EXPECT_TRUE(bm::run_board_mutant(killed->id, "registers").killed) << killed->id;
  const bm::EquivResult wrong = bm::prove_board_top_mutant(killed->id);
  EXPECT_EQ(wrong.verdict, bm::EquivResult::Verdict::unknown) << killed->id << ": " << wrong.detail << ", "
                                                              << wrong.log;
  EXPECT_EQ(wrong.method, "assume-guarantee");
  EXPECT_THROW(bm::prove_board_top_mutant(std::find_if(list.begin(), list.end(), [](const bm::BoardMutant& m) {
                                            return m.module != "topo_veto_board";
                                          })->id),
               std::invalid_argument);
}

// The guarantee's proof as the board's proofs run it: proven on the board's core, refused on
// the formal test's broken copy (the MAGIC-I pattern not AND-ed with the valid bit).
TEST(BoardMutants, CoreGuaranteeIsProvenAndRefusedOnAnUngatedPattern) {
  const bm::GuaranteeProof proven = bm::prove_core_guarantee();
  EXPECT_TRUE(proven.proven) << proven.detail << ", " << proven.log;
  const bm::GuaranteeProof refused = bm::prove_core_guarantee(TOPO_BOARD_MUTANTS_UNGATED);
  EXPECT_FALSE(refused.proven) << refused.detail << ", " << refused.log;
  EXPECT_NE(refused.detail.find("counterexample"), std::string::npos) << refused.detail;
}

}  // namespace

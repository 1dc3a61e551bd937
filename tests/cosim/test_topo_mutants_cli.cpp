// topo-mutants as a user runs it: clear errors for bad options, the list it runs (the
// generator's), and single mutants that the checks must kill, each by the check meant for it.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <fstream>
#include <sstream>
#include <string>

#include "tool_test_util.hpp"

namespace topo::tb {
namespace {

class TopoMutantsCli : public ToolTest {
 protected:
  TopoMutantsCli() : ToolTest(TOPO_MUTANTS_BIN) {}

  // The id of the first core mutant at `clock_mhz` whose list line holds `text` (`nth`: the
  // nth such, from 1).
  int first_id(const std::string& text, int nth = 1, int clock_mhz = 200) {
    const ToolRun r = run("--list --module core --clock-mhz " + std::to_string(clock_mhz));
    std::istringstream lines(r.out);
    for (std::string line; std::getline(lines, line);)
      if (line.find(text) != std::string::npos && --nth == 0) {
        std::istringstream fields(line);
        std::string module, clock, id;
        std::getline(fields, module, '\t');
        std::getline(fields, clock, '\t');
        std::getline(fields, id, '\t');
        return std::stoi(id);
      }
    return 0;
  }

  // `check`: the check that must kill it, or "" for any.
  void expect_killed_by(const std::string& list_text, const std::string& check) {
    const int id = first_id(list_text);
    ASSERT_GT(id, 0) << list_text;
    const ToolRun r =
        run("--module core --clock-mhz 200 --id " + std::to_string(id) + " --no-equivalence");
    EXPECT_EQ(r.status, 0) << r.out << r.err;
    EXPECT_NE(r.out.find("killed by " + check), std::string::npos) << list_text << ":\n" << r.out;
  }
};

TEST_F(TopoMutantsCli, HelpListsTheOptions) {
  const ToolRun r = run("--help");
  EXPECT_EQ(r.status, 0);
  for (const char* option : {"--module", "--clock-mhz", "--sample", "--seed", "--jobs", "--json",
                             "--id", "--list", "--equivalence-module", "--board-proof", "--proof-budget",
                             "--prove-only"})
    EXPECT_NE(r.out.find(option), std::string::npos) << option;
}

TEST_F(TopoMutantsCli, BadOptionsAreUsageErrors) {
  expect_usage_error("--module rtl", "--module 'rtl'");
  expect_usage_error("--clock-mhz 150", "--clock-mhz 150");
  expect_usage_error("--sample 0", "--sample 0");
  expect_usage_error("--seed 4", "--seed draws a --sample");
  expect_usage_error("--jobs 0", "--jobs 0");
  expect_usage_error("--id 3", "--id names a mutant of one model");
  expect_usage_error("--module core --clock-mhz 200 --id 99999999", "--id 99999999");
  expect_usage_error("--equivalence-module rtl", "--equivalence-module 'rtl'");
  expect_usage_error("--no-equivalence --equivalence-module core",
                     "give one of --equivalence-module and --no-equivalence");
  expect_usage_error("--board-proof some", "--board-proof 'some'");
  expect_usage_error("--module core --board-proof local",
                     "--board-proof: the board's survivors get no proof here");
  expect_usage_error("--proof-budget 0", "--proof-budget 0");
  expect_usage_error("--frobnicate", "frobnicate");
}

TEST_F(TopoMutantsCli, ItRunsTheGeneratorsList) {
  const ToolRun mine = run("--list --module core --clock-mhz 200");
  const ToolRun generator = topo_test::run_tool(std::string(TOPO_RTLGEN_BIN) + " --list-mutants --clock 200");
  ASSERT_EQ(mine.status, 0) << mine.err;
  ASSERT_EQ(generator.status, 0) << generator.err;
  // The same lines, each with the module in front.
  std::istringstream a(mine.out), b(generator.out);
  std::string x, y;
  std::getline(a, x);
  std::getline(b, y);  // the header lines
  int lines = 0;
  while (std::getline(a, x) && std::getline(b, y)) {
    ASSERT_EQ(x, "core\t" + y);
    ++lines;
  }
  EXPECT_FALSE(std::getline(a, x)) << "more lines than the generator's";
  EXPECT_FALSE(std::getline(b, y)) << "fewer lines than the generator's";
  EXPECT_GT(lines, 1000) << "the list is far shorter than the core's mutants";
}

TEST_F(TopoMutantsCli, TheNamedMutantsAreKilled) {
  for (const char* name : {"rom_bit", "hit_gate", "fail_open", "veto_hold", "latency",
                           "latency_fall"})
    expect_killed_by("\tnamed\t" + std::string(name) + "\t", "");
}

TEST_F(TopoMutantsCli, ARomBitAndAResetValueAreKilled) {
  expect_killed_by("\trom_bit\tselection_rom[", "");
  // The veto line's reset value shows from the first step.
  expect_killed_by("\treset_value\tveto_q\t", "");
}

// An OR of the selection rows that became an XOR differs only when two fired MAGIC-I cells
// both accept the MAGIC-II cell: it survived every other check (the first of them, the OR of
// rows 0 and 1), and the pairs of cells that share a row kill it.
TEST_F(TopoMutantsCli, AnXorOfTheSelectionRowsIsKilledByTwoCellsSharingARow) {
  expect_killed_by("\toperator\taccepted\t| -> ^", "row_pairs");
}

// A fault in the gates of one byte compare of the Az with a bin edge shows only at the byte
// values it gets wrong, away from the edges that bin_edges drives: these survived every other
// check (an Az high byte with bits 1 to 4 set and bit 5 clear, compared as not above the edge;
// a low byte likewise), and every value of each byte kills them.
TEST_F(TopoMutantsCli, AFaultOfOneAzByteCompareIsKilledByEveryValueOfTheByte) {
  expect_killed_by("\toperator\taz_high_above_edge_d\t| -> ^", "az_bytes");
  expect_killed_by("\toperator\taz_low_at_least_edge_d\t| -> ^", "az_bytes");
}

// The Az low byte's change detection inverted (the lookup stages then stop loading while that
// byte changes on steps in a row, and load when nothing changes): it survived every other
// check, since the slow control never writes on consecutive steps, and a burst of such changes
// with a pair in it kills it.
TEST_F(TopoMutantsCli, AChangeDetectionFaultIsKilledByAPartChangingOnStepsInARow) {
  expect_killed_by("\toperator\tcontrols_changed_d\t!= -> ==", "control_bursts");
  // The OR of the mode's and the valid flag's changes as an XOR: both at once go unseen.
  expect_killed_by("\toperator\tcontrols_changed_d\t| -> ^", "control_bursts");
}

// A table row that loads when the core holds it and holds when the core loads it (its enable
// mux's arms swapped) keeps the old table's row while an Az change comes through: it survived
// every other check, whose pairs come after the reload, and a pair of that row at each step of
// the reload kills it.
TEST_F(TopoMutantsCli, ATableRowLoadedAtOtherTimesIsKilledByAPairDuringItsReload) {
  expect_killed_by("\tarms_swapped\ttable_row5_d\t", "table_reloads");
}

// Two reasons to fail open at once (a stale Az and a delay past the contract at 200 MHz; a
// stale Az in bypass at 400 MHz, which has no delay past the contract): a decision that ORs
// them with an XOR fails open on each alone and vetoes on both. It survived every other
// check; the controls' stale Az with each of the other reasons kills it.
TEST_F(TopoMutantsCli, FailingOpenOnTwoReasonsAtOnceIsKilled) {
  for (const int mhz : {200, 400}) {
    const int id = first_id("\toperator\taccept_stage_fail_open_d\t| -> ^", 1, mhz);
    ASSERT_GT(id, 0) << mhz;
    const ToolRun r = run("--module core --clock-mhz " + std::to_string(mhz) + " --id " +
                          std::to_string(id) + " --no-equivalence");
    EXPECT_EQ(r.status, 0) << r.out << r.err;
    EXPECT_NE(r.out.find("killed by pairs/controls"), std::string::npos) << mhz << ":\n" << r.out;
  }
}

// A check that cannot run (here the Az age proof, whose folder cannot be made: TMPDIR is /proc)
// is no survivor: its mutant is undetected with the reason, not handed to a proof that might
// call it equivalent, and the exit code says so. #1610 (the Az age's clear mask, bit 15) reaches
// the Az age, and the Az age proof is the only check that kills it.
TEST_F(TopoMutantsCli, ACheckThatCannotRunLeavesItsMutantUndetectedAndUnproven) {
  const int id = first_id("\tconstant_bit\taz_age_d\tbit 15 of 16'hffff flipped");
  ASSERT_GT(id, 0);
  const std::string args =
      "--module core --clock-mhz 200 --id " + std::to_string(id) + " --proof-engine pdr";
  const ToolRun broken = topo_test::run_tool(
      "TMPDIR=/proc " + topo_test::shell_quote(TOPO_MUTANTS_BIN) + " " + args, dir);
  EXPECT_EQ(broken.status, 1) << broken.out << broken.err;
  EXPECT_NE(broken.out.find("UNDETECTED core 200 MHz #" + std::to_string(id)), std::string::npos)
      << broken.out;
  EXPECT_NE(broken.out.find("the run stopped: "), std::string::npos) << broken.out;
  EXPECT_EQ(broken.err.find("survivors: proving"), std::string::npos) << broken.err;
  EXPECT_EQ(broken.out.find("the proof could not be set up"), std::string::npos) << broken.out;
  // Where the folder can be made, the proof kills it.
  const ToolRun r = run(args);
  EXPECT_EQ(r.status, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("killed by proof az_age"), std::string::npos) << r.out;
}

// A step of the delay line that no sample is bound for shows zeros; a fault that lets the
// memory's old word through there (a bit of the gate's 0 flipped) shows only when the delay
// grows, or changes on steps in a row, under traffic whose captures are open into that step:
// it survived every other check, and such delay changes kill it.
TEST_F(TopoMutantsCli, AGapOfTheDelayLineShowingAnOldWordIsKilledByDelaysChangingUnderTraffic) {
  expect_killed_by("\tconstant_bit\tm2_memory_word_d\tbit 7 of 40'h0 flipped", "delay_gaps");
}

// A valid bit of the delay line whose reset value is flipped lets the samples that the line's
// registers kept through a reset (they have none) out after it. Only a reset during traffic
// leaves such samples: every other check resets after quiet steps, and this one survived
// them, with a counterexample from ABC's PDR (a one-step reset just after an L1).
TEST_F(TopoMutantsCli, AValidBitResetToOneLetsAWordKeptThroughAResetInTrafficOut) {
  expect_killed_by("\treset_value\tm1_short_delay_valid_q\t", "resets_in_traffic");
  expect_killed_by("\treset_value\tm2_sync_prev_delay3_q\t", "resets_in_traffic");
}

// The Az valid flag's change detection inverted (the third `!=` of controls_changed_d: the
// low byte's, the high byte's, the valid flag's, the mode's): the lookup stages then load
// whenever the flag stays and hold while it toggles, but their contents do not depend on it.
// The induction proves it within the budget only with the candidates that the random
// simulation refutes dropped first (without them, a base case refutes one register of the
// chain controls_changed, change_seen, change_recent, lookup_load a round).
TEST_F(TopoMutantsCli, TheInductionProvesAStageLoadedAtOtherTimesHarmless) {
  const int id = first_id("\toperator\tcontrols_changed_d\t!= -> ==", 3);
  ASSERT_GT(id, 0);
  const ToolRun r = run("--module core --clock-mhz 200 --id " + std::to_string(id) +
                        " --prove-only --quiet");
  EXPECT_EQ(r.status, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("equivalent: proven by induction"), std::string::npos) << r.out;
}

// The proof must not prove a mutant that is not equivalent: the veto line's reset value, which
// the checks kill at the first step, tried by the proof alone. Its register's proof at any
// reset value (a held free constant) comes first and must fail too: a proof that lost the
// constant (Yosys's opt_dff makes a held flip-flop without reset an undefined constant, which
// sat reads as 0) would prove the unmutated core against itself. The mutant's own proof
// then starts with ABC's PDR (a reset value whose register's proof failed), which finds the
// counterexample too.
TEST_F(TopoMutantsCli, TheProofDoesNotProveAKilledMutant) {
  const int id = first_id("\treset_value\tveto_q\t");
  ASSERT_GT(id, 0);
  const ToolRun r = run("--module core --clock-mhz 200 --id " + std::to_string(id) +
                        " --prove-only --quiet");
  EXPECT_EQ(r.status, 1) << r.out << r.err;
  EXPECT_NE(r.out.find("undetected: counterexample from the iCE40's power-up, by ABC's PDR"),
            std::string::npos) << r.out;
  EXPECT_NE(r.out.find("at any reset value of veto_q: counterexample from reset"), std::string::npos)
      << r.out;
  EXPECT_EQ(r.out.find("equivalent: "), std::string::npos) << r.out;
  expect_usage_error("--module core --clock-mhz 200 --prove-only", "--prove-only proves the mutant of --id");
}

// The candidate induction (the default engine, the full run's) proves a harmless reset value:
// the MAGIC-I mask's, which a reset loads and the controls overwrite before a decision uses it,
// at any reset value of the register and any power-up value.
TEST_F(TopoMutantsCli, TheInductionProvesAHarmlessResetValueAtAnyValue) {
  const int id = first_id("\treset_value\tctrl_m1_mask_q\t");
  ASSERT_GT(id, 0);
  const ToolRun r = run("--module core --clock-mhz 200 --id " + std::to_string(id) +
                        " --prove-only --quiet");
  EXPECT_EQ(r.status, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("equivalent: every reset value of ctrl_m1_mask_q"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("iCE40's power-up"), std::string::npos) << r.out;
}

// ABC's PDR (prove_by_pdr: the engine of --proof-engine pdr, and the induction's fallback) must
// not prove a mutant the checks kill: it finds the counterexample from the power-up.
TEST_F(TopoMutantsCli, ThePdrProofDoesNotProveAKilledResetValue) {
  const int id = first_id("\treset_value\tveto_q\t");
  ASSERT_GT(id, 0);
  const ToolRun r = run("--module core --clock-mhz 200 --id " + std::to_string(id) +
                        " --prove-only --quiet --proof-engine pdr");
  EXPECT_EQ(r.status, 1) << r.out << r.err;
  EXPECT_NE(r.out.find("undetected: counterexample from the iCE40's power-up, by ABC's PDR"),
            std::string::npos) << r.out;
  // Its register's proof at any reset value came first and failed too: a miter that lost the
  // free constant (never XORed in) would prove the unmutated core against itself.
  EXPECT_NE(r.out.find("at any reset value of veto_q: counterexample from the iCE40's power-up"),
            std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("equivalent: "), std::string::npos) << r.out;
  expect_usage_error("--module core --clock-mhz 200 --id 1 --proof-engine sat",
                     "--proof-engine 'sat': expected induction or pdr");
  expect_usage_error("--module core --no-equivalence --proof-engine pdr",
                     "--proof-engine: the core's survivors get no proof here");
}

// A reset value of one bit of a delay line's input register (a macrocell's bit, which no
// capture takes unless its own L1 bit is set) builds the whole delay memory twice in the
// miter. ABC's PDR alone took 784 s of CPU on it; after scorr merges the memory's columns that
// cannot differ, seconds: proven within the default budget (60 s), where without scorr it is
// unresolved.
TEST_F(TopoMutantsCli, ADelayLineResetValueIsProvenWithinTheBudget) {
  const int id = first_id("\treset_value\tm1_sync0_q\treset value bit 29 flipped", 1, 100);
  ASSERT_GT(id, 0);
  const ToolRun r = run("--module core --clock-mhz 100 --id " + std::to_string(id) +
                        " --prove-only --quiet --proof-engine pdr");
  EXPECT_EQ(r.status, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("equivalent: proven by ABC's PDR"), std::string::npos) << r.out;
}

// A reset value is proven harmless, at every reset value of its register, before the checks
// run (the proof shared by every bit of the register costs less than the checks of each): ABC's
// PDR on the MAGIC-I mask's, which the controls overwrite before a decision reads it.
TEST_F(TopoMutantsCli, AHarmlessResetValueIsProvenBeforeTheChecks) {
  const int id = first_id("\treset_value\tctrl_m1_mask_q\t");
  ASSERT_GT(id, 0);
  const ToolRun r = run("--module core --clock-mhz 200 --id " + std::to_string(id) +
                        " --quiet --proof-engine pdr");
  EXPECT_EQ(r.status, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("equivalent: every reset value of ctrl_m1_mask_q"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("by ABC's PDR"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("(before the checks)"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("killed by"), std::string::npos) << r.out;
}

TEST_F(TopoMutantsCli, AListedSurvivorThatIsKilledFailsTheRun) {
  const int id = first_id("\tnamed\thit_gate\t");
  ASSERT_GT(id, 0);
  const ToolRun list = run("--list --module core --clock-mhz 200");
  std::istringstream lines(list.out);
  std::string line;
  for (std::getline(lines, line); std::getline(lines, line);)
    if (line.find("\t" + std::to_string(id) + "\t") != std::string::npos) break;
  // The list line without its id, and a reason.
  std::string fields[6];
  std::istringstream f(line);
  for (std::string& x : fields) std::getline(f, x, '\t');
  {
    std::ofstream known(dir / "known.txt");
    known << "# a comment\n" << fields[0] << "\t" << fields[1] << "\t" << fields[3] << "\t"
          << fields[4] << "\t" << fields[5] << "\tlisted by the test\n";
  }
  const ToolRun r = run("--module core --clock-mhz 200 --id " + std::to_string(id) +
                        " --no-equivalence --known-survivors known.txt");
  EXPECT_EQ(r.status, 1) << r.out << r.err;
  EXPECT_NE(r.err.find("known.txt:2: listed as a survivor, but it was killed"), std::string::npos)
      << r.err;
  {
    std::ofstream bad(dir / "bad.txt");
    bad << "core\t200\tnamed\n";
  }
  const ToolRun b = run("--module core --clock-mhz 200 --id " + std::to_string(id) +
                        " --known-survivors bad.txt");
  EXPECT_EQ(b.status, 1);
  EXPECT_NE(b.err.find("bad.txt:1: expected module, clock, kind, signal, change and why"),
            std::string::npos)
      << b.err;
}

// The checks' cost (the "full" helper's part of issue 24): every ROM bit of a clock is killed by
// its own pair from reset (check rom_pair; a word or bit mapped to another pair would leave
// them to the whole list), and the report gives each kind's CPU seconds, its kills per check,
// the start-up and the checks' steps.
TEST_F(TopoMutantsCli, EveryRomBitIsKilledByItsOwnPair) {
  const ToolRun r = run("--module core --clock-mhz 100 --kind rom_bit --no-equivalence --quiet "
                        "--json rom.json");
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  const nlohmann::json j = nlohmann::json::parse(slurp(dir / "rom.json"));
  const nlohmann::json& k = j["modules"]["core"]["kinds"]["rom_bit"];
  // Every ROM bit of the list (the bits a read passes on), none left out.
  const ToolRun list = run("--list --module core --clock-mhz 100 --kind rom_bit");
  ASSERT_EQ(list.status, 0) << list.err;
  const auto listed = std::count(list.out.begin(), list.out.end(), '\n') - 1;  // the header
  EXPECT_GT(listed, 1000);
  EXPECT_EQ(k["run"].get<long>(), static_cast<long>(listed));
  EXPECT_EQ(k["killed"], k["run"]);
  EXPECT_EQ(k["killed_by"], nlohmann::json({{"rom_pair", k["run"]}})) << k.dump();
  EXPECT_GT(k["seconds"].get<double>(), 0.0);
  EXPECT_EQ(k["survivor_seconds"].get<double>(), 0.0);
  EXPECT_EQ(j["modules"]["core"]["kinds"].size(), 1u) << "--kind runs one kind";
  EXPECT_GT(j["startup"]["core 100 MHz"]["cpu_seconds"].get<double>(), 0.0);
  const nlohmann::json& steps = j["check_steps"]["core 100 MHz"];
  ASSERT_GT(steps.size(), 10u);
  EXPECT_EQ(steps[0]["check"], "rom_pair");
  for (const auto& c : steps) EXPECT_GT(c["steps"].get<int>(), 0) << c.dump();
  expect_usage_error("--module core --clock-mhz 100 --kind no_such", "--kind no_such: no mutant");
  expect_usage_error("--module core --clock-mhz 100 --kind rom_bit --id 3",
                     "give one of --id and --kind");
}

// The reset values are decided before the checks: the first checks on each, then the
// survivors of one register proven together. At 100 MHz the controls kill 2 of the 40 bits of
// m1_memory_word_q, the word leaving MAGIC-I's delay memory (so its proof at any reset value
// cannot hold), and one run of ABC's PDR proves the other 38, none of which runs every check.
TEST_F(TopoMutantsCli, TheResetValueSurvivorsOfARegisterAreProvenTogether) {
  const ToolRun r = run("--module core --clock-mhz 100 --kind reset_value --signal m1_memory_word_q "
                        "--proof-engine pdr --json together.json");
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  const nlohmann::json j = nlohmann::json::parse(slurp(dir / "together.json"));
  const nlohmann::json& k = j["modules"]["core"]["kinds"]["reset_value"];
  EXPECT_EQ(k["run"].get<int>(), 40);
  EXPECT_EQ(k["killed"].get<int>(), 2);
  EXPECT_EQ(k["killed_by"], nlohmann::json({{"controls", 2}})) << k.dump();
  EXPECT_EQ(k["equivalent"].get<int>(), 38);
  EXPECT_NE(r.err.find("40/40 reset values' first checks run, 2 killed"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("1/1 registers' proofs done, 1 proven"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("survived:"), std::string::npos) << "none runs every check:\n" << r.err;
  EXPECT_EQ(r.err.find("sets of survivors"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("survivors: proving each equivalent"), std::string::npos) << r.err;
  expect_usage_error("--module core --clock-mhz 100 --signal no_such", "--signal no_such: no such mutant");
  expect_usage_error("--module core --clock-mhz 100 --signal veto_q --id 3",
                     "give one of --id and --signal");
}

// The logic survivors are proven in runs before each alone: at 100 MHz the 12 survivors among
// the mutants of az_high_above_edge_d (the Az high byte's compare with the bin edges; an OR of
// terms that never hold together, made an XOR, and the like) in one run of ABC's PDR on one
// miter with all twelve behind a selector.
TEST_F(TopoMutantsCli, TheLogicSurvivorsAreProvenInRuns) {
  const ToolRun r = run("--module core --clock-mhz 100 --signal az_high_above_edge_d "
                        "--proof-engine pdr --json runs.json");
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  const nlohmann::json j = nlohmann::json::parse(slurp(dir / "runs.json"));
  EXPECT_EQ(j["totals"]["equivalent"].get<int>(), 12) << j["totals"].dump();
  EXPECT_EQ(j["totals"]["undetected"].get<int>(), 0);
  // The survivors went to one set, proven whole, and none was left to prove alone.
  EXPECT_NE(r.err.find("1 sets of survivors"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("1/1 proofs of sets of survivors done, 1 proven whole"), std::string::npos)
      << r.err;
  EXPECT_EQ(r.err.find("survivors: proving each equivalent"), std::string::npos)
      << "no survivor left to prove alone:\n" << r.err;
}

// A mutant compared with the record of the reference's outputs is reported as the lockstep
// reports a mismatch: the step, the fields, the inputs, expected and got.
TEST_F(TopoMutantsCli, AKillIsReportedWithTheMismatch) {
  const int id = first_id("\treset_value\tveto_q\t");
  ASSERT_GT(id, 0);
  const ToolRun r = run("--module core --clock-mhz 200 --id " + std::to_string(id) + " --no-equivalence");
  EXPECT_EQ(r.status, 0) << r.err;
  for (const char* text : {"killed by pileup after 1 steps", "MISMATCH at step 0: model 'mutant' differs "
                           "from the reference in veto", "--- expected (reference)", "--- got (mutant)"})
    EXPECT_NE(r.out.find(text), std::string::npos) << text << ":\n" << r.out;
}

}  // namespace
}  // namespace topo::tb

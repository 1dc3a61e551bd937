// topo-cosim as a user runs it: exit codes, the summary, the JSON names scripts rely on, clear
// errors for bad options, and the waveform writer used for mismatches.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "cosim_test_util.hpp"
#include "tool_test_util.hpp"
#include "topo_tb/event_driver.hpp"
#include "topo_tb/stimulus.hpp"

namespace topo::tb {
namespace {

namespace fs = std::filesystem;

class TopoCosimCli : public ToolTest {
 protected:
  TopoCosimCli() : ToolTest(TOPO_COSIM_BIN) {}
};

// The value of the summary row `label`: the text after the two-space indent and the 21 wide
// label column.
std::string row(const std::string& out, const std::string& label) {
  std::istringstream lines(out);
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind("  " + label, 0) == 0) return line.substr(2 + 21);
  }
  return "(no row '" + label + "')";
}

TEST_F(TopoCosimCli, HelpListsTheOptionsAndExitsZero) {
  const ToolRun r = run("--help");
  EXPECT_EQ(r.status, 0);
  for (const char* option : {"--events", "--seed", "--scenario", "--clock-mhz", "--az", "--mode",
                             "--trace", "--json", "--pulse-width-ns arg (=5.5)", "--checksum",
                             "--delay-m1", "--delay-m2"})
    EXPECT_NE(r.out.find(option), std::string::npos) << option;
  for (const Scenario& scenario : scenarios())  // the help lists the scenario table
    EXPECT_NE(r.out.find(std::string(scenario.name) + " "), std::string::npos) << scenario.name;
}

TEST_F(TopoCosimCli, ShortRunPrintsASummaryAndWritesTheJsonNames) {
  const ToolRun r = run("--events 200 --seed 3 --json summary.json");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("mismatches"), std::string::npos);
  EXPECT_NE(r.out.find("PASS"), std::string::npos);
  const nlohmann::json j = nlohmann::json::parse(slurp(dir / "summary.json"));
  for (const char* key : {"cycles", "l1_m1", "l1_m2", "pairs", "accepted", "vetoed", "recorded",
                          "timing_violations", "mismatches", "latency_ns_min", "latency_ns_max",
                          "cycles_per_second"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(j["mismatches"], 0);
  EXPECT_GT(j["cycles"].get<long>(), 0);
  EXPECT_EQ(j["accepted"].get<long>() + j["vetoed"].get<long>(), j["pairs"].get<long>());
  EXPECT_FALSE(fs::exists(dir / "summary.json.tmp"));
}

// --checksum: the same options give the same checksums (row and JSON), another seed others;
// without it none are computed.
TEST_F(TopoCosimCli, ChecksumsRepeatAndFollowTheRun) {
  auto checksums = [&](const std::string& args, const std::string& json) {
    const ToolRun r = run("--events 150 --checksum --json " + json + " " + args);
    EXPECT_EQ(r.status, 0) << args << ": " << r.err;
    const nlohmann::json j = nlohmann::json::parse(slurp(dir / json));
    EXPECT_EQ(row(r.out, "output checksum").substr(0, 18), j["output_checksum"]) << args;
    EXPECT_EQ(row(r.out, "input checksum"), j["input_checksum"]) << args;
    return j["output_checksum"].get<std::string>() + " " + j["input_checksum"].get<std::string>();
  };
  const std::string first = checksums("--seed 5", "a.json");
  EXPECT_EQ(first.size(), 37u) << first;  // two "0x" and 16 hex digits
  EXPECT_EQ(checksums("--seed 5", "b.json"), first);
  const std::string other_seed = checksums("--seed 6", "c.json");
  EXPECT_NE(other_seed.substr(0, 18), first.substr(0, 18));
  EXPECT_NE(checksums("--seed 5 --clock-mhz 100", "d.json").substr(0, 18), first.substr(0, 18));

  const ToolRun plain = run("--events 150 --seed 5 --json e.json");
  ASSERT_EQ(plain.status, 0) << plain.err;
  EXPECT_EQ(plain.out.find("checksum"), std::string::npos);
  EXPECT_TRUE(nlohmann::json::parse(slurp(dir / "e.json"))["output_checksum"].is_null());
}

TEST_F(TopoCosimCli, EveryClockAndModeRuns) {
  for (const char* args : {"--clock-mhz 100", "--clock-mhz 400", "--mode ring", "--mode bypass"}) {
    const ToolRun r = run(std::string("--events 100 ") + args);
    EXPECT_EQ(r.status, 0) << args << ": " << r.err;
  }
  const ToolRun bypass = run("--events 300 --mode bypass --json b.json");
  ASSERT_EQ(bypass.status, 0);
  EXPECT_EQ(nlohmann::json::parse(slurp(dir / "b.json"))["vetoed"], 0);  // fails open
}

TEST_F(TopoCosimCli, TraceWritesTheWaveformOfTheRun) {
  const ToolRun r = run("--events 20 --trace run.fst");
  ASSERT_EQ(r.status, 0) << r.err;
  ASSERT_TRUE(fs::exists(dir / "run.fst"));
  EXPECT_GT(fs::file_size(dir / "run.fst"), 200u);
}

TEST_F(TopoCosimCli, BadOptionsAreUsageErrorsNamingTheOption) {
  const struct {
    const char* args;
    const char* phrase;
  } cases[] = {{"--clock-mhz 150", "150 MHz is not built"},
               {"--mode sideways", "--mode sideways"},
               {"--events 0", "--events"},
               {"--az nan", "--az"},
               {"--l1-rate-m1 -5", "--l1-rate-m1"},
               {"--scenario nonsense", "--scenario nonsense: unknown; expected one of accidental"},
               {"--no-such-option", "no-such-option"},
               {"--events", "events"},
               {"--clock-mhz 0", "--clock-mhz"},
               {"--seed -1", "--seed"},
               {"--seed 1e3", "--seed"},
               {"stray-word", "stray-word"},
               {"--trace ''", "--trace"},
               {"--trace never.json", "the same file"},
               {"--mismatch-fst no/such/dir/m.fst", "--mismatch-fst"},
               {"--delay-m1 16", "--delay-m1 16: expected an input delay of 0 to 15 cycles"},
               {"--delay-m2 -1", "--delay-m2 -1: expected an input delay of 0 to 15 cycles"},
               {"--delay-m1 x", "delay-m1"}};
  for (const auto& c : cases) expect_usage_error(c.args, c.phrase);
}

// A delay above the largest one in contract at the clock: a warning on stderr naming the
// option, the value, the clock and the limit (the contract's, not typed here); the run goes
// on (the register takes the value), the board does not veto, and the summary says out of
// contract. At the limit: no warning, and the board vetoes.
TEST_F(TopoCosimCli, ADelayOutOfContractWarnsAndTheSummarySaysSo) {
  for (int mhz : supported_clocks_mhz) {
    const CycleTiming timing = cycle_timing_of(mhz);
    const int limit = timing.max_contract_delay_cycles;
    const std::string clock = " --clock-mhz " + std::to_string(mhz);
    const std::string base = "--scenario edges --events 120 -q" + clock;
    const ToolRun in = run(base + " --delay-m1 " + std::to_string(limit) + " --delay-m2 " +
                           std::to_string(limit) + " --json in.json");
    ASSERT_EQ(in.status, 0) << in.err;
    EXPECT_EQ(in.err.find("warning"), std::string::npos) << in.err;
    EXPECT_EQ(in.out.find("out of contract"), std::string::npos) << in.out;
    EXPECT_EQ(row(in.out, "input delays"), "in contract up to " + std::to_string(limit) +
                                                " cycles at " + std::to_string(mhz) + " MHz");
    const nlohmann::json ij = nlohmann::json::parse(slurp(dir / "in.json"));
    EXPECT_FALSE(ij["out_of_contract"].get<bool>());
    EXPECT_GT(ij["vetoed"].get<long>(), 0);
    if (limit >= timing.max_delay_cycles) continue;  // no delay is out of contract here

    const std::string above = std::to_string(limit + 1);
    const ToolRun out = run(base + " --delay-m2 " + above + " --json out.json");
    ASSERT_EQ(out.status, 0) << out.err;
    EXPECT_NE(out.err.find("topo-cosim: warning: --delay-m2 " + above +
                           " is out of contract at " + std::to_string(mhz) + " MHz: above " +
                           std::to_string(limit) + " cycles"),
              std::string::npos)
        << out.err;
    EXPECT_EQ(out.err.find("--delay-m1"), std::string::npos) << out.err;
    EXPECT_NE(row(out.out, "result").find("PASS — out of contract: input delay above " +
                                          std::to_string(limit) + " cycles"),
              std::string::npos)
        << out.out;
    const nlohmann::json oj = nlohmann::json::parse(slurp(dir / "out.json"));
    EXPECT_TRUE(oj["out_of_contract"].get<bool>());
    EXPECT_GT(oj["delay_out_of_contract_cycles"].get<long>(), 0);
    EXPECT_EQ(oj["vetoed"].get<long>(), 0);
    EXPECT_EQ(oj["max_contract_delay_cycles"].get<int>(), limit);
  }
}

TEST_F(TopoCosimCli, APulseWidthThatIsNoPositiveNumberIsAUsageError) {
  for (const char* args : {"--pulse-width-ns 0", "--pulse-width-ns abc", "--pulse-width-ns -2",
                           "--pulse-width-ns nan", "--pulse-width-ns inf",
                           "--pulse-width-ns 0.0001", "--pulse-width-ns 1e300"})
    expect_usage_error(args, "--pulse-width-ns");
}

// The width is in the header and the JSON; the undecided L3s have their own row, with the
// same count and fraction as the JSON.
TEST_F(TopoCosimCli, SummaryShowsThePulseWidthAndTheUndecidedL3s) {
  const ToolRun r = run("--events 200 --seed 3 --pulse-width-ns 7.25 --json s.json");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find(", 200 MHz, pulses 7.25 ns\n"), std::string::npos) << r.out;
  const nlohmann::json j = nlohmann::json::parse(slurp(dir / "s.json"));
  EXPECT_EQ(j["pulse_width_ps"], 7250);
  const long undecided = j["l3_undecided"].get<long>();
  const long l3 = j["l3"].get<long>();
  ASSERT_GT(l3, 0);
  EXPECT_DOUBLE_EQ(j["l3_undecided_fraction"].get<double>(),
                   static_cast<double>(undecided) / static_cast<double>(l3));
  EXPECT_EQ(row(r.out, "L3s undecided").rfind(std::to_string(undecided) + " of " +
                                                  std::to_string(l3) + " (",
                                              0),
            0u)
      << r.out;
  EXPECT_NE(run("--events 20").out.find(" MHz, pulses 5.5 ns\n"), std::string::npos);
}

// A 0.5 ns pulse at 100 MHz falls between two samples most of the time: most L3s go
// undecided, the run still passes (the board fails open) and the result line says so.
TEST_F(TopoCosimCli, UndecidedL3sShowInTheResultLine) {
  const ToolRun r = run("--pulse-width-ns 0.5 --clock-mhz 100 --events 300 --json u.json");
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(slurp(dir / "u.json"));
  const long undecided = j["l3_undecided"].get<long>();
  ASSERT_GT(undecided, 0);
  std::ostringstream percent;
  percent << std::fixed << std::setprecision(1) << 100 * j["l3_undecided_fraction"].get<double>();
  EXPECT_EQ(row(r.out, "result"), "PASS — " + std::to_string(undecided) + " L3s undecided (" +
                                      percent.str() + " %)");
}

// At 200 MHz every 5.5 ns pulse covers a sample: the result line is a plain PASS.
TEST_F(TopoCosimCli, ANormalRunHasNoUndecidedL3sInTheResultLine) {
  const ToolRun r = run("--events 300 --json n.json");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(slurp(dir / "n.json"))["l3_undecided"], 0);
  EXPECT_EQ(row(r.out, "result"), "PASS");
}

// An output that cannot be written is refused before the run, and nothing is left behind.
TEST_F(TopoCosimCli, UnwritableOutputsAreRefusedBeforeTheRun) {
  fs::create_directories(dir / "a_folder");
  for (const char* args : {"--json a_folder", "--json missing/x.json", "--json ''",
                                  "--trace a_folder"}) {
    const ToolRun r = run(std::string("--events 50 ") + args);
    EXPECT_EQ(r.status, 2) << args << ": " << r.err;
    EXPECT_EQ(r.out.find("cycles"), std::string::npos) << args << ": ran anyway";
    EXPECT_FALSE(fs::exists(dir / "a_folder.tmp")) << args;
    EXPECT_TRUE(fs::is_empty(dir / "a_folder")) << args;
  }
}

// The mismatch report's waveform comes from this writer: it must produce an FST file.
TEST(RtlWaveform, TraceWritesAnFstFileOfTheSteps) {
  char pattern[] = "/tmp/topo-fst-XXXXXX";
  const fs::path dir = mkdtemp(pattern);
  const std::string path = (dir / "wave.fst").string();
  {
    ModelSet set = make_models(200, project_tables(), /*traced=*/true);
    EventDriver driver(set);
    set.trace_rtl(path);
    RawInputs c;
    c.az_valid = true;
    driver.coincidence(c, one(0), one(1));
    set.trace_rtl("");
  }
  ASSERT_TRUE(fs::exists(path));
  EXPECT_GT(fs::file_size(path), 200u);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace topo::tb

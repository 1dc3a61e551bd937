// topo-bench-cosim's instruction counts (--instructions) as a user or CI runs them: the figures
// are computed from callgrind runs of the loops alone, the budgets fail the run when exceeded,
// and bad options are usage errors that write nothing.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "tool_test_util.hpp"

namespace topo::tb {
namespace {

class BenchCosimCli : public ToolTest {
 protected:
  BenchCosimCli() : ToolTest(TOPO_BENCH_COSIM_BIN) {}

  nlohmann::json counts(const std::string& args, const std::string& json) {
    const ToolRun r = run("--instructions --work-dir work --json " + json + " " + args);
    EXPECT_EQ(r.status, 0) << r.out << r.err;
    return nlohmann::json::parse(slurp(dir / json));
  }
};

TEST_F(BenchCosimCli, HelpListsTheInstructionOptions) {
  const ToolRun r = run("--help");
  EXPECT_EQ(r.status, 0);
  for (const char* option : {"--instructions", "--cycles arg (=200000)", "--max-rtl",
                             "--max-lockstep", "--json", "--work-dir"})
    EXPECT_NE(r.out.find(option), std::string::npos) << option;
}

TEST_F(BenchCosimCli, BadOptionsAreUsageErrorsNamingTheOption) {
  expect_usage_error("--max-rtl 2000", "--max-rtl needs --instructions");
  expect_usage_error("--instructions --max-lockstep 0", "--max-lockstep must be a positive");
  expect_usage_error("--instructions --max-rtl -3", "--max-rtl must be a positive");
  expect_usage_error("--instructions --cycles 0", "--cycles must be at least 1");
  expect_usage_error("--count-steps everything", "--count-steps must be lockstep, rtl");
  expect_usage_error("--instructions --clock-mhz 150", "150");
  expect_usage_error("--cycles 5000", "--cycles needs --instructions");
  expect_usage_error("--instructions --repeat 5", "--repeat is for the timed benchmark");
  expect_usage_error("--instructions --icarus-cycles 10", "--icarus-cycles is for the timed");
}

// Every loop's figure comes from its own callgrind run; the lockstep steps all three models and
// more (the sampler, the prescaler, the comparison), so it costs more than their sum.
TEST_F(BenchCosimCli, EachLoopIsCountedAndTheLockstepCostsMoreThanItsModels) {
  const nlohmann::json j = counts("--cycles 20000", "counts.json");
  EXPECT_EQ(j["cycles"], 20000);
  EXPECT_EQ(j["within_budget"], true);
  const nlohmann::json& f = j["instructions_per_cycle"];
  for (const char* loop : {"lockstep", "rtl", "native", "reference"}) {
    ASSERT_TRUE(f.contains(loop)) << loop;
    EXPECT_GT(f[loop].get<double>(), 100.0) << loop;  // a model's step is hundreds at least
  }
  EXPECT_GT(f["lockstep"].get<double>(),
            f["rtl"].get<double>() + f["native"].get<double>() + f["reference"].get<double>());
}

// Only the loop is counted, not the tables, the stimulus or the models' construction: the
// figure per cycle stays the same when the loop runs twice as long (counted from the start of
// the program, the setup's instructions would dominate a short run).
TEST_F(BenchCosimCli, OnlyTheLoopIsCountedSoTheFigurePerCycleDoesNotDependOnItsLength) {
  const double shorter = counts("--cycles 10000", "a.json")["instructions_per_cycle"]["rtl"];
  const double longer = counts("--cycles 20000", "b.json")["instructions_per_cycle"]["rtl"];
  EXPECT_NEAR(shorter / longer, 1.0, 0.1) << shorter << " against " << longer;
}

TEST_F(BenchCosimCli, AFigureOverItsBudgetFailsTheRunAndSaysSo) {
  const ToolRun r =
      run("--instructions --cycles 5000 --work-dir work --max-rtl 1 --json over.json");
  EXPECT_EQ(r.status, 1) << r.out << r.err;
  EXPECT_NE(r.out.find("OVER the budget of 1"), std::string::npos) << r.out;
  const nlohmann::json j = nlohmann::json::parse(slurp(dir / "over.json"));
  EXPECT_EQ(j["within_budget"], false);
  EXPECT_EQ(j["max_rtl"], 1.0);
}

}  // namespace
}  // namespace topo::tb

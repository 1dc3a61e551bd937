// topo-filter and topo-sim run as a user would: exit codes, outputs, no half-written files.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <sys/wait.h>

#include <nlohmann/json.hpp>

#include "tool_run.hpp"
#include "topo/decision.hpp"
#include "topo/tables.hpp"

namespace {

namespace fs = std::filesystem;

using topo_test::Outcome;
using topo_test::run;
using topo_test::temp_dir;
using topo_test::write;

const std::string filter = TOPO_FILTER_BIN;
const std::string sim = TOPO_SIM_BIN;

TEST(TopoFilter, DecisionsEqualDecide) {
  const topo::Tables tables = topo::load_tables(topo::TableFiles::project_defaults());
  const fs::path d = temp_dir();
  std::mt19937_64 rng(3);
  std::uniform_int_distribution<int> cell(0, 18);
  std::uniform_real_distribution<double> az(-90, 320);
  std::ostringstream in, expected;
  int vetoes = 0;
  for (int i = 0; i < 2000; ++i) {
    const int a = cell(rng), b = cell(rng);
    const double z = std::round(az(rng) * 10) / 10;
    in << "e" << i << " " << z << " " << a << " " << b << "\n";
    const bool accept = topo::decide(tables, topo::Pattern().set(a), topo::Pattern().set(b), z,
                                     topo::Mode::az_tables) == topo::Verdict::accept;
    vetoes += !accept;
    expected << "e" << i << " "
             << tables.az_bins.bins[static_cast<std::size_t>(tables.az_bins.bin_of(z))].label()
             << " " << (accept ? "accept" : "veto") << "\n";
  }
  write(d / "in.txt", in.str());
  const Outcome r = run(filter + " " + (d / "in.txt").string() + " --out " + (d / "out.txt").string() +
                    " --json " + (d / "s.json").string());
  ASSERT_EQ(r.status, 0) << r.out;
  std::ifstream out(d / "out.txt");
  EXPECT_EQ(std::string(std::istreambuf_iterator<char>(out), {}), expected.str());
  const nlohmann::json j = nlohmann::json::parse(std::ifstream(d / "s.json"));
  EXPECT_EQ(j["events"], 2000);
  EXPECT_EQ(j["vetoed"], vetoes);
  EXPECT_GT(vetoes, 1000);
  fs::remove_all(d);
}

TEST(TopoFilter, BadLineFailsWithoutOutput) {
  const fs::path d = temp_dir();
  write(d / "in.txt", "a 10 0 0\nb 10 0 0x80000\n");
  const Outcome r = run(filter + " " + (d / "in.txt").string() + " --out " + (d / "out.txt").string());
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.out.find("in.txt:2: macrocell mask '0x80000' has bits above"), std::string::npos)
      << r.out;
  EXPECT_FALSE(fs::exists(d / "out.txt"));
  EXPECT_FALSE(fs::exists(d / "out.txt.tmp"));
  fs::remove_all(d);
}

TEST(TopoFilter, SkipBadListsEverySkippedLine) {
  const fs::path d = temp_dir();
  write(d / "in.txt", "a 10 0 0\nb 10 0\nc 10 1 1\nd 10 q 1\n");
  const Outcome r = run(filter + " --skip-bad " + (d / "in.txt").string() + " --json " +
                    (d / "s.json").string());
  ASSERT_EQ(r.status, 0) << r.out;
  const nlohmann::json j = nlohmann::json::parse(std::ifstream(d / "s.json"));
  EXPECT_EQ(j["events"], 2);
  EXPECT_EQ(j["skipped_count"], 2);
  EXPECT_EQ(j["skipped"][0]["line"], 2);
  EXPECT_EQ(j["skipped"][1]["line"], 4);
  fs::remove_all(d);
}

TEST(TopoFilter, UsageErrors) {
  EXPECT_EQ(run(filter).status, 2);
  EXPECT_EQ(run(filter + " --mode nonsense x").status, 2);
  EXPECT_EQ(run(filter + " --help").status, 0);
  EXPECT_EQ(run(filter + " /nonexistent/file").status, 1);
}

TEST(TopoSim, JsonAndPictures) {
  const fs::path d = temp_dir();
  const Outcome r = run(sim + " --duration 0.2 --gamma-rate 1000 -q --json " +
                    (d / "s.json").string() + " --svg " + (d / "a.svg").string() +
                    " --svg-bins " + (d / "b.svg").string() +
                    " --sweep-points 3 --sweep-duration 0.05");
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("toy"), std::string::npos);  // the output says the gammas are a toy
  const nlohmann::json j = nlohmann::json::parse(std::ifstream(d / "s.json"));
  EXPECT_DOUBLE_EQ(j["duration_s"].get<double>(), 0.2);
  EXPECT_GT(j["az_tables"]["rejection"].get<double>(), 0.8);
  EXPECT_GT(j["ring"]["gamma_efficiency"].get<double>(), 0.9);
  for (const char* f : {"a.svg", "b.svg"}) {
    std::ifstream svg(d / f);
    const std::string text(std::istreambuf_iterator<char>(svg), {});
    EXPECT_EQ(text.rfind("<svg", 0), 0u) << f;
    EXPECT_NE(text.find("</svg>"), std::string::npos) << f;
  }
  fs::remove_all(d);
}

TEST(TopoSim, UsageErrors) {
  EXPECT_EQ(run(sim + " --duration -1").status, 2);
  EXPECT_EQ(run(sim + " --gamma-model other").status, 2);
  EXPECT_EQ(run(sim + " --bogus").status, 2);
  EXPECT_EQ(run(sim + " --help").status, 0);
}

// Every bad value of every option: exit 2, a message naming the option, and no file left in
// the output directory (the outputs are checked before any work, and written whole or not at
// all). `{out}` in the arguments stands for a file in a fresh directory.
struct BadCommand {
  std::string tool;
  std::string args;
  std::string named;  // what the message must contain
};

std::string with_out(std::string args, const fs::path& dir) {
  for (std::size_t at; (at = args.find("{out}")) != std::string::npos;)
    args.replace(at, 5, (dir / "out.json").string());
  return args;
}

void expect_usage_error(const BadCommand& c) {
  const fs::path d = temp_dir();
  const Outcome r = run(c.tool + " " + with_out(c.args, d));
  EXPECT_EQ(r.status, 2) << c.args << "\n" << r.out;
  EXPECT_NE(r.out.find(c.named), std::string::npos) << c.args << ": message does not name '"
                                                    << c.named << "'\n" << r.out;
  EXPECT_TRUE(fs::is_empty(d)) << c.args << ": left a file behind";
  fs::remove_all(d);
}

TEST(TopoSim, EveryBadOptionIsAUsageError) {
  const std::vector<BadCommand> bad = {
      {sim, "--bogus", "bogus"},
      {sim, "stray-word", "positional"},
      {sim, "--duration", "--duration"},  // missing value
      {sim, "--json", "--json"},
      {sim, "--duration 1 --duration 2", "--duration"},
      {sim, "--duration 0 --json {out}", "--duration"},
      {sim, "--duration -1 --json {out}", "--duration"},
      {sim, "--duration nan --json {out}", "--duration"},
      {sim, "--duration inf --json {out}", "--duration"},
      {sim, "--duration 1e4", "--duration"},
      {sim, "--duration abc", "--duration"},
      {sim, "--l1-rate-m1 -5 --json {out}", "--l1-rate-m1"},
      {sim, "--l1-rate-m1 nan --json {out}", "--l1-rate-m1"},
      {sim, "--l1-rate-m1 inf", "--l1-rate-m1"},
      {sim, "--l1-rate-m2 -1e3 --json {out}", "--l1-rate-m2"},
      {sim, "--l1-rate-m2 1e300", "--l1-rate-m2"},
      {sim, "--gamma-rate -1 --json {out}", "--gamma-rate"},
      {sim, "--gamma-rate nan", "--gamma-rate"},
      {sim, "--gamma-rate 1e300", "--gamma-rate"},
      {sim, "--gamma-model other --json {out}", "--gamma-model"},
      {sim, "--gamma-same 1.5", "--gamma-same"},
      {sim, "--gamma-same nan", "--gamma-same"},
      {sim, "--gamma-off-table -0.1", "--gamma-off-table"},
      {sim, "--gamma-off-table inf", "--gamma-off-table"},
      {sim, "--seed -1 --json {out}", "--seed"},
      {sim, "--seed 1.5", "--seed"},
      {sim, "--seed 99999999999999999999", "--seed"},
      {sim, "--az nan --json {out}", "--az"},
      {sim, "--az inf", "--az"},
      {sim, "--sweep-points 1", "--sweep-points"},
      {sim, "--sweep-points 2.5", "--sweep-points"},
      {sim, "--sweep-duration 0", "--sweep-duration"},
      {sim, "--sweep-duration nan", "--sweep-duration"},
      {sim, "--json ''", "--json"},
      {sim, "--json /", "--json"},  // a directory
      {sim, "--svg /nonexistent-dir/a.svg", "--svg"},
      {sim, "--svg-bins /nonexistent-dir/b.svg", "--svg-bins"},
      {sim, "--json {out} --svg {out}", "--svg"},
      {sim, "--bench --json {out}", "--bench"},
      {sim, "--bench --compare-nominal", "--compare-nominal"},
  };
  for (const BadCommand& c : bad) expect_usage_error(c);
}

TEST(TopoFilter, EveryBadOptionIsAUsageError) {
  const std::string in = (temp_dir() / "in.txt").string();
  write(in, "a 10 0 0\n");
  const std::vector<BadCommand> bad = {
      {filter, "--bogus " + in, "bogus"},
      {filter, in + " " + in, "positional"},
      {filter, "", "input file"},
      {filter, "--mode", "--mode"},  // missing value
      {filter, "--mode nonsense " + in, "--mode"},
      {filter, "--out", "--out"},
      {filter, "--out '' " + in, "--out"},
      {filter, "--out / " + in, "--out"},
      {filter, "--json /nonexistent-dir/s.json " + in, "--json"},
      {filter, "--out {out} --json {out} " + in, "--json"},
      {filter, "--seed 3 " + in, "--seed"},
      {filter, "--bench 0", "--bench"},
      {filter, "--bench -3", "--bench"},
      {filter, "--bench nan", "--bench"},
      {filter, "--bench 1e9", "--bench"},
      {filter, "--bench 1000000000", "--bench"},
      {filter, "--bench 10 " + in, "--bench"},
      {filter, "--bench 10 --out {out}", "--out"},
      {filter, "--bench 10 --json {out}", "--json"},
      {filter, "--bench 10 --skip-bad", "--skip-bad"},
      {filter, "--bench 10 --seed -1", "--seed"},
  };
  for (const BadCommand& c : bad) expect_usage_error(c);
  fs::remove_all(fs::path(in).parent_path());
}

// A malformed table set (--tables): exit 1 (bad data, not a bad command line), one line naming
// the file and the line, and no output written; the same through each tool that reads tables.
TEST(ChainTools, AMalformedTableSetExitsOneNamingFileAndLine) {
  const fs::path d = temp_dir();
  const fs::path set = d / "set";
  fs::create_directories(set);
  const topo::TableFiles project = topo::TableFiles::project_defaults();
  fs::copy_file(project.geometry, set / "geometry.txt");
  fs::copy_file(project.selection, set / "selection.txt");
  std::ifstream bins(project.az_bins);
  std::string text(std::istreambuf_iterator<char>(bins), {});
  const int bad_line = static_cast<int>(std::count(text.begin(), text.end(), '\n')) + 1;
  write(set / "az_bins.txt", text + "19 49 extra\n");
  write(d / "in.txt", "e1 10 0 0\n");
  const std::string where = (set / "az_bins.txt").string() + ":" + std::to_string(bad_line) + ":";
  const std::string tables = " --tables " + set.string();
  const std::string out = (d / "out.txt").string();
  for (const std::string& command :
       {filter + " " + (d / "in.txt").string() + tables + " --out " + out,
        sim + tables + " --duration 0.01 -q --json " + out}) {
    const Outcome r = run(command);
    EXPECT_EQ(r.status, 1) << command << "\n" << r.out;
    EXPECT_NE(r.out.find("--stderr--\ntopo-"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find(where), std::string::npos) << command << "\n" << r.out;
    EXPECT_EQ(r.out.find("see --help"), std::string::npos) << r.out;
    EXPECT_FALSE(fs::exists(out)) << command;
  }
  fs::remove_all(d);
}

// The checks do not reject what is meant: zero L1 rates with showers, the largest seed, an
// output in the current directory's subfolder given relative.
TEST(TopoSim, EdgeValuesAreAccepted) {
  const fs::path d = temp_dir();
  const Outcome r = run("cd " + d.string() + " && mkdir sub && " + sim +
                        " --l1-rate-m1 0 --l1-rate-m2 0 --gamma-rate 1000 --duration 0.01 -q "
                        "--seed 18446744073709551615 --json sub/s.json");
  ASSERT_EQ(r.status, 0) << r.out;
  const nlohmann::json j = nlohmann::json::parse(std::ifstream(d / "sub" / "s.json"));
  EXPECT_EQ(j["seed"].get<std::uint64_t>(), 18446744073709551615ull);
  fs::remove_all(d);
}

}  // namespace

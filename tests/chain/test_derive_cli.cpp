// topo-derive and topo-showers run as a user would: exit codes, the table directory that
// topo-tables check accepts, provenance, merging in any order, nothing written on bad input.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "topo/file_hash.hpp"
#include "tool_run.hpp"
#include "topo/tables.hpp"

namespace {

namespace fs = std::filesystem;

using topo_test::Outcome;
using topo_test::run;
using topo_test::slurp;
using topo_test::temp_dir;

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

const std::string derive = TOPO_DERIVE_BIN;
const std::string showers = TOPO_SHOWERS_BIN;
const std::string tables = TOPO_TABLES_BIN;
const std::string filter = TOPO_FILTER_BIN;

const topo::Tables& project() {
  static const topo::Tables t = topo::load_tables(topo::TableFiles::project_defaults());
  return t;
}

// In every bin one event on each pair of `row` (MAGIC-I 0), `weight` each; (0, 0) twice.
std::string events_text(const std::string& weight = "") {
  std::ostringstream text;
  int id = 0;
  for (const topo::AzBin& bin : project().az_bins.bins) {
    for (int m2 : {0, 0, 1, 2})
      text << "e" << id++ << " " << bin.from_deg + 1 << " 0 " << m2 << " " << weight << "\n";
  }
  return text.str();
}

TEST(TopoDerive, WritesATableSetThatTopoTablesAccepts) {
  const fs::path d = temp_dir();
  std::ofstream(d / "ev.txt") << events_text();
  const Outcome r = run(derive + " " + (d / "ev.txt").string() + " --out " +
                        (d / "set").string() + " --efficiency 0.5 --hitmap " +
                        (d / "h.txt").string());
  ASSERT_EQ(r.status, 0) << r.out;
  // Per bin: 4 events; (0,0) holds half, so 0.5 keeps it alone.
  EXPECT_TRUE(contains(r.out, "  0  19-49            4             1   50.00")) << r.out;
  const Outcome check = run(tables + " check " + (d / "set").string());
  EXPECT_EQ(check.status, 0) << check.out;
  EXPECT_TRUE(contains(check.out, "12 selected combinations")) << check.out;
  const std::string selection = slurp(d / "set" / "selection.txt");
  EXPECT_TRUE(contains(selection, "# Input: " + (d / "ev.txt").string() + " (SHA-256 " +
                                      topo::sha256_file((d / "ev.txt").string()) + ")"));
  EXPECT_TRUE(contains(selection, "--efficiency 0.5"));
  EXPECT_TRUE(contains(selection, "Ties: pairs of equal weight are"));
  EXPECT_EQ(slurp(d / "set" / "geometry.txt"), slurp(topo::TableFiles::project_defaults().geometry));
  EXPECT_EQ(slurp(d / "set" / "az_bins.txt"), slurp(topo::TableFiles::project_defaults().az_bins));
  // The hit map derives the same tables as the events.
  const Outcome again = run(derive + " " + (d / "h.txt").string() + " --out " +
                            (d / "set2").string() + " --efficiency 0.5");
  ASSERT_EQ(again.status, 0) << again.out;
  const Outcome cmp = run(tables + " compare " + (d / "set").string() + " " + (d / "set2").string());
  EXPECT_TRUE(contains(cmp.out, "mean Jaccard of the bins: 1.000")) << cmp.out;
  fs::remove_all(d);
}

TEST(TopoDerive, BadInputNamesFileAndLineAndWritesNothing) {
  const fs::path d = temp_dir();
  const std::string good = events_text();
  struct Case {
    std::string text, message;
  };
  const Case cases[] = {
      {good + "x 30 0 q\n", "ev.txt:49: macrocell list 'q'"},
      {good + "x 30 0 1 -3\n", "ev.txt:49: weight '-3' is not a finite number >= 0"},
      {good + "x 30 0 1 nan\n", "ev.txt:49: weight 'nan'"},
      {"a 30 0 1\n", "ev.txt:0: Az bin 49-79 has no gamma events"},
      {"a 30 0,1 1\n" + good.substr(0, 0), "ev.txt:0: Az bin 19-49 has no gamma events"},
  };
  for (const Case& c : cases) {
    std::ofstream(d / "ev.txt") << c.text;
    const Outcome r = run(derive + " " + (d / "ev.txt").string() + " --out " +
                          (d / "set").string() + " --hitmap " + (d / "h.txt").string());
    EXPECT_EQ(r.status, 1) << c.message;
    EXPECT_TRUE(contains(r.out, c.message)) << r.out;
    EXPECT_FALSE(fs::exists(d / "set")) << c.message;
    EXPECT_FALSE(fs::exists(d / "h.txt")) << c.message;
  }
  std::ofstream(d / "h.txt") << "topo-hitmap 1\nbins 1 0-360\nfoo\n";
  const Outcome map = run(derive + " " + (d / "h.txt").string() + " --out " + (d / "set").string());
  EXPECT_EQ(map.status, 1);
  EXPECT_TRUE(contains(map.out, "h.txt:3: unknown record 'foo'")) << map.out;
  fs::remove_all(d);
}

TEST(TopoDerive, MergeDoesNotDependOnTheOrder) {
  const fs::path d = temp_dir();
  for (int shard = 0; shard < 3; ++shard) {
    std::ofstream(d / ("ev" + std::to_string(shard))) << events_text(shard == 1 ? "0.1" : "0.7");
    ASSERT_EQ(run(derive + " " + (d / ("ev" + std::to_string(shard))).string() + " --hitmap " +
                  (d / ("h" + std::to_string(shard))).string())
                  .status,
              0);
  }
  const auto h = [&](int i) { return " " + (d / ("h" + std::to_string(i))).string(); };
  ASSERT_EQ(run(derive + " merge" + h(0) + h(1) + h(2) + " --out " + (d / "m1").string()).status, 0);
  ASSERT_EQ(run(derive + " merge" + h(2) + h(0) + h(1) + " --out " + (d / "m2").string()).status, 0);
  EXPECT_EQ(slurp(d / "m1"), slurp(d / "m2"));
  EXPECT_TRUE(contains(slurp(d / "m1"), "bin 19-49 12 6 0 0\n")) << slurp(d / "m1");
  const Outcome bad = run(derive + " merge" + h(0) + " " + (d / "ev0").string() + " --out " +
                          (d / "m3").string());
  EXPECT_EQ(bad.status, 1);
  EXPECT_TRUE(contains(bad.out, "ev0:1: expected 'topo-hitmap 1' first")) << bad.out;
  EXPECT_FALSE(fs::exists(d / "m3"));
  fs::remove_all(d);
}

TEST(TopoDerive, HelpAndUsageErrors) {
  const Outcome help = run(derive + " --help");
  EXPECT_EQ(help.status, 0);
  EXPECT_TRUE(contains(help.out, "--efficiency"));
  EXPECT_TRUE(contains(help.out, "equal weight"));
  const fs::path d = temp_dir();
  std::ofstream(d / "ev.txt") << events_text();
  const std::string ev = " " + (d / "ev.txt").string();
  const std::string out = " --out " + (d / "set").string();
  for (const std::string& args : std::vector<std::string>{
           "", ev, out, ev + out + " --efficiency 0", ev + out + " --efficiency 1.5",
        ev + out + " --efficiency nan", ev + out + " --efficiency x", ev + out + " --bogus",
        ev + ev + out, ev + out + " --svg-m1 19", ev + out + " --svg-bin north",
        ev + " --svg x.svg --hitmap " + (d / "h").string(), " merge" + ev,
        " merge" + ev + out + " --efficiency 0.5", ev + " --out " + (d / "ev.txt").string()}) {
    const Outcome r = run(derive + args);
    EXPECT_EQ(r.status, 2) << args << "\n" << r.out;
    EXPECT_FALSE(fs::exists(d / "set")) << args;
  }
  fs::remove_all(d);
}

TEST(TopoShowers, SeededEventsThatTheOtherToolsRead) {
  const fs::path d = temp_dir();
  const std::string a = (d / "a.txt").string(), b = (d / "b.txt").string();
  ASSERT_EQ(run(showers + " --events 3000 --seed 5 --out " + a).status, 0);
  ASSERT_EQ(run(showers + " --events 3000 --seed 5 --out " + b).status, 0);
  const std::string text = slurp(a);
  EXPECT_TRUE(contains(text, "TOY"));
  std::istringstream lines(text), other(slurp(b));
  int events = 0, differ = 0;
  for (std::string x, y; std::getline(lines, x) && std::getline(other, y);) {
    if (x[0] == '#') continue;  // the header holds the file name
    ++events;
    differ += x != y;
  }
  EXPECT_EQ(events, 3000);
  EXPECT_EQ(differ, 0);
  const Outcome f = run(filter + " " + a + " --out " + (d / "f.txt").string());
  EXPECT_EQ(f.status, 0) << f.out;
  const Outcome t = run(derive + " " + a + " --out " + (d / "set").string() + " --svg " +
                        (d / "fig5.svg").string() + " --svg-m1 0");
  EXPECT_EQ(t.status, 0) << t.out;
  EXPECT_TRUE(contains(slurp(d / "fig5.svg"), "% of 1-1 gammas of MAGIC-I macrocell 0"));
  fs::remove_all(d);
}

TEST(TopoShowers, HelpAndUsageErrors) {
  const Outcome help = run(showers + " --help");
  EXPECT_EQ(help.status, 0);
  EXPECT_TRUE(contains(help.out, "TOY"));
  for (const char* option : {"--cell-pitch", "--rotation", "--mirror", "--pool-radius",
                             "--hmax-mean", "--image-length", "--max-impact", "--wobble"})
    EXPECT_TRUE(contains(help.out, option)) << option;
  const fs::path d = temp_dir();
  const std::string out = " --out " + (d / "x.txt").string();
  for (const std::string& args : std::vector<std::string>{
           "", " --events 10 --seed 1", " --events 10" + out, " --seed 1" + out,
        " --events 0 --seed 1" + out, " --events 10 --seed -1" + out,
        " --events 10 --seed 1 --cell-pitch 0" + out, " --events 10 --seed 1 --zd-min 50" + out,
        " --events 10 --seed 1 --bogus" + out, " --events 10 --seed 1 stray" + out,
        " --events 10 --seed 1 --out " + d.string()}) {
    const Outcome r = run(showers + args);
    EXPECT_EQ(r.status, 2) << args << "\n" << r.out;
    EXPECT_FALSE(fs::exists(d / "x.txt")) << args;
  }
  std::ofstream(d / "tel.txt") << "M1 0 0 0\nM2 1 x 0\n";
  const Outcome bad = run(showers + " --events 10 --seed 1 --telescopes " +
                          (d / "tel.txt").string() + out);
  EXPECT_EQ(bad.status, 1);
  EXPECT_TRUE(contains(bad.out, "tel.txt:2: expected '<name> <x> <y> <z>'")) << bad.out;
  EXPECT_FALSE(fs::exists(d / "x.txt"));
  fs::remove_all(d);
}

}  // namespace

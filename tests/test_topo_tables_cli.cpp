// The topo-tables tool, run as a user runs it: exit status, stdout, stderr and files written.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include "run_tool.hpp"
#include "table_fixture.hpp"
#include "topo/tables.hpp"

namespace {

namespace fs = std::filesystem;
using topo_test::TableFixture;

using Result = topo_test::ToolRun;
using topo_test::slurp;

std::string quoted(const std::string& text) { return topo_test::shell_quote(text); }

// Runs topo-tables with the arguments (already shell-quoted where needed).
Result run_tool(const std::string& arguments) {
  return topo_test::run_tool(quoted(TOPO_TABLES_BIN) + " " + arguments);
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream stream(text);
  for (std::string line; std::getline(stream, line);) lines.push_back(line);
  return lines;
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

std::size_t count_of(const std::string& text, const std::string& part) {
  std::size_t count = 0;
  for (auto at = text.find(part); at != std::string::npos; at = text.find(part, at + 1)) ++count;
  return count;
}

// Errors are a single line on stderr.
void expect_one_line_error(const Result& result, const std::string& phrase) {
  EXPECT_EQ(lines_of(result.err).size(), 1u) << result.err;
  EXPECT_TRUE(contains(result.err, phrase)) << "expected '" << phrase << "' in: " << result.err;
}

// ---------------------------------------------------------------------------------------------
// Help and usage errors

TEST(Cli, GeneralHelpExitsZero) {
  const Result result = run_tool("--help");
  EXPECT_EQ(result.status, 0);
  EXPECT_TRUE(contains(result.out, "Usage: topo-tables"));
  for (const char* command : {"check", "stats", "dump", "show", "compare"}) {
    EXPECT_TRUE(contains(result.out, command)) << command;
  }
  EXPECT_TRUE(result.err.empty());
}

TEST(Cli, CommandHelpExitsZero) {
  const Result show = run_tool("show --help");
  EXPECT_EQ(show.status, 0);
  EXPECT_TRUE(contains(show.out, "--bin"));
  EXPECT_TRUE(contains(show.out, "--svg"));
  const Result check = run_tool("--help check");
  EXPECT_EQ(check.status, 0);
  EXPECT_TRUE(contains(check.out, "Usage: topo-tables check"));
}

TEST(Cli, UnknownOptionExitsTwoNamingIt) {
  const Result global = run_tool("--frobnicate stats");
  EXPECT_EQ(global.status, 2);
  expect_one_line_error(global, "--frobnicate");
  const Result command = run_tool("stats --frobnicate");
  EXPECT_EQ(command.status, 2);
  expect_one_line_error(command, "--frobnicate");
}

TEST(Cli, UnknownOrMissingCommandExitsTwo) {
  const Result unknown = run_tool("frobnicate");
  EXPECT_EQ(unknown.status, 2);
  expect_one_line_error(unknown, "unknown command 'frobnicate'");
  EXPECT_EQ(run_tool("").status, 2);
}

TEST(Cli, MissingValueOrBadNumberExitsTwo) {
  const Result missing = run_tool("show --bin 0 --m1");
  EXPECT_EQ(missing.status, 2);
  expect_one_line_error(missing, "--m1");
  const Result bad = run_tool("show --bin 0 --m1 three");
  EXPECT_EQ(bad.status, 2);
  expect_one_line_error(bad, "--m1");
  const Result bad_bin = run_tool("show --bin north --m1 3");
  EXPECT_EQ(bad_bin.status, 2);
  expect_one_line_error(bad_bin, "--bin 'north'");
}

// ---------------------------------------------------------------------------------------------
// check

TEST(Cli, CheckProjectTablesReportsOkAndTheWarning) {
  const Result result = run_tool("check");
  EXPECT_EQ(result.status, 0) << result.err;
  const auto lines = lines_of(result.out);
  ASSERT_EQ(lines.size(), 2u) << result.out;
  EXPECT_EQ(lines[0].rfind("OK: ", 0), 0u);
  EXPECT_TRUE(contains(lines[0], "629 selected combinations"));
  EXPECT_EQ(lines[1],
            "warning: bin 289-319 selects (M1 2, M2 9) but bin 109-139 does not select "
            "(M1 9, M2 2)");
}

TEST(Cli, CheckMalformedDirectoryExitsOneNamingFileAndLine) {
  TableFixture fixture;
  const int line = fixture.replace_line("selection.txt", "19-49 0 : 0, 1, 2", "19-49 0 : 0, 1, 9");
  const Result result = run_tool("check " + quoted(fixture.dir()));
  EXPECT_EQ(result.status, 1);
  expect_one_line_error(result, fixture.path("selection.txt") + ":" + std::to_string(line) + ":");
  EXPECT_TRUE(result.out.empty()) << result.out;
}

TEST(Cli, CheckSingleFileAgainstTheOtherProjectFiles) {
  TableFixture fixture;
  const int line = fixture.replace_line("az_bins.txt", "79 109", "79 110");
  const std::string bins = fixture.path("az_bins.txt");
  const Result bad = run_tool("check --az-bins " + quoted(bins));
  EXPECT_EQ(bad.status, 1);
  // 79-110 overlaps 109-139, which is read on the next line.
  expect_one_line_error(bad, bins + ":" + std::to_string(line + 1) + ":");
  fixture.replace_line("az_bins.txt", "79 110", "79 109");
  const Result good = run_tool("check --az-bins " + quoted(bins));
  EXPECT_EQ(good.status, 0) << good.err;
  EXPECT_TRUE(contains(good.out, "OK: "));
}

TEST(Cli, CheckOfAFileInsteadOfADirectoryIsAUsageError) {
  TableFixture fixture;
  const Result result = run_tool("check " + quoted(fixture.path("selection.txt")));
  EXPECT_EQ(result.status, 2);
  expect_one_line_error(result, "is not a directory");
}

TEST(Cli, TablesOptionSelectsTheSet) {
  TableFixture fixture;
  fixture.write("geometry.txt", "");
  const Result result = run_tool("--tables " + quoted(fixture.dir()) + " stats");
  EXPECT_EQ(result.status, 1);
  expect_one_line_error(result, fixture.path("geometry.txt") + ":0: no data lines");
}

// ---------------------------------------------------------------------------------------------
// stats

TEST(Cli, StatsJsonHasTheDocumentedKeysAndNumbers) {
  const Result result = run_tool("stats --json");
  ASSERT_EQ(result.status, 0) << result.err;
  const auto json = nlohmann::json::parse(result.out);
  std::set<std::string> keys;
  for (const auto& item : json.items()) keys.insert(item.key());
  EXPECT_EQ(keys, (std::set<std::string>{"bins", "mean_combinations", "mean_rejection",
                                         "ring_combinations", "ring_rejection"}));
  ASSERT_EQ(json["bins"].size(), 12u);
  const std::set<std::string> bin_keys = {"bin", "az_from", "az_to", "combinations", "rejection"};
  int total = 0;
  for (std::size_t i = 0; i < json["bins"].size(); ++i) {
    const auto& bin = json["bins"][i];
    std::set<std::string> found;
    for (const auto& item : bin.items()) found.insert(item.key());
    EXPECT_EQ(found, bin_keys);
    EXPECT_EQ(bin["bin"].get<int>(), static_cast<int>(i));
    const int n = bin["combinations"].get<int>();
    EXPECT_NEAR(bin["rejection"].get<double>(), (361.0 - n) / 361.0, 1e-12);
    total += n;
  }
  EXPECT_EQ(total, 629);
  EXPECT_EQ(json["bins"][0]["az_from"].get<int>(), 19);
  EXPECT_EQ(json["bins"][0]["az_to"].get<int>(), 49);
  EXPECT_EQ(json["bins"][0]["combinations"].get<int>(), 49);
  EXPECT_EQ(json["bins"][11]["az_from"].get<int>(), 349);
  EXPECT_EQ(json["bins"][11]["az_to"].get<int>(), 19);
  EXPECT_NEAR(json["mean_combinations"].get<double>(), 52.416666666666664, 1e-9);
  EXPECT_NEAR(json["mean_rejection"].get<double>(), 1.0 - 629.0 / 12.0 / 361.0, 1e-12);
  EXPECT_EQ(json["ring_combinations"].get<int>(), 103);
  EXPECT_NEAR(json["ring_rejection"].get<double>(), 258.0 / 361.0, 1e-12);
}

TEST(Cli, StatsTableForPeople) {
  const Result result = run_tool("stats");
  ASSERT_EQ(result.status, 0) << result.err;
  EXPECT_TRUE(contains(result.out, "19-49")) << result.out;
  EXPECT_TRUE(contains(result.out, "349-19"));
  EXPECT_TRUE(contains(result.out, "52.42"));
  EXPECT_TRUE(contains(result.out, "85.5 %"));
  EXPECT_TRUE(contains(result.out, "71.5 %"));
}

// ---------------------------------------------------------------------------------------------
// dump

TEST(Cli, DumpListsEverySelectedPairSorted) {
  const Result result = run_tool("dump");
  ASSERT_EQ(result.status, 0) << result.err;
  const auto lines = lines_of(result.out);
  ASSERT_EQ(lines.size(), 629u);
  const std::regex format(R"(^(\d+) (\d+) (\d+)$)");
  std::vector<std::tuple<int, int, int>> pairs;
  for (const auto& line : lines) {
    std::smatch match;
    ASSERT_TRUE(std::regex_match(line, match, format)) << "'" << line << "'";
    pairs.emplace_back(std::stoi(match[1]), std::stoi(match[2]), std::stoi(match[3]));
  }
  EXPECT_TRUE(std::is_sorted(pairs.begin(), pairs.end()));
  EXPECT_EQ(lines.front(), "0 0 0");
  EXPECT_EQ(lines.back(), "11 18 18");
  const auto tables = topo::load_tables(topo::TableFiles::project_defaults());
  for (const auto& [bin, m1, m2] : pairs) {
    EXPECT_TRUE(tables.az_tables.at(static_cast<std::size_t>(bin)).selected(m1, m2));
  }
  // 289-319 (bin 9) M1 2 = {2, 3, 9, 10}
  EXPECT_NE(std::find(lines.begin(), lines.end(), "9 2 9"), lines.end());
  EXPECT_EQ(std::find(lines.begin(), lines.end(), "3 9 2"), lines.end());
}

// ---------------------------------------------------------------------------------------------
// show

TEST(Cli, ShowWritesAnSvgOfTheCamera) {
  TableFixture scratch;
  const std::string svg_path = scratch.path("camera.svg");
  const Result result = run_tool("show --bin 0 --m1 3 --svg " + quoted(svg_path));
  ASSERT_EQ(result.status, 0) << result.err;
  EXPECT_TRUE(contains(result.out, "Selected MAGIC-II macrocells (3): 2, 3, 10")) << result.out;
  EXPECT_TRUE(contains(result.out, "[10]"));
  EXPECT_TRUE(contains(result.out, "{ 3}"));  // M1's own cell, selected
  const std::string svg = slurp(svg_path);
  EXPECT_TRUE(contains(svg, "<svg"));
  EXPECT_TRUE(contains(svg, "</svg>"));
  EXPECT_EQ(count_of(svg, "<polygon"), 19u);
  EXPECT_TRUE(contains(svg, "Az 19-49, MAGIC-I macrocell 3"));
  EXPECT_FALSE(fs::exists(svg_path + ".tmp"));
}

TEST(Cli, ShowAcceptsBinLabelAndRingMode) {
  const Result label = run_tool("show --bin 349-19 --m1 15");
  EXPECT_EQ(label.status, 0) << label.err;
  EXPECT_TRUE(contains(label.out, "Az 349-19, MAGIC-I macrocell 15"));
  EXPECT_TRUE(contains(label.out, "(4): 5, 14, 15, 16"));
  const Result ring = run_tool("show --mode ring --m1 7");
  EXPECT_EQ(ring.status, 0) << ring.err;
  EXPECT_TRUE(contains(ring.out, "(4): 1, 7, 8, 18"));
}

TEST(Cli, ShowOutOfRangeWritesNothing) {
  TableFixture scratch;
  const std::string svg_path = scratch.path("camera.svg");
  const Result bin = run_tool("show --bin 12 --m1 3 --svg " + quoted(svg_path));
  EXPECT_EQ(bin.status, 2);
  expect_one_line_error(bin, "--bin 12 out of range 0-11");
  const Result m1 = run_tool("show --bin 0 --m1 19 --svg " + quoted(svg_path));
  EXPECT_EQ(m1.status, 2);
  expect_one_line_error(m1, "--m1 19 out of range 0-18");
  EXPECT_FALSE(fs::exists(svg_path));
  EXPECT_FALSE(fs::exists(svg_path + ".tmp"));
}

TEST(Cli, ShowRefusesAnSvgPathItCannotWriteBeforeDrawing) {
  TableFixture scratch;
  const std::string folder = scratch.path("a_folder");
  fs::create_directories(folder);
  const Result dir = run_tool("show --bin 0 --m1 3 --svg " + quoted(folder));
  EXPECT_EQ(dir.status, 2);
  expect_one_line_error(dir, "--svg");
  EXPECT_TRUE(dir.out.empty()) << "drew the camera anyway";
  EXPECT_FALSE(fs::exists(folder + ".tmp"));
  const Result missing = run_tool("show --bin 0 --m1 3 --svg " + quoted(scratch.path("no/x.svg")));
  EXPECT_EQ(missing.status, 2);
  expect_one_line_error(missing, "no directory");
}

// ---------------------------------------------------------------------------------------------
// compare

std::string project_dir() {
  return fs::path(topo::TableFiles::project_defaults().geometry).parent_path().string();
}

TEST(Compare, ASetAgainstItselfAgreesEverywhere) {
  TableFixture json_dir;
  const std::string json = json_dir.path("c.json");
  const Result result = run_tool("compare " + quoted(project_dir()) + " " + quoted(project_dir()) +
                                 " --json " + quoted(json));
  ASSERT_EQ(result.status, 0) << result.err;
  EXPECT_TRUE(contains(result.out, "mean Jaccard of the bins: 1.000")) << result.out;
  const auto j = nlohmann::json::parse(slurp(json));
  const topo::Tables tables = topo::load_tables(topo::TableFiles::project_defaults());
  int total = 0;
  for (const auto& t : tables.az_tables) total += t.combinations();
  EXPECT_EQ(j["overall"]["both"], total);
  EXPECT_EQ(j["overall"]["only_a"], 0);
  EXPECT_EQ(j["bins"].size(), tables.az_tables.size());
  EXPECT_EQ(j["mean_jaccard"], 1.0);
}

// Bin 19-49 row 0 of the project ('0, 1, 2') becomes '0, 1, 6' in B: (0,2) only in A, (0,6) only
// in B; bin 49-79 row 1 loses (1,1) in B.
TEST(Compare, CountsAndListsTheDifferingPairs) {
  TableFixture b;
  b.replace_line("selection.txt", "19-49 0 : 0, 1, 2", "19-49 0 : 0, 1, 6");
  b.replace_line("selection.txt", "49-79 1 : 1, 7, 8, 18", "49-79 1 : 7, 8, 18");
  const topo::Tables project = topo::load_tables(topo::TableFiles::project_defaults());
  const std::string json = b.path("c.json");
  const Result result = run_tool("compare " + quoted(project_dir()) + " " + quoted(b.dir()) +
                                 " --pairs --json " + quoted(json));
  ASSERT_EQ(result.status, 0) << result.err;
  EXPECT_TRUE(contains(result.out, "bin 19-49 only A: (0,2)")) << result.out;
  EXPECT_TRUE(contains(result.out, "bin 19-49 only B: (0,6)")) << result.out;
  EXPECT_TRUE(contains(result.out, "bin 49-79 only A: (1,1)\n")) << result.out;
  const auto j = nlohmann::json::parse(slurp(json));
  const int n0 = project.az_tables[0].combinations(), n1 = project.az_tables[1].combinations();
  EXPECT_EQ(j["bins"][0]["both"], n0 - 1);
  EXPECT_EQ(j["bins"][0]["only_a"], 1);
  EXPECT_EQ(j["bins"][0]["only_b"], 1);
  EXPECT_DOUBLE_EQ(j["bins"][0]["jaccard"].get<double>(), (n0 - 1.0) / (n0 + 1.0));
  EXPECT_EQ(j["bins"][0]["pairs_only_b"], nlohmann::json::parse("[[0, 6]]"));
  EXPECT_DOUBLE_EQ(j["bins"][1]["jaccard"].get<double>(), (n1 - 1.0) / n1);
  EXPECT_EQ(j["bins"][2]["jaccard"], 1.0);
  EXPECT_EQ(j["overall"]["only_a"], 2);
  EXPECT_EQ(j["overall"]["only_b"], 1);
}

TEST(Compare, OtherBinsFailAndBadArgumentsAreUsageErrors) {
  TableFixture b;
  b.write("az_bins.txt", "0 180\n180 0\n");
  std::string selection;
  for (const char* bin : {"0-180", "180-0"})
    for (int m = 0; m < topo::n_macrocells; ++m)
      selection += std::string(bin) + " " + std::to_string(m) + " : " + std::to_string(m) + "\n";
  b.write("selection.txt", selection);
  ASSERT_EQ(run_tool("check " + quoted(b.dir())).status, 0);
  const Result bins = run_tool("compare " + quoted(project_dir()) + " " + quoted(b.dir()));
  EXPECT_EQ(bins.status, 1);
  expect_one_line_error(bins, "az_bins.txt:0: its Az bins differ");
  EXPECT_EQ(run_tool("compare " + quoted(project_dir())).status, 2);
  EXPECT_EQ(run_tool("compare " + quoted(project_dir()) + " /nonexistent").status, 2);
  EXPECT_EQ(run_tool("compare --bogus").status, 2);
  EXPECT_EQ(run_tool("compare " + quoted(project_dir()) + " " + quoted(project_dir()) +
                     " --json /nonexistent/x.json")
                .status,
            2);
  const Result help = run_tool("compare --help");
  EXPECT_EQ(help.status, 0);
  EXPECT_TRUE(contains(help.out, "Jaccard"));
}

TEST(Compare, StatsOfAnotherSetWithTheTablesOption) {
  TableFixture b;
  b.replace_line("selection.txt", "19-49 0 : 0, 1, 2", "19-49 0 : 0");
  const Result result = run_tool("stats --json --tables " + quoted(b.dir()));
  ASSERT_EQ(result.status, 0) << result.err;
  const topo::Tables project = topo::load_tables(topo::TableFiles::project_defaults());
  EXPECT_EQ(nlohmann::json::parse(result.out)["bins"][0]["combinations"],
            project.az_tables[0].combinations() - 2);
}

}  // namespace

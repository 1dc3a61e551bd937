// topo-filter and topo-sim run as a user would: exit codes, outputs, no half-written files.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

#include <sys/wait.h>

#include <nlohmann/json.hpp>

#include "topo/decision.hpp"
#include "topo/tables.hpp"

namespace {

namespace fs = std::filesystem;

struct Outcome {
  int status = -1;
  std::string out;
};

// Runs a command; stdout captured, stderr to a file whose text is appended to `out` after a
// marker line.
Outcome run(const std::string& command) {
  const fs::path err = fs::temp_directory_path() / "topo_chain_cli_stderr.txt";
  Outcome r;
  FILE* p = popen((command + " 2>" + err.string()).c_str(), "r");
  if (!p) return r;
  char buf[4096];
  std::size_t n;
  while ((n = fread(buf, 1, sizeof buf, p)) > 0) r.out.append(buf, n);
  const int status = pclose(p);
  r.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream e(err);
  r.out += "\n--stderr--\n" + std::string(std::istreambuf_iterator<char>(e), {});
  return r;
}

fs::path temp_dir() {
  const fs::path d = fs::temp_directory_path() /
                     ("topo_chain_cli_" + std::to_string(std::random_device{}()));
  fs::create_directories(d);
  return d;
}

void write(const fs::path& p, const std::string& text) { std::ofstream(p) << text; }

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

}  // namespace

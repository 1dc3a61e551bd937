// Replays every seed-corpus file and every crasher kept in regressions/ through the invariants
// of its fuzz target, with the normal compiler: what libFuzzer once found stays fixed without
// clang. Directory layout: corpus/<target>/*, regressions/<target>/*.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "invariants.hpp"

namespace {

namespace fs = std::filesystem;

struct Target {
  const char* name;
  std::string (*check)(std::string_view);
};

const Target targets[] = {
    {"geometry", topo_fuzz::check_geometry},
    {"az_bins", topo_fuzz::check_az_bins},
    {"selection", topo_fuzz::check_selection},
    {"table_set", topo_fuzz::check_table_set},
    {"event_file", topo_fuzz::check_event_file},
};

std::string read_bytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// The inputs in a folder, sorted so that failures come in a stable order.
std::vector<fs::path> inputs_in(const fs::path& dir) {
  std::vector<fs::path> files;
  if (!fs::is_directory(dir)) return files;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.is_regular_file()) files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

// Runs every input of the folder through the target's check; returns how many there were.
std::size_t replay(const Target& target, const fs::path& dir) {
  const auto files = inputs_in(dir);
  for (const fs::path& file : files) {
    EXPECT_EQ(target.check(read_bytes(file)), "") << "input " << file;
  }
  return files.size();
}

class FuzzReplay : public testing::TestWithParam<Target> {};

TEST_P(FuzzReplay, SeedCorpusKeepsTheInvariants) {
  const fs::path dir = fs::path(TOPO_FUZZ_DIR) / "corpus" / GetParam().name;
  EXPECT_GT(replay(GetParam(), dir), 0u) << "no seed corpus in " << dir;
}

// A target without crashers has no folder (or an empty one): skipped, not passed.
TEST_P(FuzzReplay, RegressionsKeepTheInvariants) {
  const fs::path dir = fs::path(TOPO_FUZZ_DIR) / "regressions" / GetParam().name;
  if (inputs_in(dir).empty()) GTEST_SKIP() << "no regressions kept in " << dir;
  replay(GetParam(), dir);
}

std::string target_name(const testing::TestParamInfo<Target>& param) {
  return param.param.name;
}

INSTANTIATE_TEST_SUITE_P(Parsers, FuzzReplay, testing::ValuesIn(targets), target_name);

}  // namespace

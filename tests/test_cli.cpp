// The shared command-line helpers: the atomic file write leaves either the whole file or
// nothing, never a temporary file.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "topo/cli.hpp"

namespace {

namespace fs = std::filesystem;

fs::path fresh_dir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("topo_test_cli_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

TEST(WriteFileAtomically, WritesTheWholeText) {
  const fs::path dir = fresh_dir("whole");
  const fs::path file = dir / "out.json";
  topo::cli::write_file_atomically(file.string(), "{\"a\": 1}\n");
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_EQ(text.str(), "{\"a\": 1}\n");
  EXPECT_FALSE(fs::exists(dir / "out.json.tmp"));
}

TEST(WriteFileAtomically, ADirectoryInTheWayFailsAndLeavesNothing) {
  const fs::path dir = fresh_dir("directory");
  const fs::path target = dir / "taken";
  fs::create_directories(target);
  EXPECT_THROW(topo::cli::write_file_atomically(target.string(), "x"), std::runtime_error);
  EXPECT_FALSE(fs::exists(dir / "taken.tmp"));
  EXPECT_TRUE(fs::is_directory(target));
}

TEST(WriteFileAtomically, AMissingFolderFailsAndLeavesNothing) {
  const fs::path dir = fresh_dir("missing");
  const fs::path file = dir / "no" / "such" / "out.txt";
  EXPECT_THROW(topo::cli::write_file_atomically(file.string(), "x"), std::runtime_error);
  EXPECT_FALSE(fs::exists(dir / "no"));
}

// The message of the UsageError that check_outputs() throws, "" if none.
std::string output_rejection(const std::vector<std::pair<std::string, std::string>>& outputs) {
  try {
    topo::cli::check_outputs(outputs);
  } catch (const topo::cli::UsageError& e) {
    return e.what();
  }
  return "";
}

TEST(CheckOutputs, EachBadPathIsRefusedNamingTheOption) {
  const fs::path dir = fresh_dir("outputs");
  EXPECT_EQ(output_rejection({{"--json", ""}}), "--json needs a file name");
  EXPECT_EQ(output_rejection({{"--json", dir.string()}}),
            "--json " + dir.string() + ": is a directory");
  const std::string orphan = (dir / "no" / "out.json").string();
  EXPECT_EQ(output_rejection({{"--svg", orphan}}),
            "--svg " + orphan + ": no directory " + (dir / "no").string());
  const std::string file = (dir / "out.json").string();
  EXPECT_EQ(output_rejection({{"--json", file}, {"--svg", (dir / "." / "out.json").string()}}),
            "--svg " + (dir / "." / "out.json").string() + ": the same file as another output");
  EXPECT_EQ(output_rejection({{"--json", file}, {"--svg", (dir / "out.svg").string()}}), "");
  EXPECT_EQ(output_rejection({{"--json", "relative_name.json"}}), "");
  EXPECT_TRUE(fs::is_empty(dir));
}

TEST(ParseSeed, DigitsOnlyUpTo64Bits) {
  EXPECT_EQ(topo::cli::parse_seed("0", "--seed"), 0u);
  EXPECT_EQ(topo::cli::parse_seed("18446744073709551615", "--seed"), UINT64_MAX);
  for (const char* bad : {"", "-1", "1x", "18446744073709551616", "+5", "000000000000000000001"}) {
    try {
      topo::cli::parse_seed(bad, "--seed");
      ADD_FAILURE() << "accepted '" << bad << "'";
    } catch (const topo::cli::UsageError& e) {
      EXPECT_EQ(std::string(e.what()).rfind(std::string("--seed '") + bad + "'", 0), 0u)
          << e.what();
    }
  }
}

}  // namespace

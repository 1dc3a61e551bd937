// The shared command-line helpers: the atomic file write leaves either the whole file or
// nothing, never a temporary file.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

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

}  // namespace

// A fixture for tests that run one of the project's tools as a user does: in a fresh temporary
// folder, with stdout and stderr captured, the exit code as the shell gives it, and the check
// that a usage error exits 2, names what was wrong and writes no output.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "run_tool.hpp"

namespace topo::tb {

using topo_test::ToolRun;
using topo_test::slurp;

class ToolTest : public ::testing::Test {
 protected:
  // `binary`: the tool's path.
  explicit ToolTest(std::string binary) : binary_(std::move(binary)) {}

  std::filesystem::path dir;  // the run's working folder, removed after the test
  void SetUp() override { dir = topo_test::make_temp_dir("topo-tool-test"); }
  void TearDown() override { std::filesystem::remove_all(dir); }

  ToolRun run(const std::string& args) {
    return topo_test::run_tool(topo_test::shell_quote(binary_) + " " + args, dir);
  }

  // Exit 2, the phrase on stderr, and no JSON written.
  void expect_usage_error(const std::string& args, const std::string& phrase) {
    const ToolRun r = run(args + " --json never.json");
    EXPECT_EQ(r.status, 2) << args << ": " << r.err;
    EXPECT_NE(r.err.find(phrase), std::string::npos) << args << ": " << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir / "never.json")) << args;
  }

 private:
  std::string binary_;
};

}  // namespace topo::tb

// A fixture for tests that run one of the project's tools as a user does: in a fresh temporary
// folder, with stdout and stderr captured, the exit code as the shell gives it, and the check
// that a usage error exits 2, names what was wrong and writes no output.
#pragma once

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace topo::tb {

struct ToolRun {
  int status = -1;
  std::string out, err;
};

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

class ToolTest : public ::testing::Test {
 protected:
  // `binary`: the tool's path.
  explicit ToolTest(std::string binary) : binary_(std::move(binary)) {}

  std::filesystem::path dir;  // the run's working folder, removed after the test
  void SetUp() override {
    char pattern[] = "/tmp/topo-tool-test-XXXXXX";
    dir = mkdtemp(pattern);
  }
  void TearDown() override { std::filesystem::remove_all(dir); }

  ToolRun run(const std::string& args) {
    const std::string cmd =
        "cd '" + dir.string() + "' && '" + binary_ + "' " + args + " >stdout 2>stderr";
    const int raw = std::system(cmd.c_str());
    return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, slurp(dir / "stdout"), slurp(dir / "stderr")};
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

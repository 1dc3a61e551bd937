// Running the chain tools as a user would, for the command-line tests of tests/chain/ (through
// tests/common/run_tool.hpp).
#pragma once

#include <filesystem>
#include <fstream>
#include <string>

#include "run_tool.hpp"

namespace topo_test {

namespace fs = std::filesystem;

struct Outcome {
  int status = -1;
  std::string out;  // stdout, then a line "--stderr--", then stderr
};

inline Outcome run(const std::string& command) {
  const ToolRun r = run_tool(command);
  return {r.status, r.out + "\n--stderr--\n" + r.err};
}

inline fs::path temp_dir() { return make_temp_dir("topo_chain_cli"); }

inline void write(const fs::path& p, const std::string& text) { std::ofstream(p) << text; }

}  // namespace topo_test

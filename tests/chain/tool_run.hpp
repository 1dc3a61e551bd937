// Running the chain tools as a user would, for the command-line tests of tests/chain/.
#pragma once

#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>

namespace topo_test {

namespace fs = std::filesystem;

struct Outcome {
  int status = -1;
  std::string out;  // stdout, then a line "--stderr--", then stderr
};

// Runs a command; stdout captured, stderr to a file whose text is appended to `out` after a
// marker line.
inline Outcome run(const std::string& command) {
  const fs::path err = fs::temp_directory_path() /
                       ("topo_chain_cli_stderr_" + std::to_string(std::random_device{}()));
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
  fs::remove(err);
  return r;
}

inline fs::path temp_dir() {
  const fs::path d = fs::temp_directory_path() /
                     ("topo_chain_cli_" + std::to_string(std::random_device{}()));
  fs::create_directories(d);
  return d;
}

inline void write(const fs::path& p, const std::string& text) { std::ofstream(p) << text; }

inline std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

}  // namespace topo_test

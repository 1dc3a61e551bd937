// Running one of the project's tools as a user does, for the command-line tests: the shell
// command in a given folder, its stdout and stderr captured apart, the exit code as the shell
// gives it. The one helper of its kind (tests/CMakeLists.txt: topo_test_run_tool).
#pragma once

#include <stdlib.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>

namespace topo_test {

struct ToolRun {
  int status = -1;  // exit code, -1 if the tool did not exit normally (a signal)
  std::string out;  // stdout
  std::string err;  // stderr
};

inline std::string slurp(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// `text` in single quotes for the shell.
inline std::string shell_quote(const std::string& text) {
  std::string quoted = "'";
  for (char c : text) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

// A fresh folder under the system's temporary folder; the caller removes it.
inline std::filesystem::path make_temp_dir(const std::string& prefix = "topo-test") {
  std::string pattern = (std::filesystem::temp_directory_path() / (prefix + "-XXXXXX")).string();
  if (!mkdtemp(pattern.data())) throw std::runtime_error("mkdtemp failed for " + pattern);
  return pattern;
}

// Runs `command` (a shell command line, its arguments quoted where needed) with `cwd` as its
// working folder (the current one if empty).
inline ToolRun run_tool(const std::string& command, const std::filesystem::path& cwd = {}) {
  const std::filesystem::path capture = make_temp_dir("topo-tool-run");
  const std::string out = (capture / "stdout").string();
  const std::string err = (capture / "stderr").string();
  std::string line = "(" + command + ") >" + shell_quote(out) + " 2>" + shell_quote(err);
  if (!cwd.empty()) line = "cd " + shell_quote(cwd.string()) + " && " + line;
  const int raw = std::system(line.c_str());
  ToolRun r;
  r.status = raw != -1 && WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  r.out = slurp(out);
  r.err = slurp(err);
  std::filesystem::remove_all(capture);
  return r;
}

}  // namespace topo_test

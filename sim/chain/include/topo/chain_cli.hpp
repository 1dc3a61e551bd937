// Checks of command-line values that topo-sim and topo-filter share. Each throws
// topo::cli::UsageError (exit 2) with a message naming the option, before any work is done,
// so that a bad command line never costs a run or leaves a file behind.
#pragma once

#include <cstdint>
#include <filesystem>
#include <set>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "topo/cli.hpp"

namespace topo::chain::cli_checks {

// A seed: decimal digits only. (Boost's lexical_cast turns "-1" into 2^64 - 1 for an
// unsigned option, so the value is taken as text.)
inline std::uint64_t parse_seed(const std::string& text, const std::string& option) {
  const bool digits = !text.empty() && text.size() <= 20 &&
                      text.find_first_not_of("0123456789") == std::string::npos;
  try {
    if (digits) return std::stoull(text);
  } catch (const std::out_of_range&) {
  }
  throw topo::cli::UsageError(option + " '" + text + "': expected an integer from 0 to " +
                              std::to_string(UINT64_MAX));
}

// A file to write: a name, not a directory, in a directory that exists.
inline void check_output_path(const std::string& path, const std::string& option) {
  namespace fs = std::filesystem;
  if (path.empty()) throw topo::cli::UsageError(option + " needs a file name");
  std::error_code ec;
  if (fs::is_directory(path, ec))
    throw topo::cli::UsageError(option + " " + path + ": is a directory");
  const fs::path parent = fs::path(path).parent_path();
  if (!parent.empty() && !fs::is_directory(parent, ec))
    throw topo::cli::UsageError(option + " " + path + ": no directory " + parent.string());
}

// (option, path) of every output given: each checked, and no two the same file.
inline void check_outputs(const std::vector<std::pair<std::string, std::string>>& outputs) {
  std::set<std::filesystem::path> seen;
  for (const auto& [option, path] : outputs) {
    check_output_path(path, option);
    if (!seen.insert(std::filesystem::absolute(path).lexically_normal()).second)
      throw topo::cli::UsageError(option + " " + path + ": the same file as another output");
  }
}

// A finite value in [lo, hi] (NaN and infinities fail).
inline void check_range(double v, double lo, double hi, const std::string& what) {
  if (!(v >= lo && v <= hi)) throw topo::cli::UsageError(what);
}

}  // namespace topo::chain::cli_checks

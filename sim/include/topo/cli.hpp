// Small pieces every command-line tool of the project shares: parsing with --help and the
// usage-error exit code, and writing an output file whole or not at all.
#pragma once

#include <boost/program_options.hpp>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "topo/tables.hpp"

namespace topo::cli {

inline constexpr int exit_ok = 0;
inline constexpr int exit_failed = 1;  // the run found a problem (mismatch, bad data, ...)
inline constexpr int exit_usage = 2;   // the command line was wrong

// A wrong command line (an option's value out of range, a missing input): exit_usage.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The main() of a tool: `parse(argc, argv, help)` returns the options (setting `help` when it
// printed --help), `run(options)` the exit code. Usage errors and std::invalid_argument exit
// with exit_usage, bad table data and every other failure with exit_failed; each with one
// line on stderr naming the tool.
template <class Parse, class Run>
int guarded_main(const char* tool, int argc, char** argv, Parse parse, Run run) {
  auto fail = [&](const std::exception& e, int code, const char* hint) {
    std::cerr << tool << ": " << e.what() << hint << "\n";
    return code;
  };
  try {
    bool help = false;
    auto options = parse(argc, argv, help);
    if (help) return exit_ok;
    try {
      return run(options);
    } catch (const TableError& e) {
      return fail(e, exit_failed, "");
    } catch (const std::invalid_argument& e) {
      return fail(e, exit_usage, "");
    }
  } catch (const UsageError& e) {
    return fail(e, exit_usage, " (see --help)");
  } catch (const std::exception& e) {
    return fail(e, exit_failed, "");
  }
}

// Stores the command line in `vm`; a word that is no option (this parser takes no positional
// arguments) is an error, not silently dropped.
inline void store_options(int argc, char** argv,
                          const boost::program_options::options_description& options,
                          boost::program_options::variables_map& vm) {
  namespace po = boost::program_options;
  const po::parsed_options parsed =
      po::command_line_parser(argc, argv).options(options).allow_unregistered().run();
  po::store(parsed, vm);  // first: a bad value names its option
  const std::vector<std::string> stray =
      po::collect_unrecognized(parsed.options, po::include_positional);
  if (!stray.empty()) {
    const bool dashed = stray.front().rfind('-', 0) == 0;
    throw po::error(std::string(dashed ? "unrecognised option '" : "unexpected argument '") +
                    stray.front() + "'");
  }
}

// Stores and checks the command line in `vm`, the words that are no option going to
// `positional` (without it, a stray word is an error as in store_options); a bad command line
// throws UsageError. Returns whether --help was given.
inline bool store_or_usage_error(int argc, char** argv,
                                 const boost::program_options::options_description& options,
                                 const boost::program_options::positional_options_description*
                                     positional,
                                 boost::program_options::variables_map& vm) {
  namespace po = boost::program_options;
  try {
    if (positional)
      po::store(po::command_line_parser(argc, argv).options(options).positional(*positional).run(),
                vm);
    else
      store_options(argc, argv, options, vm);
    po::notify(vm);
  } catch (const po::error& e) {
    throw UsageError(e.what());
  }
  return vm.count("help") > 0;
}

// A seed: decimal digits only. (Boost's lexical_cast turns "-1" into 2^64 - 1 for an
// unsigned option, so the value is taken as text.)
inline std::uint64_t parse_seed(const std::string& text, const std::string& option) {
  const bool digits = !text.empty() && text.size() <= 20 &&
                      text.find_first_not_of("0123456789") == std::string::npos;
  try {
    if (digits) return std::stoull(text);
  } catch (const std::out_of_range&) {
  }
  throw UsageError(option + " '" + text + "': expected an integer from 0 to " +
                   std::to_string(UINT64_MAX));
}

// A file to write: a name, not a directory, in a directory that exists.
inline void check_output_path(const std::string& path, const std::string& option) {
  namespace fs = std::filesystem;
  if (path.empty()) throw UsageError(option + " needs a file name");
  std::error_code ec;
  if (fs::is_directory(path, ec)) throw UsageError(option + " " + path + ": is a directory");
  const fs::path parent = fs::path(path).parent_path();
  if (!parent.empty() && !fs::is_directory(parent, ec))
    throw UsageError(option + " " + path + ": no directory " + parent.string());
}

// (option, path) of every output given: each checked, and no two the same file.
inline void check_outputs(const std::vector<std::pair<std::string, std::string>>& outputs) {
  std::set<std::filesystem::path> seen;
  for (const auto& [option, path] : outputs) {
    check_output_path(path, option);
    if (!seen.insert(std::filesystem::absolute(path).lexically_normal()).second)
      throw UsageError(option + " " + path + ": the same file as another output");
  }
}

// A finite value in [lo, hi] (NaN and infinities fail); `what` is the message otherwise.
inline void check_range(double v, double lo, double hi, const std::string& what) {
  if (!(v >= lo && v <= hi)) throw UsageError(what);
}

// Parses the command line into `vm`. Returns an exit code when the tool should stop: exit_ok
// after printing --help, exit_usage (with a message naming the option) on a bad command line.
inline std::optional<int> parse(int argc, char** argv,
                                const boost::program_options::options_description& options,
                                const std::string& tool,
                                boost::program_options::variables_map& vm) {
  namespace po = boost::program_options;
  try {
    store_options(argc, argv, options, vm);
    if (vm.count("help")) {
      std::cout << options << "\n";
      return exit_ok;
    }
    po::notify(vm);
  } catch (const po::error& e) {
    std::cerr << tool << ": " << e.what() << " (see --help)\n";
    return exit_usage;
  }
  return std::nullopt;
}

// Writes `text` to `path` through a temporary file and a rename, so that a reader never sees
// a half-written file and a failed run leaves none behind.
inline void write_file_atomically(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary);
    out << text;
    if (!out.flush()) {
      std::filesystem::remove(tmp);
      throw std::runtime_error(path + ": cannot write");
    }
  }
  std::error_code renamed;
  std::filesystem::rename(tmp, path, renamed);
  if (renamed) {  // e.g. the path is a directory: leave nothing behind
    std::error_code ignored;
    std::filesystem::remove(tmp, ignored);
    throw std::runtime_error(path + ": cannot write (" + renamed.message() + ")");
  }
}

}  // namespace topo::cli

// Small pieces every command-line tool of the project shares: parsing with --help and the
// usage-error exit code, and writing an output file whole or not at all.
#pragma once

#include <boost/program_options.hpp>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <stdexcept>
#include <string>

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

// Parses the command line into `vm`. Returns an exit code when the tool should stop: exit_ok
// after printing --help, exit_usage (with a message naming the option) on a bad command line.
inline std::optional<int> parse(int argc, char** argv,
                                const boost::program_options::options_description& options,
                                const std::string& tool,
                                boost::program_options::variables_map& vm) {
  namespace po = boost::program_options;
  try {
    po::store(po::parse_command_line(argc, argv, options), vm);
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
  std::filesystem::rename(tmp, path);
}

}  // namespace topo::cli

#include "topo_tb/verilated_coverage.hpp"

#include <unistd.h>
#include <verilated.h>
#include <verilated_cov.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <mutex>
#include <sstream>
#include <string>

#ifndef TOPO_VERILATED_COVERAGE_DIR
#error "TOPO_VERILATED_COVERAGE_DIR (the coverage build's raw folder) is not defined"
#endif

namespace topo::tb {

namespace {

struct Count {
  std::uint64_t sum = 0;
  std::uint64_t max = 0;
};

// The process's totals, written when the process ends.
class Totals {
 public:
  ~Totals() {
    std::lock_guard<std::mutex> lock(mutex_);
    if (points_.empty()) return;
    const std::string stem = std::string(TOPO_VERILATED_COVERAGE_DIR) + "/" + program() + "-" +
                             std::to_string(::getpid());
    write(stem + ".dat", &Count::sum);
    write(stem + ".max", &Count::max);
  }

  void add(VerilatedContext& context) {
    std::lock_guard<std::mutex> lock(mutex_);
    // Verilator writes its points to a file only; it is read back and removed.
    const std::string tmp = std::string(TOPO_VERILATED_COVERAGE_DIR) + "/.collect-" +
                            std::to_string(::getpid()) + ".dat";
    // Per instance: Verilator would otherwise add up the points of every instance of a module
    // (the board's 41 counters) into one, and a sum says nothing of the directions.
    context.coveragep()->forcePerInstance(true);
    context.coveragep()->write(tmp.c_str());
    std::ifstream in(tmp);
    std::string line;
    while (std::getline(in, line)) {
      // C '<key>' <count>
      if (line.size() < 4 || line[0] != 'C') continue;
      const std::size_t close = line.rfind('\'');
      if (close == std::string::npos || close < 3) continue;
      const std::string key = line.substr(3, close - 3);
      const std::uint64_t n = std::stoull(line.substr(close + 1));
      Count& c = points_[key];
      c.sum += n;
      c.max = std::max(c.max, n);
    }
    in.close();
    std::remove(tmp.c_str());
  }

 private:
  static std::string program() {
    std::ifstream comm("/proc/self/comm");
    std::string name;
    std::getline(comm, name);
    return name.empty() ? "process" : name;
  }

  void write(const std::string& path, std::uint64_t Count::*field) const {
    std::ofstream out(path);
    out << "# SystemC::Coverage-3\n";
    for (const auto& [key, c] : points_) out << "C '" << key << "' " << c.*field << "\n";
    if (!out) std::cerr << "topo coverage: cannot write " << path << "\n";
  }

  std::mutex mutex_;
  std::map<std::string, Count> points_;
};

Totals& totals() {
  static Totals t;
  return t;
}

}  // namespace

void collect_verilated_coverage(VerilatedContext& context) { totals().add(context); }

}  // namespace topo::tb

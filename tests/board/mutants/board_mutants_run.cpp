// The board's mutants from the command line, for debugging (the product tool is topo-mutants):
//   board_mutants_run --list               the drawn list
//   board_mutants_run --id N [--check C]   one mutant (0: the unmutated board)
//   board_mutants_run --all                every mutant, one line each, and the totals
//   board_mutants_run --sample N --seed S  a seeded sample of N
//   board_mutants_run --equiv N [--depth D]  the equivalence proof of mutant N
// Exit code: 0 when every mutant run was killed (for --id 0: not killed), 1 otherwise, 2 on bad
// arguments.
#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <iostream>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "board_mutants.hpp"

namespace bm = topo::board_mutants;

namespace {

int usage(const std::string& why) {
  std::cerr << "board_mutants_run: " << why
            << "\nusage: board_mutants_run --list | --id N [--check C] | --all | --sample N "
               "--seed S | --equiv N [--depth D]\n";
  return 2;
}

bool to_int(const std::string& s, int& out) {
  try {
    std::size_t n = 0;
    out = std::stoi(s, &n);
    return n == s.size();
  } catch (const std::exception&) {
    return false;
  }
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  std::map<std::string, std::string> opt;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "--list" || a == "--all") {
      opt[a] = "";
    } else if (a == "--id" || a == "--check" || a == "--sample" || a == "--seed" ||
               a == "--equiv" || a == "--depth") {
      if (i + 1 >= args.size()) return usage(a + " needs a value");
      opt[a] = args[++i];
    } else {
      return usage("unknown argument " + a);
    }
  }
  const auto& list = bm::board_mutants();
  const auto num = [&](const std::string& key, int& out) {
    return opt.count(key) && to_int(opt[key], out);
  };
  try {
    if (opt.count("--list")) {
      for (const auto& m : list)
        std::cout << m.id << ' ' << m.module << ' ' << m.kind << ' ' << m.signal << '\n';
      return 0;
    }
    int id = 0;
    if (opt.count("--equiv")) {
      if (!num("--equiv", id)) return usage("--equiv needs an id");
      int depth = 0;
      if (opt.count("--depth") && !num("--depth", depth)) return usage("--depth needs a number");
      const bm::EquivResult r = bm::prove_board_mutant_equivalent(id, depth);
      std::cout << "mutant " << id << ": " << bm::to_string(r.verdict) << " (" << r.method
                << ") " << r.detail << "\nlog: " << r.log << '\n';
      return r.verdict == bm::EquivResult::Verdict::equivalent ? 0 : 1;
    }
    std::vector<int> ids;
    if (opt.count("--id")) {
      if (!num("--id", id)) return usage("--id needs a number");
      ids.push_back(id);
    } else if (opt.count("--all")) {
      for (const auto& m : list) ids.push_back(m.id);
    } else if (opt.count("--sample")) {
      int n = 0, seed = 0;
      if (!num("--sample", n) || !num("--seed", seed)) return usage("--sample N needs --seed S");
      for (const auto& m : list) ids.push_back(m.id);
      std::mt19937 rng(static_cast<unsigned>(seed));
      // Fisher-Yates with the engine's own numbers (std::shuffle's draws are the library's).
      for (std::size_t i = ids.size(); i > 1; --i) std::swap(ids[i - 1], ids[rng() % i]);
      ids.resize(std::min<std::size_t>(ids.size(), static_cast<std::size_t>(n)));
      std::sort(ids.begin(), ids.end());
    } else {
      return usage("nothing to do");
    }
    const auto t0 = std::chrono::steady_clock::now();
    int killed = 0;
    std::vector<int> survivors;
    std::map<std::string, int> by_check;
    for (int m : ids) {
      const auto t = std::chrono::steady_clock::now();
      const bm::MutantResult r = bm::run_board_mutant(m, opt.count("--check") ? opt["--check"] : "");
      const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
      const std::string what =
          m == 0 ? std::string("unmutated")
                 : list.at(static_cast<std::size_t>(m - 1)).module + " " +
                       list.at(static_cast<std::size_t>(m - 1)).kind + " " +
                       list.at(static_cast<std::size_t>(m - 1)).signal;
      std::cout << m << ' ' << (r.killed ? "killed" : "SURVIVED") << ' ' << what << " | "
                << r.check << ": " << r.detail << " | " << r.cycles << " cycles, " << s << " s"
                << std::endl;
      if (r.killed) {
        ++killed;
        ++by_check[r.check];
      } else {
        survivors.push_back(m);
      }
    }
    const double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::cout << ids.size() << " run, " << killed << " killed, " << survivors.size()
              << " survived, " << total << " s\n";
    for (const auto& [c, n] : by_check) std::cout << "  killed by " << c << ": " << n << '\n';
    if (!survivors.empty()) {
      std::cout << "survivors:";
      for (int s : survivors) std::cout << ' ' << s;
      std::cout << '\n';
    }
    if (ids.size() == 1 && ids[0] == 0) return killed == 0 ? 0 : 1;
    return survivors.empty() ? 0 : 1;
  } catch (const std::exception& e) {
    std::cerr << "board_mutants_run: " << e.what() << '\n';
    return 2;
  }
}

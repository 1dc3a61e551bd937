// topo-coverage-summary: the coverage build's figures (tests/coverage/CMakeLists.txt runs it from
// the coverage-report target; docs/verification.md "Coverage").
//
// Toggle: the flip-flops (signals named *_q) of the given Verilog files (the cores and the board
// top with its counter and DDR modules), one point per bit and instance, read from the
// per-process .max files that tb/'s collect_verilated_coverage() writes (per point, the largest
// count of one model). Verilator counts a toggle point's changes from 0, so a model's count of 2
// or more means the bit went 0->1 and 1->0; a point is "hit both ways" when some model counted 2.
// The core's points are named by its module (the same core alone and inside the board are one
// design), every other point by its instance below the board top.
//
// Waivers (--waivers): one per line, "<pattern> | <why> | <the proof or test that covers it>",
// '#' starts a comment; the pattern matches point names ("<scope>:<signal>[bit]") with '*' for
// any characters. Fails (exit 1) when a point is neither hit both ways nor waived, when a waiver
// matches no such point, or when the waived points reach 1% of all.
//
// C++: gcovr's --json-summary (--gcovr-json), lines and branches summed per folder (the first two
// parts of the path below the source folder, or the first for a file directly in it), a folder
// of --folder-gcov-json from gcov's own JSON of the objects it is measured over (sim/include over
// sim/'s own objects; a line's arcs merged over the objects, the exception arcs left out);
// fails when a folder of --branch-goal is below --branch-goal-pct.
#include <boost/program_options.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;
namespace po = boost::program_options;

namespace {

constexpr int exit_ok = 0;
constexpr int exit_failed = 1;
constexpr int exit_usage = 2;
// The waivers' share of the points must stay below this (the issue's "under 1%").
constexpr double max_waived_share = 0.01;

struct Failure : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// The fields of a Verilator coverage key: \001 starts a field name, \002 its value.
std::map<std::string, std::string> key_fields(const std::string& key) {
  std::map<std::string, std::string> f;
  std::size_t i = 0;
  while (i < key.size()) {
    if (key[i] != '\001') {
      ++i;
      continue;
    }
    const std::size_t eq = key.find('\002', i);
    if (eq == std::string::npos) break;
    std::size_t end = key.find('\001', eq);
    if (end == std::string::npos) end = key.size();
    f[key.substr(i + 1, eq - i - 1)] = key.substr(eq + 1, end - eq - 1);
    i = end;
  }
  return f;
}

// '*' matches any run of characters; everything else matches itself.
bool glob_match(const std::string& pattern, const std::string& text) {
  std::size_t p = 0, t = 0, star = std::string::npos, mark = 0;
  while (t < text.size()) {
    if (p < pattern.size() && pattern[p] == '*') {
      star = p++;
      mark = t;
    } else if (p < pattern.size() && pattern[p] == text[t]) {
      ++p;
      ++t;
    } else if (star != std::string::npos) {
      p = star + 1;
      t = ++mark;
    } else {
      return false;
    }
  }
  while (p < pattern.size() && pattern[p] == '*') ++p;
  return p == pattern.size();
}

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t\r") - b + 1);
}

struct Waiver {
  std::string where;  // file:line
  std::string pattern;
  std::string why;
  std::string covered_by;
  int matched = 0;  // points not hit both ways it waives
};

std::vector<Waiver> read_waivers(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw Failure(path + ": cannot read the waiver file");
  std::vector<Waiver> waivers;
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    const std::string body = trim(line.substr(0, line.find('#')));
    if (body.empty()) continue;
    std::vector<std::string> parts;
    std::stringstream ss(body);
    for (std::string part; std::getline(ss, part, '|');) parts.push_back(trim(part));
    const std::string where = path + ":" + std::to_string(n);
    if (parts.size() != 3 || parts[0].empty() || parts[1].empty() || parts[2].empty())
      throw Failure(where + ": a waiver is \"<pattern> | <why> | <the proof or test that covers "
                            "it>\", all three given");
    waivers.push_back({where, parts[0], parts[1], parts[2], 0});
  }
  return waivers;
}

struct Options {
  std::string raw_dir, source_dir, waivers, gcovr_json, json, misses;
  std::vector<std::string> flop_files, branch_goal, folder_gcov_json;
  double branch_goal_pct = 95.0;
};

double pct(std::uint64_t covered, std::uint64_t total) {
  if (total == 0) return 100.0;
  return std::round(10000.0 * static_cast<double>(covered) / static_cast<double>(total)) / 100.0;
}

int run(const Options& o) {
  bool failed = false;
  // --- Toggle ---
  std::set<std::string> flop_files;
  for (const auto& f : o.flop_files) flop_files.insert(fs::weakly_canonical(f).string());
  static const std::regex flop_signal(R"(^[A-Za-z0-9_]*_q(\[[0-9]+\])?$)");
  std::map<std::string, std::uint64_t> points;  // name -> largest count of one model
  std::set<std::string> core_modules;
  int files = 0;
  if (!fs::is_directory(o.raw_dir)) throw Failure(o.raw_dir + ": no such folder (run ctest first)");
  for (const auto& entry : fs::directory_iterator(o.raw_dir)) {
    if (entry.path().extension() != ".max") continue;
    ++files;
    std::ifstream in(entry.path());
    std::string line;
    for (int n = 1; std::getline(in, line); ++n) {
      if (line.empty() || line[0] == '#') continue;
      const std::size_t close = line.rfind('\'');
      if (line.rfind("C '", 0) != 0 || close == std::string::npos || close < 3)
        throw Failure(entry.path().string() + ":" + std::to_string(n) +
                      ": not a coverage point line (C '<key>' <count>)");
      auto f = key_fields(line.substr(3, close - 3));
      const std::string& page = f["page"];
      if (page.rfind("v_toggle/", 0) != 0) continue;
      if (!flop_files.count(fs::weakly_canonical(f["f"]).string())) continue;
      if (!std::regex_match(f["o"], flop_signal)) continue;
      const std::string module = page.substr(std::string("v_toggle/").size());
      std::string scope;
      if (module.rfind("topo_veto_core_", 0) == 0) {
        scope = module;  // the core: one design wherever it is instantiated
        core_modules.insert(module);
      } else {
        const std::string& h = f["h"];  // <harness>.<board top>...
        const std::size_t dot = h.find('.');
        scope = dot == std::string::npos ? h : h.substr(dot + 1);
      }
      const std::uint64_t count = std::stoull(line.substr(close + 1));
      std::uint64_t& best = points[scope + ":" + f["o"]];
      best = std::max(best, count);
    }
  }
  if (points.empty())
    throw Failure(o.raw_dir + ": no toggle point of the given flip-flops in " +
                  std::to_string(files) + " .max files (run ctest in the coverage build first)");

  std::vector<Waiver> waivers = read_waivers(o.waivers);
  std::uint64_t hit = 0, waived = 0;
  std::vector<std::string> misses;
  for (const auto& [name, count] : points) {
    if (count >= 2) {
      ++hit;
      continue;
    }
    bool is_waived = false;
    for (auto& w : waivers)
      if (glob_match(w.pattern, name)) {
        ++w.matched;
        is_waived = true;
      }
    if (is_waived)
      ++waived;
    else
      misses.push_back(name + (count == 0 ? " (never changed)" : " (0->1 only)"));
  }
  const std::uint64_t total = points.size();
  std::cout << "toggle: " << total << " flip-flop bits (cores: ";
  for (const auto& m : core_modules) std::cout << m << " ";
  std::cout << "and the board top), " << hit << " hit both ways, " << waived << " waived, "
            << misses.size() << " missed\n";
  for (const auto& m : misses) std::cout << "  missed: " << m << "\n";
  if (!misses.empty()) {
    std::cerr << "topo-coverage-summary: " << misses.size()
              << " flip-flop bits not seen both ways and not waived (listed above)\n";
    failed = true;
  }
  for (const auto& w : waivers)
    if (w.matched == 0) {
      std::cerr << w.where << ": the waiver '" << w.pattern
                << "' matches no point that is not hit both ways: remove it\n";
      failed = true;
    }
  if (static_cast<double>(waived) >= max_waived_share * static_cast<double>(total)) {
    std::cerr << "topo-coverage-summary: " << waived << " waived points of " << total
              << " reach " << max_waived_share * 100 << "%\n";
    failed = true;
  }
  if (!o.misses.empty()) {
    std::ofstream out(o.misses);
    for (const auto& m : misses) out << m << "\n";
  }

  // --- C++ ---
  std::ifstream gin(o.gcovr_json);
  if (!gin) throw Failure(o.gcovr_json + ": cannot read gcovr's summary");
  nlohmann::json g;
  try {
    gin >> g;
  } catch (const nlohmann::json::exception& e) {
    throw Failure(o.gcovr_json + ": " + e.what());
  }
  struct Sums {
    std::uint64_t lines = 0, lines_hit = 0, branches = 0, branches_hit = 0;
  };
  const auto sums_per_folder = [&](const nlohmann::json& summary) {
    std::map<std::string, Sums> folders;
    for (const auto& file : summary.at("files")) {
      fs::path rel = fs::path(file.at("filename").get<std::string>());
      if (rel.is_absolute()) rel = rel.lexically_relative(o.source_dir);
      auto it = rel.begin();
      if (it == rel.end()) continue;
      std::string folder = it->string();
      if (++it != rel.end() && std::next(it) != rel.end()) folder += "/" + it->string();
      Sums& s = folders[folder];
      s.lines += file.at("line_total").get<std::uint64_t>();
      s.lines_hit += file.at("line_covered").get<std::uint64_t>();
      s.branches += file.at("branch_total").get<std::uint64_t>();
      s.branches_hit += file.at("branch_covered").get<std::uint64_t>();
    }
    return folders;
  };
  std::map<std::string, Sums> folders = sums_per_folder(g);
  // A folder measured over other objects (--folder-gcov-json FOLDER=DIR): its figures from
  // gcov's JSON intermediate format of each object (gcov --json-format --stdout, one *.json per
  // object in DIR). A header's line is compiled into each object that includes it; its arcs are
  // merged over the objects by position (the same source, the same arcs), an arc counting as
  // taken when any object took it. Arcs that gcov flags "throw" (the exception edges of calls)
  // are left out, as gcovr's --exclude-throw-branches does: gcov's JSON flags them whether or
  // not their block ran, its text output (gcovr's input) only where it ran.
  for (const std::string& spec : o.folder_gcov_json) {
    const std::size_t eq = spec.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == spec.size())
      throw Failure("--folder-gcov-json " + spec + ": expected FOLDER=DIR");
    const std::string folder = spec.substr(0, eq), dir = spec.substr(eq + 1);
    if (!fs::is_directory(dir))
      throw Failure("--folder-gcov-json " + spec + ": " + dir + " is no folder");
    struct Line {
      std::uint64_t count = 0;
      std::vector<bool> taken;  // the arcs that are no exception edges, in gcov's order
    };
    std::map<std::pair<std::string, std::uint64_t>, Line> lines;
    const fs::path source = fs::weakly_canonical(o.source_dir);
    int objects = 0;
    for (const auto& entry : fs::directory_iterator(dir)) {
      if (entry.path().extension() != ".json") continue;
      std::ifstream in(entry.path());
      std::string text;
      for (int n = 1; std::getline(in, text); ++n) {
        if (trim(text).empty()) continue;
        nlohmann::json doc;
        try {
          doc = nlohmann::json::parse(text);
          ++objects;
          const fs::path cwd = doc.value("current_working_directory", std::string());
          for (const auto& file : doc.at("files")) {
            fs::path path = file.at("file").get<std::string>();
            if (path.is_relative()) path = cwd / path;
            const fs::path rel = path.lexically_normal().lexically_relative(source);
            if (rel.empty() || *rel.begin() == "..") continue;
            const std::string name = rel.generic_string();
            if (name.rfind(folder + "/", 0) != 0) continue;
            for (const auto& l : file.at("lines")) {
              Line& line = lines[{name, l.at("line_number").get<std::uint64_t>()}];
              line.count += l.at("count").get<std::uint64_t>();
              std::size_t i = 0;
              for (const auto& b : l.value("branches", nlohmann::json::array())) {
                if (b.at("throw").get<bool>()) continue;
                if (line.taken.size() <= i) line.taken.resize(i + 1, false);
                if (b.at("count").get<std::uint64_t>() > 0) line.taken[i] = true;
                ++i;
              }
            }
          }
        } catch (const nlohmann::json::exception& e) {
          throw Failure(entry.path().string() + ":" + std::to_string(n) +
                        ": not gcov's JSON (--folder-gcov-json): " + e.what());
        }
      }
    }
    if (lines.empty())
      throw Failure("--folder-gcov-json " + spec + ": no line of " + folder + " in " +
                    std::to_string(objects) + " objects' gcov data");
    Sums s;
    for (const auto& [key, line] : lines) {
      ++s.lines;
      s.lines_hit += line.count > 0;
      s.branches += line.taken.size();
      s.branches_hit += static_cast<std::uint64_t>(
          std::count(line.taken.begin(), line.taken.end(), true));
    }
    folders[folder] = s;
  }
  nlohmann::ordered_json cpp = nlohmann::ordered_json::object();
  for (const auto& [folder, s] : folders) {
    cpp[folder] = {{"lines", pct(s.lines_hit, s.lines)},
                   {"branches", pct(s.branches_hit, s.branches)}};
    std::cout << "C++ " << folder << ": lines " << pct(s.lines_hit, s.lines) << "% ("
              << s.lines_hit << "/" << s.lines << "), branches " << pct(s.branches_hit, s.branches)
              << "% (" << s.branches_hit << "/" << s.branches << ")\n";
  }
  for (const auto& folder : o.branch_goal) {
    const auto it = folders.find(folder);
    if (it == folders.end()) {
      std::cerr << "topo-coverage-summary: --branch-goal " << folder
                << ": no file of that folder in gcovr's summary\n";
      failed = true;
    } else if (pct(it->second.branches_hit, it->second.branches) < o.branch_goal_pct) {
      std::cerr << "topo-coverage-summary: branch coverage of " << folder << " is "
                << pct(it->second.branches_hit, it->second.branches) << "%, below "
                << o.branch_goal_pct << "%\n";
      failed = true;
    }
  }

  const nlohmann::ordered_json summary = {
      {"toggle", {{"total", total}, {"hit_both_ways", hit}, {"waived", waived}}}, {"cpp", cpp}};
  const std::string tmp = o.json + ".tmp";
  {
    std::ofstream out(tmp);
    out << summary.dump(2) << "\n";
    if (!out.flush()) throw Failure(o.json + ": cannot write");
  }
  fs::rename(tmp, o.json);
  std::cout << "wrote " << o.json << "\n";
  return failed ? exit_failed : exit_ok;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  po::options_description desc("topo-coverage-summary: the coverage build's summary.json");
  desc.add_options()("help", "this help")(
      "raw-dir", po::value(&o.raw_dir)->required(),
      "folder of the per-process Verilator counts (<program>-<pid>.max)")(
      "source-dir", po::value(&o.source_dir)->required(), "the project's source folder")(
      "flop-file", po::value(&o.flop_files)->required(),
      "a Verilog file whose *_q signals are counted (repeatable)")(
      "waivers", po::value(&o.waivers)->required(), "the toggle waiver file")(
      "gcovr-json", po::value(&o.gcovr_json)->required(), "gcovr's --json-summary output")(
      "branch-goal", po::value(&o.branch_goal), "a folder held to --branch-goal-pct (repeatable)")(
      "branch-goal-pct", po::value(&o.branch_goal_pct)->default_value(95.0),
      "the least branch coverage of a --branch-goal folder, %")(
      "folder-gcov-json", po::value(&o.folder_gcov_json),
      "FOLDER=DIR: that folder's figures from the gcov --json-format files in DIR instead "
      "(repeatable)")(
      "json", po::value(&o.json)->required(), "the summary.json to write")(
      "misses", po::value(&o.misses), "also write the missed toggle points to this file");
  po::variables_map vm;
  try {
    po::store(po::parse_command_line(argc, argv, desc), vm);
    if (vm.count("help")) {
      std::cout << desc << "\n";
      return exit_ok;
    }
    po::notify(vm);
  } catch (const po::error& e) {
    std::cerr << "topo-coverage-summary: " << e.what() << " (see --help)\n";
    return exit_usage;
  }
  try {
    return run(o);
  } catch (const std::exception& e) {
    std::cerr << "topo-coverage-summary: " << e.what() << "\n";
    return exit_failed;
  }
}

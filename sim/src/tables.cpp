// Loading and validation of the table files (tables/*.txt). Every check reports the file and
// line it concerns, so that a typo in a table is found at once.
#include "topo/tables.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <utility>

#ifndef TOPO_TABLES_DIR
#error "TOPO_TABLES_DIR must be defined by the build (the project's tables/ directory)"
#endif
#ifndef TOPO_INSTALLED_TABLES_FROM_BIN
#error "TOPO_INSTALLED_TABLES_FROM_BIN must be defined by the build (e.g. ../share/topo/tables)"
#endif

namespace topo {

// ---------------------------------------------------------------------------------------------
// Plain data types

bool Geometry::are_neighbours(int a, int b) const {
  const auto& list = cells.at(a).neighbours;
  return std::find(list.begin(), list.end(), b) != list.end();
}

LatticePoint lattice_position(const Macrocell& cell) {
  return {cell.q + cell.r / 2.0, cell.r * std::sqrt(3.0) / 2.0};
}

double accidental_rejection(int combinations) {
  constexpr int all_pairs = n_macrocells * n_macrocells;
  return static_cast<double>(all_pairs - combinations) / all_pairs;
}

Pattern Geometry::neighbourhood(int m) const {
  Pattern result;
  result.set(m);
  for (int n : cells.at(m).neighbours) result.set(n);
  return result;
}

bool AzBin::contains(double az_deg_wrapped) const {
  if (from_deg < to_deg) return az_deg_wrapped >= from_deg && az_deg_wrapped < to_deg;
  // Wraps through North (349-19): the union of [from, 360) and [0, to).
  return az_deg_wrapped >= from_deg || az_deg_wrapped < to_deg;
}

std::string AzBin::label() const {
  return std::to_string(from_deg) + "-" + std::to_string(to_deg);
}

double wrap_az_deg(double az_deg) {
  double wrapped = std::fmod(az_deg, 360.0);
  if (wrapped < 0.0) wrapped += 360.0;
  // A tiny negative input rounds up to exactly 360 after the addition; 360 is North = 0.
  if (wrapped >= 360.0) wrapped = 0.0;
  return wrapped;
}

int AzBins::bin_of(double az_deg) const {
  if (!std::isfinite(az_deg)) return -1;
  const double wrapped = wrap_az_deg(az_deg);
  for (std::size_t i = 0; i < bins.size(); ++i) {
    if (bins[i].contains(wrapped)) return static_cast<int>(i);
  }
  return -1;
}

int SelectionTable::combinations() const {
  int total = 0;
  for (const Pattern& row : rows) total += static_cast<int>(row.count());
  return total;
}

TableError::TableError(const std::string& file, int line, const std::string& message)
    : std::runtime_error(file + ":" + std::to_string(line) + ": " + message),
      file_(file),
      line_(line) {}

TableFiles TableFiles::in_dir(const std::string& dir) {
  const std::string prefix = dir.empty() ? std::string() : dir + "/";
  return {prefix + "geometry.txt", prefix + "az_bins.txt", prefix + "selection.txt"};
}

std::string first_tables_dir(const std::vector<std::string>& candidates) {
  std::string tried;
  for (const std::string& dir : candidates) {
    std::error_code ec;
    if (std::filesystem::is_directory(dir, ec)) return dir;
    tried += (tried.empty() ? "" : ", ") + dir;
  }
  throw std::runtime_error("no default table set found (tried " + tried +
                           "); give one with --tables DIR");
}

std::string default_tables_dir() {
  std::vector<std::string> candidates;
  // An installed tool: <prefix>/bin/<tool> next to <prefix>/share/topo/tables. In the build tree
  // that folder does not exist, and the build's table set is the default.
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec)
    candidates.push_back(
        (exe.parent_path() / TOPO_INSTALLED_TABLES_FROM_BIN).lexically_normal().string());
  candidates.push_back(TOPO_TABLES_DIR);
  return first_tables_dir(candidates);
}

TableFiles TableFiles::project_defaults() { return in_dir(default_tables_dir()); }

// ---------------------------------------------------------------------------------------------
// Reading helpers

namespace {

// One line of a table file that holds data: its 1-based number and its text with the comment
// and surrounding blanks removed.
struct DataLine {
  int number = 0;
  std::string text;
};

std::string trim(const std::string& text) {
  const char* blanks = " \t\r\n\f\v";
  const auto first = text.find_first_not_of(blanks);
  if (first == std::string::npos) return {};
  const auto last = text.find_last_not_of(blanks);
  return text.substr(first, last - first + 1);
}

std::vector<std::string> split_blanks(const std::string& text) {
  std::istringstream stream(text);
  std::vector<std::string> tokens;
  for (std::string token; stream >> token;) tokens.push_back(token);
  return tokens;
}

std::vector<std::string> split_commas(const std::string& text) {
  std::vector<std::string> pieces;
  std::size_t start = 0;
  for (;;) {
    const auto comma = text.find(',', start);
    pieces.push_back(trim(text.substr(start, comma - start)));
    if (comma == std::string::npos) return pieces;
    start = comma + 1;
  }
}

std::vector<DataLine> read_data_lines(std::istream& in, const std::string& name) {
  std::vector<DataLine> lines;
  std::string text;
  for (int number = 1; std::getline(in, text); ++number) {
    text = trim(text.substr(0, text.find('#')));
    if (!text.empty()) lines.push_back({number, text});
  }
  if (in.bad()) throw TableError(name, 0, "read error");
  if (lines.empty()) throw TableError(name, 0, "no data lines (empty file)");
  return lines;
}

std::ifstream open_table(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw TableError(path, 0, "cannot open file");
  return in;
}

// Where a finding is, so that the checks below can report it in one call.
struct Where {
  const std::string& file;
  int line;
  [[noreturn]] void fail(const std::string& message) const {
    throw TableError(file, line, message);
  }
};

// The whole token as a decimal integer, or nothing ("3x", "1.5", "" are not integers).
std::optional<int> parse_int(const std::string& token) {
  int value = 0;
  const char* end = token.data() + token.size();
  const auto result = std::from_chars(token.data(), end, value);
  if (token.empty() || result.ec != std::errc() || result.ptr != end) return std::nullopt;
  return value;
}

int integer(const Where& where, const std::string& token, const std::string& what) {
  const auto value = parse_int(token);
  if (!value) where.fail(what + " '" + token + "' is not an integer");
  return *value;
}

int macrocell_id(const Where& where, const std::string& token, const std::string& what) {
  const int id = integer(where, token, what);
  if (id < 0 || id >= n_macrocells) {
    where.fail(what + " " + std::to_string(id) + " out of range 0-" +
               std::to_string(n_macrocells - 1));
  }
  return id;
}

std::string join(const std::vector<std::string>& items, const std::string& separator) {
  std::string result;
  for (const auto& item : items) result += (result.empty() ? "" : separator) + item;
  return result;
}

std::string join_ids(const std::vector<int>& ids) {
  std::vector<std::string> items;
  for (int id : ids) items.push_back(std::to_string(id));
  return join(items, ", ");
}

std::vector<int> ids_of(const Pattern& pattern) {
  std::vector<int> ids;
  for (int i = 0; i < n_macrocells; ++i) {
    if (pattern.test(i)) ids.push_back(i);
  }
  return ids;
}

// ---------------------------------------------------------------------------------------------
// az_bins.txt

int degrees(const Where& where, const std::string& token, const std::string& what, int max) {
  const auto value = parse_int(token);
  if (!value) where.fail(what + " '" + token + "' is not a whole number of degrees");
  if (*value < 0 || *value > max) {
    where.fail(what + " " + token + " out of range 0-" + std::to_string(max));
  }
  return *value;
}

AzBin parse_az_bin(const Where& where, const std::string& text) {
  const auto tokens = split_blanks(text);
  if (tokens.size() < 2) where.fail("expected '<az_from> <az_to>', got '" + text + "'");
  if (tokens.size() > 2) where.fail("unexpected '" + tokens[2] + "' after the bin edges");
  AzBin bin;
  bin.from_deg = degrees(where, tokens[0], "az_from", 359);
  bin.to_deg = degrees(where, tokens[1], "az_to", 360);
  if (bin.from_deg == bin.to_deg) where.fail("bin " + bin.label() + " is empty (az_from = az_to)");
  return bin;
}

// Width in degrees of a bin, 1-360 (0-360 is the only bin of 360 degrees).
int width_deg(const AzBin& bin) {
  const int width = ((bin.to_deg - bin.from_deg) % 360 + 360) % 360;
  return width == 0 ? 360 : width;
}

// The bins, taken in order of az_from and cyclically, must each end where the next one starts.
void check_tiling(const std::string& path, std::vector<std::pair<AzBin, int>> bins_and_lines) {
  std::stable_sort(bins_and_lines.begin(), bins_and_lines.end(), [](const auto& a, const auto& b) {
    return a.first.from_deg < b.first.from_deg;
  });
  const std::size_t n = bins_and_lines.size();
  for (std::size_t i = 0; i < n; ++i) {
    const auto& [bin, line] = bins_and_lines[i];
    const auto& [next, next_line] = bins_and_lines[(i + 1) % n];
    const int to_next_start = n == 1 ? 360 : ((next.from_deg - bin.from_deg) % 360 + 360) % 360;
    const int width = width_deg(bin);
    if (width < to_next_start) {
      Where{path, line}.fail("gap in Az coverage from " + std::to_string(bin.to_deg % 360) +
                             " to " + std::to_string(next.from_deg) + " degrees (after bin " +
                             bin.label() + ")");
    }
    if (width > to_next_start) {
      // Reported where the second of the two bins is read, naming the first.
      const bool next_is_later = next_line > line;
      const AzBin& later = next_is_later ? next : bin;
      const AzBin& earlier = next_is_later ? bin : next;
      Where{path, std::max(line, next_line)}.fail(
          "bin " + later.label() + " overlaps bin " + earlier.label() + " (line " +
          std::to_string(std::min(line, next_line)) + ")");
    }
  }
}

}  // namespace

AzBins load_az_bins(const std::string& path) {
  std::ifstream in = open_table(path);
  return parse_az_bins(in, path);
}

AzBins parse_az_bins(std::istream& in, const std::string& path) {
  AzBins result;
  std::vector<std::pair<AzBin, int>> bins_and_lines;
  std::map<std::pair<int, int>, int> first_line;
  for (const DataLine& line : read_data_lines(in, path)) {
    const Where where{path, line.number};
    const AzBin bin = parse_az_bin(where, line.text);
    const auto [it, is_new] = first_line.emplace(std::pair(bin.from_deg, bin.to_deg), line.number);
    if (!is_new) {
      where.fail("bin " + bin.label() + " duplicated (first at line " +
                 std::to_string(it->second) + ")");
    }
    result.bins.push_back(bin);
    bins_and_lines.emplace_back(bin, line.number);
  }
  check_tiling(path, bins_and_lines);
  return result;
}

// ---------------------------------------------------------------------------------------------
// geometry.txt

namespace {

int expected_ring(int id) { return id == 0 ? 0 : (id <= 6 ? 1 : 2); }

int hex_distance(const Macrocell& a, const Macrocell& b) {
  const int dq = a.q - b.q;
  const int dr = a.r - b.r;
  return (std::abs(dq) + std::abs(dr) + std::abs(dq + dr)) / 2;
}

std::string coordinates(const Macrocell& cell) {
  return "(" + std::to_string(cell.q) + ", " + std::to_string(cell.r) + ")";
}

std::vector<int> parse_neighbours(const Where& where, int id, const std::string& text) {
  std::vector<int> neighbours;
  for (const std::string& token : split_blanks(text)) {
    const int n = macrocell_id(where, token, "neighbour");
    if (n == id) where.fail("macrocell " + std::to_string(id) + " lists itself as a neighbour");
    if (std::find(neighbours.begin(), neighbours.end(), n) != neighbours.end()) {
      where.fail("neighbour " + std::to_string(n) + " listed twice");
    }
    neighbours.push_back(n);
  }
  std::sort(neighbours.begin(), neighbours.end());
  return neighbours;
}

// The 19 macrocells span a few hexagons. The bound keeps the axial distances and the drawings'
// columns (2q + r) far from int overflow, which any int coordinates could reach.
constexpr int max_coordinate = 99;

int coordinate(const Where& where, const std::string& token, const std::string& what) {
  const int value = integer(where, token, what);
  if (value < -max_coordinate || value > max_coordinate) {
    where.fail(what + " " + token + " out of range " + std::to_string(-max_coordinate) + " to " +
               std::to_string(max_coordinate));
  }
  return value;
}

Macrocell parse_macrocell(const Where& where, const std::string& text) {
  const auto colon = text.find(':');
  if (colon == std::string::npos) where.fail("missing ':' before the neighbour list");
  const auto head = split_blanks(text.substr(0, colon));
  if (head.size() < 4) where.fail("expected '<id> <ring> <q> <r> : <neighbours>'");
  if (head.size() > 4) where.fail("unexpected '" + head[4] + "' before ':'");
  Macrocell cell;
  cell.id = macrocell_id(where, head[0], "macrocell");
  cell.ring = integer(where, head[1], "ring");
  if (cell.ring < 0 || cell.ring > 2) {
    where.fail("ring " + std::to_string(cell.ring) + " invalid (must be 0, 1 or 2)");
  }
  if (cell.ring != expected_ring(cell.id)) {
    where.fail("macrocell " + std::to_string(cell.id) + " has ring " + std::to_string(cell.ring) +
               " but belongs to ring " + std::to_string(expected_ring(cell.id)) +
               " (0: macrocell 0, 1: macrocells 1-6, 2: macrocells 7-18)");
  }
  cell.q = coordinate(where, head[2], "q");
  cell.r = coordinate(where, head[3], "r");
  cell.neighbours = parse_neighbours(where, cell.id, text.substr(colon + 1));
  return cell;
}

using LineOfCell = std::array<int, n_macrocells>;

void check_symmetric(const std::string& path, const Geometry& geometry, const LineOfCell& lines) {
  for (const Macrocell& cell : geometry.cells) {
    for (int n : cell.neighbours) {
      if (!geometry.are_neighbours(n, cell.id)) {
        Where{path, lines[cell.id]}.fail(
            "macrocell " + std::to_string(cell.id) + " lists " + std::to_string(n) +
            " as a neighbour, but macrocell " + std::to_string(n) + " does not list " +
            std::to_string(cell.id));
      }
    }
  }
}

void check_distinct_positions(const std::string& path, const Geometry& geometry,
                              const LineOfCell& lines) {
  for (const Macrocell& a : geometry.cells) {
    for (const Macrocell& b : geometry.cells) {
      if (a.id < b.id && a.q == b.q && a.r == b.r) {
        const bool b_later = lines[b.id] > lines[a.id];
        Where{path, std::max(lines[a.id], lines[b.id])}.fail(
            "macrocell " + std::to_string(b_later ? b.id : a.id) + " has the same coordinates " +
            coordinates(a) + " as macrocell " + std::to_string(b_later ? a.id : b.id));
      }
    }
  }
}

// The neighbour lists must be exactly the hexagons at axial distance 1: this ties the lists
// (used by the selection check) to the coordinates (used by the drawings).
void check_neighbours_adjacent(const std::string& path, const Geometry& geometry,
                               const LineOfCell& lines) {
  for (const Macrocell& cell : geometry.cells) {
    std::vector<int> adjacent;
    for (const Macrocell& other : geometry.cells) {
      if (hex_distance(cell, other) == 1) adjacent.push_back(other.id);
    }
    if (adjacent == cell.neighbours) continue;
    std::vector<int> unlisted, not_adjacent;
    std::set_difference(adjacent.begin(), adjacent.end(), cell.neighbours.begin(),
                        cell.neighbours.end(), std::back_inserter(unlisted));
    std::set_difference(cell.neighbours.begin(), cell.neighbours.end(), adjacent.begin(),
                        adjacent.end(), std::back_inserter(not_adjacent));
    Where{path, lines[cell.id]}.fail(
        "neighbours of macrocell " + std::to_string(cell.id) + " do not match its coordinates " +
        coordinates(cell) + ": adjacent but not listed: [" + join_ids(unlisted) +
        "], listed but not adjacent: [" + join_ids(not_adjacent) + "]");
  }
}

}  // namespace

Geometry load_geometry(const std::string& path) {
  std::ifstream in = open_table(path);
  return parse_geometry(in, path);
}

Geometry parse_geometry(std::istream& in, const std::string& path) {
  Geometry geometry;
  LineOfCell line_of{};  // 0 = not seen yet
  for (const DataLine& line : read_data_lines(in, path)) {
    const Where where{path, line.number};
    Macrocell cell = parse_macrocell(where, line.text);
    if (line_of[cell.id] != 0) {
      where.fail("macrocell " + std::to_string(cell.id) + " defined twice (first at line " +
                 std::to_string(line_of[cell.id]) + ")");
    }
    line_of[cell.id] = line.number;
    geometry.cells[cell.id] = std::move(cell);
  }
  for (int id = 0; id < n_macrocells; ++id) {
    if (line_of[id] == 0) {
      Where{path, 0}.fail("macrocell " + std::to_string(id) +
                          " missing (each of 0-18 must be defined once)");
    }
  }
  check_symmetric(path, geometry, line_of);
  check_distinct_positions(path, geometry, line_of);
  check_neighbours_adjacent(path, geometry, line_of);
  return geometry;
}

SelectionTable ring_selection(const Geometry& geometry) {
  SelectionTable table;
  for (int m = 0; m < n_macrocells; ++m) table.rows[m] = geometry.neighbourhood(m);
  return table;
}

// ---------------------------------------------------------------------------------------------
// selection.txt

namespace {

int bin_index(const Where& where, const std::string& token, const AzBins& bins) {
  std::vector<std::string> labels;
  for (std::size_t i = 0; i < bins.bins.size(); ++i) {
    if (bins.bins[i].label() == token) return static_cast<int>(i);
    labels.push_back(bins.bins[i].label());
  }
  where.fail("Az range '" + token + "' is not one of the Az bins (" + join(labels, ", ") + ")");
}

// One M2 entry of a comma-separated list; the piece is already trimmed.
int parse_m2(const Where& where, const std::string& piece, bool is_last, bool is_first) {
  if (piece.empty()) {
    if (is_last) where.fail("trailing comma in the M2 list");
    if (is_first) where.fail("M2 list starts with a comma");
    where.fail("empty entry in the M2 list (two commas in a row)");
  }
  if (split_blanks(piece).size() > 1) {
    where.fail("missing ',' between M2 entries in '" + piece + "'");
  }
  return macrocell_id(where, piece, "macrocell");
}

Pattern parse_m2_list(const Where& where, int m1, const std::string& text,
                      const Geometry& geometry) {
  if (text.empty()) where.fail("empty M2 list (write '-' for a row that selects nothing)");
  Pattern row;
  if (text == "-") return row;
  const auto pieces = split_commas(text);
  for (std::size_t i = 0; i < pieces.size(); ++i) {
    const int m2 = parse_m2(where, pieces[i], i + 1 == pieces.size(), i == 0);
    if (row.test(m2)) where.fail("macrocell " + std::to_string(m2) + " listed twice in this row");
    if (m2 != m1 && !geometry.are_neighbours(m1, m2)) {
      where.fail("M2 macrocell " + std::to_string(m2) + " is neither M1 macrocell " +
                 std::to_string(m1) + " nor one of its neighbours (" +
                 join_ids(geometry.cells[m1].neighbours) + ")");
    }
    row.set(m2);
  }
  return row;
}

struct SelectionRow {
  int bin = 0;
  int m1 = 0;
  Pattern m2;
};

SelectionRow parse_selection_row(const Where& where, const std::string& text,
                                 const Geometry& geometry, const AzBins& bins) {
  const auto colon = text.find(':');
  if (colon == std::string::npos) {
    where.fail("missing ':' between the M1 macrocell and the M2 list");
  }
  const auto head = split_blanks(text.substr(0, colon));
  if (head.size() < 2) where.fail("expected '<az_from>-<az_to> <m1> : <m2>, <m2>, ...'");
  if (head.size() > 2) where.fail("unexpected '" + head[2] + "' before ':'");
  SelectionRow row;
  row.bin = bin_index(where, head[0], bins);
  row.m1 = macrocell_id(where, head[1], "macrocell");
  row.m2 = parse_m2_list(where, row.m1, trim(text.substr(colon + 1)), geometry);
  return row;
}

}  // namespace

std::vector<SelectionTable> load_selection(const std::string& path, const Geometry& geometry,
                                          const AzBins& bins) {
  std::ifstream in = open_table(path);
  return parse_selection(in, path, geometry, bins);
}

std::vector<SelectionTable> parse_selection(std::istream& in, const std::string& path,
                                           const Geometry& geometry, const AzBins& bins) {
  std::vector<SelectionTable> tables(bins.bins.size());
  std::map<std::pair<int, int>, int> line_of_row;  // (bin, m1) -> line
  for (const DataLine& line : read_data_lines(in, path)) {
    const Where where{path, line.number};
    const SelectionRow row = parse_selection_row(where, line.text, geometry, bins);
    const auto [it, is_new] = line_of_row.emplace(std::pair(row.bin, row.m1), line.number);
    if (!is_new) {
      where.fail("row " + bins.bins[row.bin].label() + " M1 " + std::to_string(row.m1) +
                 " duplicated (first at line " + std::to_string(it->second) + ")");
    }
    tables[row.bin].rows[row.m1] = row.m2;
  }
  for (std::size_t bin = 0; bin < bins.bins.size(); ++bin) {
    for (int m1 = 0; m1 < n_macrocells; ++m1) {
      if (line_of_row.count({static_cast<int>(bin), m1}) == 0) {
        Where{path, 0}.fail("row " + bins.bins[bin].label() + " M1 " + std::to_string(m1) +
                            " missing (every bin needs one row for each M1 macrocell 0-18)");
      }
    }
  }
  return tables;
}

// ---------------------------------------------------------------------------------------------
// The whole set

std::vector<std::string> symmetry_exceptions(const Tables& tables) {
  std::vector<std::string> findings;
  const auto& bins = tables.az_bins.bins;
  for (std::size_t b = 0; b < bins.size() && b < tables.az_tables.size(); ++b) {
    const int opposite = tables.az_bins.bin_of(bins[b].from_deg + 180.0);
    if (opposite < 0 || static_cast<std::size_t>(opposite) >= tables.az_tables.size()) continue;
    for (int m1 = 0; m1 < n_macrocells; ++m1) {
      for (int m2 : ids_of(tables.az_tables[b].rows[m1])) {
        if (tables.az_tables[opposite].selected(m2, m1)) continue;
        findings.push_back("bin " + bins[b].label() + " selects (M1 " + std::to_string(m1) +
                           ", M2 " + std::to_string(m2) + ") but bin " +
                           bins[opposite].label() + " does not select (M1 " +
                           std::to_string(m2) + ", M2 " + std::to_string(m1) + ")");
      }
    }
  }
  return findings;
}

Tables load_tables(const TableFiles& files) {
  Tables tables;
  tables.geometry = load_geometry(files.geometry);
  tables.az_bins = load_az_bins(files.az_bins);
  tables.az_tables = load_selection(files.selection, tables.geometry, tables.az_bins);
  tables.ring = ring_selection(tables.geometry);
  tables.warnings = symmetry_exceptions(tables);
  return tables;
}

}  // namespace topo

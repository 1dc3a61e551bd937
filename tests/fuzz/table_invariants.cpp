// Invariants of the table parsers (geometry.txt, az_bins.txt, selection.txt and the whole set).
// Accepted data is validated here independently of the loader's own checks, written back as
// text and parsed again: the second parse must give the same data.
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <utility>
#include <vector>

#include "invariants.hpp"
#include "topo/decision.hpp"
#include "topo/tables.hpp"

namespace topo_fuzz {

namespace {

using topo::n_macrocells;

// The error says "<name>:<line>: <message>" with a line of the input (0: the file as a whole).
void expect_table_error(const topo::TableError& e, const std::string& name,
                        std::string_view text) {
  expect(e.file() == name, "TableError names file '" + e.file() + "', expected '" + name + "'");
  expect(e.line() >= 0 && e.line() <= count_lines(text),
         "TableError line " + std::to_string(e.line()) + " outside the input (" +
             std::to_string(count_lines(text)) + " lines): " + e.what());
  const std::string prefix = name + ":" + std::to_string(e.line()) + ": ";
  const std::string what = e.what();
  expect(what.rfind(prefix, 0) == 0 && what.size() > prefix.size(),
         "TableError message lacks the '" + prefix + "' prefix or a text: " + what);
}

// --- geometry -------------------------------------------------------------------------------

int ring_of(int id) { return id == 0 ? 0 : (id <= 6 ? 1 : 2); }

// Axial distance in 64 bits: any int coordinates are legal input.
long long hex_distance(const topo::Macrocell& a, const topo::Macrocell& b) {
  const long long dq = static_cast<long long>(a.q) - b.q;
  const long long dr = static_cast<long long>(a.r) - b.r;
  return (std::llabs(dq) + std::llabs(dr) + std::llabs(dq + dr)) / 2;
}

void validate_cell(const topo::Geometry& g, int id) {
  const topo::Macrocell& cell = g.cells[static_cast<std::size_t>(id)];
  const std::string name = "macrocell " + std::to_string(id);
  expect(cell.id == id, name + " stored with id " + std::to_string(cell.id));
  expect(cell.ring == ring_of(id), name + " has ring " + std::to_string(cell.ring));
  std::vector<int> adjacent;
  for (const topo::Macrocell& other : g.cells) {
    expect(other.id == id || other.q != cell.q || other.r != cell.r,
           name + " shares its position with macrocell " + std::to_string(other.id));
    if (hex_distance(cell, other) == 1) adjacent.push_back(other.id);
  }
  expect(cell.neighbours == adjacent, name + ": neighbours differ from the adjacent hexagons");
  expect(cell.neighbours.size() <= 6, name + " has more than 6 neighbours");
  for (int n : cell.neighbours) {
    expect(g.are_neighbours(n, id), name + ": neighbour relation not symmetric");
  }
  const topo::Pattern hood = g.neighbourhood(id);
  expect(hood.test(static_cast<std::size_t>(id)) && hood.count() == cell.neighbours.size() + 1,
         name + ": neighbourhood is not the cell and its neighbours");
}

void validate_geometry(const topo::Geometry& g) {
  for (int id = 0; id < n_macrocells; ++id) validate_cell(g, id);
}

std::string format_geometry(const topo::Geometry& g) {
  std::ostringstream out;
  for (const topo::Macrocell& cell : g.cells) {
    out << cell.id << ' ' << cell.ring << ' ' << cell.q << ' ' << cell.r << " :";
    for (int n : cell.neighbours) out << ' ' << n;
    out << '\n';
  }
  return out.str();
}

bool same_geometry(const topo::Geometry& a, const topo::Geometry& b) {
  for (int id = 0; id < n_macrocells; ++id) {
    const auto& x = a.cells[static_cast<std::size_t>(id)];
    const auto& y = b.cells[static_cast<std::size_t>(id)];
    if (x.id != y.id || x.ring != y.ring || x.q != y.q || x.r != y.r ||
        x.neighbours != y.neighbours) {
      return false;
    }
  }
  return true;
}

// --- Az bins --------------------------------------------------------------------------------

// Edges are whole degrees, so the integer degrees and the half degrees between them probe
// every bin: each must lie in exactly one, and bin_of() must name that one.
void validate_coverage(const topo::AzBins& bins) {
  for (int half = 0; half < 720; ++half) {
    const double az = half / 2.0;
    int containing = 0, index = -1;
    for (std::size_t i = 0; i < bins.bins.size(); ++i) {
      if (!bins.bins[i].contains(az)) continue;
      ++containing;
      index = static_cast<int>(i);
    }
    expect(containing == 1, "Az " + std::to_string(az) + " lies in " +
                                std::to_string(containing) + " bins");
    expect(bins.bin_of(az) == index && bins.bin_of(az - 720.0) == index,
           "bin_of(" + std::to_string(az) + ") is not the bin that contains it");
  }
}

void validate_az_bins(const topo::AzBins& bins) {
  expect(!bins.bins.empty(), "no bins accepted");
  for (const topo::AzBin& bin : bins.bins) {
    expect(bin.from_deg >= 0 && bin.from_deg < 360 && bin.to_deg >= 0 && bin.to_deg <= 360 &&
               bin.from_deg != bin.to_deg,
           "bin " + bin.label() + " has edges out of range");
  }
  validate_coverage(bins);
  expect(bins.bin_of(std::nan("")) == -1 && bins.bin_of(INFINITY) == -1,
         "bin_of() of a non-finite Az is not -1");
}

std::string format_az_bins(const topo::AzBins& bins) {
  std::string text;
  for (const topo::AzBin& bin : bins.bins) {
    text += std::to_string(bin.from_deg) + " " + std::to_string(bin.to_deg) + "\n";
  }
  return text;
}

bool same_az_bins(const topo::AzBins& a, const topo::AzBins& b) {
  return std::equal(a.bins.begin(), a.bins.end(), b.bins.begin(), b.bins.end(),
                    [](const topo::AzBin& x, const topo::AzBin& y) {
                      return x.from_deg == y.from_deg && x.to_deg == y.to_deg;
                    });
}

// --- selection ------------------------------------------------------------------------------

using Selection = std::vector<topo::SelectionTable>;

void validate_selection(const Selection& tables, const topo::Geometry& g,
                        const topo::AzBins& bins) {
  expect(tables.size() == bins.bins.size(), "not one selection table per Az bin");
  for (std::size_t b = 0; b < tables.size(); ++b) {
    for (int m1 = 0; m1 < n_macrocells; ++m1) {
      const topo::Pattern row = tables[b].rows[static_cast<std::size_t>(m1)];
      expect((row & ~g.neighbourhood(m1)).none(),
             "bin " + bins.bins[b].label() + " M1 " + std::to_string(m1) +
                 " selects a macrocell that is neither it nor a neighbour");
    }
  }
}

std::string format_selection(const Selection& tables, const topo::AzBins& bins) {
  std::ostringstream out;
  for (std::size_t b = 0; b < tables.size(); ++b) {
    for (int m1 = 0; m1 < n_macrocells; ++m1) {
      out << bins.bins[b].label() << ' ' << m1 << " :";
      const topo::Pattern row = tables[b].rows[static_cast<std::size_t>(m1)];
      if (row.none()) out << " -";
      const char* separator = " ";
      for (int m2 = 0; m2 < n_macrocells; ++m2) {
        if (!row.test(static_cast<std::size_t>(m2))) continue;
        out << separator << m2;
        separator = ", ";
      }
      out << '\n';
    }
  }
  return out.str();
}

bool same_selection(const Selection& a, const Selection& b) {
  return std::equal(a.begin(), a.end(), b.begin(), b.end(),
                    [](const topo::SelectionTable& x, const topo::SelectionTable& y) {
                      return x.rows == y.rows;
                    });
}

// --- parse, validate, write back, parse again -----------------------------------------------

// The parse of `text` under `name`: the value, or nothing after a well-formed TableError.
template <typename Parse>
auto parse_or_error(std::string_view text, const std::string& name, Parse&& parse)
    -> std::optional<decltype(parse(std::declval<std::istream&>()))> {
  std::istringstream in{std::string(text)};
  try {
    return parse(in);
  } catch (const topo::TableError& e) {
    expect_table_error(e, name, text);
    return std::nullopt;
  }
}

// Data that was accepted and written back by format() must be accepted again, unchanged.
template <typename Value, typename Parse, typename Same>
void expect_round_trip(const Value& value, const std::string& text, Parse&& parse, Same&& same,
                       const std::string& what) {
  std::istringstream in(text);
  try {
    expect(same(parse(in), value), what + ": written back and parsed again, it differs");
  } catch (const topo::TableError& e) {
    violated(what + ": written back, it no longer parses: " + e.what());
  }
}

const std::string fuzz_name = "fuzz-input.txt";

const topo::Tables& project_tables() {
  static const topo::Tables tables = topo::load_tables(topo::TableFiles::project_defaults());
  return tables;
}

}  // namespace

std::string check_geometry(std::string_view input) {
  return guarded([&] {
    auto parse = [](std::istream& in) { return topo::parse_geometry(in, fuzz_name); };
    const auto g = parse_or_error(input, fuzz_name, parse);
    if (!g) return;
    validate_geometry(*g);
    expect_round_trip(*g, format_geometry(*g), parse, same_geometry, "geometry");
  });
}

std::string check_az_bins(std::string_view input) {
  return guarded([&] {
    auto parse = [](std::istream& in) { return topo::parse_az_bins(in, fuzz_name); };
    const auto bins = parse_or_error(input, fuzz_name, parse);
    if (!bins) return;
    validate_az_bins(*bins);
    expect_round_trip(*bins, format_az_bins(*bins), parse, same_az_bins, "Az bins");
  });
}

std::string check_selection(std::string_view input) {
  return guarded([&] {
    const topo::Tables& project = project_tables();
    auto parse = [&](std::istream& in) {
      return topo::parse_selection(in, fuzz_name, project.geometry, project.az_bins);
    };
    const auto tables = parse_or_error(input, fuzz_name, parse);
    if (!tables) return;
    validate_selection(*tables, project.geometry, project.az_bins);
    expect_round_trip(*tables, format_selection(*tables, project.az_bins), parse,
                      same_selection, "selection");
  });
}

// --- the whole set, through load_tables() and real files -------------------------------------

namespace {

// The input of the table-set target: geometry.txt, az_bins.txt and selection.txt in this
// order, separated by lines that read "%%" (after the second, "%%" lines belong to the
// selection). Missing sections are empty files.
std::array<std::string_view, 3> split_sections(std::string_view input) {
  std::array<std::string_view, 3> sections{};
  std::size_t section = 0, start = 0, line = 0;
  while (line <= input.size() && section < 2) {
    const std::size_t end = std::min(input.find('\n', line), input.size());
    if (input.substr(line, end - line) == "%%") {
      sections[section++] = input.substr(start, line - start);
      start = std::min(end + 1, input.size());
    }
    if (end == input.size()) break;
    line = end + 1;
  }
  sections[section] = input.substr(start);
  return sections;
}

// A directory of its own for the three files, removed at exit.
class ScratchDir {
 public:
  ScratchDir() {
    std::string pattern = (std::filesystem::temp_directory_path() / "topo-fuzz-XXXXXX").string();
    if (mkdtemp(pattern.data()) == nullptr) std::abort();  // no finding possible without it
    dir_ = pattern;
  }
  ~ScratchDir() {
    std::error_code ignored;
    std::filesystem::remove_all(dir_, ignored);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  std::string dir() const { return dir_.string(); }

 private:
  std::filesystem::path dir_;
};

void write_file(const std::string& path, std::string_view text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(text.data(), static_cast<std::streamsize>(text.size()));
  if (!out) std::abort();  // the scratch directory is unusable: not a finding of the parser
}

// What the three stream parsers say about the sections, under the file names load_tables()
// uses: the tables, or the first error's message.
struct Composed {
  topo::Tables tables;
  std::string error;
};

Composed compose(const topo::TableFiles& files, const std::array<std::string_view, 3>& text) {
  Composed result;
  try {
    std::istringstream geometry{std::string(text[0])}, bins{std::string(text[1])},
        selection{std::string(text[2])};
    topo::Tables& t = result.tables;
    t.geometry = topo::parse_geometry(geometry, files.geometry);
    t.az_bins = topo::parse_az_bins(bins, files.az_bins);
    t.az_tables = topo::parse_selection(selection, files.selection, t.geometry, t.az_bins);
  } catch (const topo::TableError& e) {
    result.error = e.what();
  }
  return result;
}

void expect_error_in_its_file(const topo::TableError& e, const topo::TableFiles& files,
                              const std::array<std::string_view, 3>& text) {
  const std::array<std::string, 3> names = {files.geometry, files.az_bins, files.selection};
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (e.file() == names[i]) return expect_table_error(e, names[i], text[i]);
  }
  violated("load_tables() error names none of the three files: " + std::string(e.what()));
}

// Each fully selected MAGIC-II pattern is accepted exactly when the MAGIC-I cell's row selects
// something; fail-open cases always accept.
void validate_decisions(const topo::Tables& t) {
  const topo::Pattern all = topo::Pattern().set();
  for (std::size_t b = 0; b < t.az_bins.bins.size(); ++b) {
    const double az = t.az_bins.bins[b].from_deg + 0.5;
    for (int m1 = 0; m1 < n_macrocells; ++m1) {
      const topo::Pattern one = topo::Pattern().set(static_cast<std::size_t>(m1));
      const bool selects = t.az_tables[b].rows[static_cast<std::size_t>(m1)].any();
      const auto verdict = topo::decide(t, one, all, az, topo::Mode::az_tables);
      expect((verdict == topo::Verdict::accept) == selects,
             "decide() disagrees with the table of bin " + t.az_bins.bins[b].label());
      expect(topo::decide(t, one, all, az, topo::Mode::ring) == topo::Verdict::accept &&
                 topo::decide(t, one, topo::Pattern(), az, topo::Mode::az_tables) ==
                     topo::Verdict::accept,
             "decide() vetoes a ring pair or an empty pattern");
    }
  }
}

void validate_tables(const topo::Tables& t, const Composed& composed) {
  validate_geometry(t.geometry);
  validate_az_bins(t.az_bins);
  validate_selection(t.az_tables, t.geometry, t.az_bins);
  expect(composed.error.empty(), "load_tables() accepted what a parser rejects: " +
                                     composed.error);
  expect(same_geometry(t.geometry, composed.tables.geometry) &&
             same_az_bins(t.az_bins, composed.tables.az_bins) &&
             same_selection(t.az_tables, composed.tables.az_tables),
         "load_tables() differs from the stream parsers");
  expect(t.ring.rows == topo::ring_selection(t.geometry).rows, "ring selection is not derived");
  expect(t.warnings == topo::symmetry_exceptions(t), "warnings are not the symmetry findings");
  validate_decisions(t);
}

}  // namespace

std::string check_table_set(std::string_view input) {
  static const ScratchDir scratch;
  return guarded([&] {
    const auto text = split_sections(input);
    const topo::TableFiles files = topo::TableFiles::in_dir(scratch.dir());
    write_file(files.geometry, text[0]);
    write_file(files.az_bins, text[1]);
    write_file(files.selection, text[2]);
    const Composed composed = compose(files, text);
    topo::Tables tables;
    try {
      tables = topo::load_tables(files);
    } catch (const topo::TableError& e) {
      expect_error_in_its_file(e, files, text);
      expect(composed.error == e.what(), "load_tables() says '" + std::string(e.what()) +
                                             "', the stream parsers '" + composed.error + "'");
      return;
    }
    validate_tables(tables, composed);
  });
}

}  // namespace topo_fuzz

// The Topo-trigger's data: camera geometry, Az bins and selection tables, loaded and validated
// from the plain-text files in tables/. Every later part of the project (reference, kernel ROM,
// tools) takes its tables from here.
#pragma once

#include <array>
#include <bitset>
#include <cstdint>
#include <iosfwd>
#include <stdexcept>
#include <string>
#include <vector>

namespace topo {

inline constexpr int n_macrocells = 19;

// A set of macrocells of one camera: bit i set = macrocell i fired.
using Pattern = std::bitset<n_macrocells>;

// One L1 macrocell of the camera (tables/geometry.txt).
struct Macrocell {
  int id = 0;                    // 0-18
  int ring = 0;                  // 0 centre, 1 inner ring, 2 outer ring
  int q = 0, r = 0;              // axial hexagon coordinates, -99 to 99
  std::vector<int> neighbours;   // ids sharing a side, ascending
};

// A macrocell's centre on the hexagonal lattice, in units of the distance between
// neighbouring centres: x = q + r/2, y = r * sqrt(3)/2. Macrocell 1 lies at (1, 0), 6 at 60
// degrees and 2 at -60 degrees, so with y up the numbering 1, 2, 3, ... runs clockwise.
struct LatticePoint {
  double x = 0, y = 0;
};
LatticePoint lattice_position(const Macrocell& cell);

struct Geometry {
  std::array<Macrocell, n_macrocells> cells{};

  bool are_neighbours(int a, int b) const;
  // m itself and its neighbours: the Az-independent ring selection row of m.
  Pattern neighbourhood(int m) const;
};

// One Az bin, az_from <= Az < az_to in whole degrees, wrapping through 360 = 0 when
// az_to < az_from (the 349-19 bin).
struct AzBin {
  int from_deg = 0;
  int to_deg = 0;
  bool contains(double az_deg_wrapped) const;  // az in [0, 360)
  std::string label() const;                    // "19-49"
};

// Az wrapped into [0, 360); NaN stays NaN. -90 -> 270, 360 -> 0.
double wrap_az_deg(double az_deg);

struct AzBins {
  std::vector<AzBin> bins;  // in file order; bin number = index
  // Bin number of an Az in degrees (any real value; wrapped); -1 if not finite.
  int bin_of(double az_deg) const;
};

// One 19x19 selection: rows[m1] is the set of MAGIC-II macrocells accepted with MAGIC-I m1.
struct SelectionTable {
  std::array<Pattern, n_macrocells> rows{};

  bool selected(int m1, int m2) const { return rows.at(m1).test(m2); }
  int combinations() const;  // number of selected (m1, m2) pairs
};

// Fraction (361 - combinations) / 361 of accidental pairs rejected when each accidental fires
// one uniformly random macrocell in each camera.
double accidental_rejection(int combinations);

struct Tables {
  Geometry geometry;
  AzBins az_bins;
  std::vector<SelectionTable> az_tables;  // one per bin of az_bins, same order
  SelectionTable ring;                    // same or neighbouring macrocell (103 pairs)
  std::vector<std::string> warnings;      // non-fatal findings (Az <-> Az+180 symmetry)
};

// The three files that make up a table set.
struct TableFiles {
  std::string geometry;
  std::string az_bins;
  std::string selection;
  // The files in a directory laid out like tables/.
  static TableFiles in_dir(const std::string& dir);
  // The default table set, in default_tables_dir().
  static TableFiles project_defaults();
};

// The folder of the default table set: <the tool's folder>/../share/topo/tables in an installed
// tree, else the set the build was made from (tables/ unless -DTOPO_TABLES_DIR). Throws
// std::runtime_error naming the folders tried when neither exists.
std::string default_tables_dir();
// The first of `candidates` that is a directory; throws std::runtime_error naming them all if none.
std::string first_tables_dir(const std::vector<std::string>& candidates);

// Any problem with a table file. what() reads "<file>:<line>: <what is wrong>" (line 0 when
// the problem concerns the file as a whole).
class TableError : public std::runtime_error {
 public:
  TableError(const std::string& file, int line, const std::string& message);
  const std::string& file() const { return file_; }
  int line() const { return line_; }

 private:
  std::string file_;
  int line_;
};

// Loads and validates a whole table set. Throws TableError on the first error; nothing is
// returned partly loaded. Non-fatal findings go to Tables::warnings.
Tables load_tables(const TableFiles& files);

// Lower-level loaders, each validating its own file (used by load_tables and the tests).
Geometry load_geometry(const std::string& path);
AzBins load_az_bins(const std::string& path);
std::vector<SelectionTable> load_selection(const std::string& path, const Geometry& geometry,
                                          const AzBins& bins);

// The same loaders on text already in memory (the fuzz targets): `name` stands for the file in
// TableError messages.
Geometry parse_geometry(std::istream& in, const std::string& name);
AzBins parse_az_bins(std::istream& in, const std::string& name);
std::vector<SelectionTable> parse_selection(std::istream& in, const std::string& name,
                                           const Geometry& geometry, const AzBins& bins);

// The ring selection derived from the geometry: rows[m] = neighbourhood(m).
SelectionTable ring_selection(const Geometry& geometry);

// Az <-> Az+180 symmetry findings: for each bin b and its opposite bin (Az + 180 degrees), every
// (m1, m2) selected in b whose transpose (m2, m1) is not selected in the opposite bin. One
// human-readable line each.
std::vector<std::string> symmetry_exceptions(const Tables& tables);

}  // namespace topo

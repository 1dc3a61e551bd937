// Table loading: the project's tables against the paper, and every malformed-file check.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "table_fixture.hpp"
#include "topo/tables.hpp"

namespace {

namespace fs = std::filesystem;
using topo::Pattern;
using topo_test::TableFixture;

const topo::Tables& project_tables() {
  static const topo::Tables tables = topo::load_tables(topo::TableFiles::project_defaults());
  return tables;
}

Pattern pattern_of(const std::vector<int>& ids) {
  Pattern pattern;
  for (int id : ids) pattern.set(static_cast<std::size_t>(id));
  return pattern;
}

int bin_with_label(const std::string& label) {
  const auto& bins = project_tables().az_bins.bins;
  for (std::size_t i = 0; i < bins.size(); ++i) {
    if (bins[i].label() == label) return static_cast<int>(i);
  }
  ADD_FAILURE() << "no bin " << label;
  return 0;
}

Pattern row(const std::string& bin_label, int m1) {
  return project_tables().az_tables.at(static_cast<std::size_t>(bin_with_label(bin_label))).rows.at(
      static_cast<std::size_t>(m1));
}

// The TableError raised when loading the fixture's set ("" and a test failure when none is).
std::string load_error(const TableFixture& fixture) {
  try {
    topo::load_tables(fixture.files());
  } catch (const topo::TableError& error) {
    return error.what();
  }
  ADD_FAILURE() << "the table set loaded without error";
  return {};
}

// The message must start with "<file>:<line>: " and contain the phrase.
void expect_error(const std::string& message, const std::string& file, int line,
                  const std::string& phrase) {
  const std::string prefix = file + ":" + std::to_string(line) + ": ";
  EXPECT_EQ(message.rfind(prefix, 0), 0u) << "expected prefix '" << prefix << "' in: " << message;
  EXPECT_NE(message.find(phrase), std::string::npos)
      << "expected '" << phrase << "' in: " << message;
}

// ---------------------------------------------------------------------------------------------
// The project's tables

TEST(ProjectTables, TwelveBinsOfThirtyDegreesStartingAt19) {
  const auto& bins = project_tables().az_bins.bins;
  ASSERT_EQ(bins.size(), 12u);
  EXPECT_EQ(bins.front().label(), "19-49");
  EXPECT_EQ(bins[5].label(), "169-199");
  EXPECT_EQ(bins[6].label(), "199-229");
  EXPECT_EQ(bins.back().label(), "349-19");
  EXPECT_EQ(project_tables().az_tables.size(), 12u);
}

TEST(ProjectTables, SpotChecksAgainstPaperFirstHalf) {
  EXPECT_EQ(row("19-49", 0), pattern_of({0, 1, 2}));          // first row, first column
  EXPECT_EQ(row("19-49", 18), pattern_of({7, 18}));           // last row, first column
  EXPECT_EQ(row("49-79", 6), pattern_of({1, 6, 17, 18}));
  EXPECT_EQ(row("79-109", 18), pattern_of({18}));
  EXPECT_EQ(row("109-139", 11), pattern_of({3, 10, 11, 12}));
  EXPECT_EQ(row("139-169", 10), pattern_of({2, 3, 9, 10}));
  EXPECT_EQ(row("169-199", 0), pattern_of({0, 5, 6}));
  EXPECT_EQ(row("169-199", 6), pattern_of({5, 6, 16, 17}));
  EXPECT_EQ(row("169-199", 15), pattern_of({15}));
}

TEST(ProjectTables, SpotChecksAgainstPaperSecondHalf) {
  EXPECT_EQ(row("199-229", 0), pattern_of({0, 4, 5}));
  EXPECT_EQ(row("199-229", 14), pattern_of({14}));
  EXPECT_EQ(row("229-259", 18), pattern_of({1, 6, 17, 18}));
  EXPECT_EQ(row("259-289", 12), pattern_of({12}));
  EXPECT_EQ(row("289-319", 17), pattern_of({6, 16, 17, 18}));
  EXPECT_EQ(row("319-349", 9), pattern_of({9, 10}));
  EXPECT_EQ(row("349-19", 0), pattern_of({0, 2, 3}));
  EXPECT_EQ(row("349-19", 15), pattern_of({5, 14, 15, 16}));  // the bin wrapping through North
  EXPECT_EQ(row("349-19", 18), pattern_of({1, 7, 18}));       // last row, last column
}

TEST(ProjectTables, Has629EntriesWithTheseCountsPerBin) {
  const std::vector<int> expected = {49, 58, 49, 53, 51, 54, 49, 58, 49, 54, 51, 54};
  std::vector<int> counts;
  int total = 0;
  for (const auto& table : project_tables().az_tables) {
    counts.push_back(table.combinations());
    total += table.combinations();
  }
  EXPECT_EQ(counts, expected);
  EXPECT_EQ(total, 629);
}

TEST(ProjectTables, GeometryNeighbours) {
  const auto& geometry = project_tables().geometry;
  EXPECT_EQ(geometry.cells[0].neighbours, (std::vector<int>{1, 2, 3, 4, 5, 6}));
  EXPECT_EQ(geometry.cells[7].neighbours, (std::vector<int>{1, 8, 18}));
  EXPECT_TRUE(geometry.are_neighbours(1, 7));
  EXPECT_FALSE(geometry.are_neighbours(0, 7));
  EXPECT_FALSE(geometry.are_neighbours(3, 3));
  EXPECT_EQ(geometry.neighbourhood(7), pattern_of({1, 7, 8, 18}));
  EXPECT_EQ(geometry.cells[0].ring, 0);
  EXPECT_EQ(geometry.cells[6].ring, 1);
  EXPECT_EQ(geometry.cells[7].ring, 2);
}

TEST(ProjectTables, RingSelectionHas103Pairs) {
  const auto& tables = project_tables();
  EXPECT_EQ(tables.ring.combinations(), 103);
  EXPECT_EQ(topo::ring_selection(tables.geometry).combinations(), 103);
  EXPECT_TRUE(tables.ring.selected(0, 6));
  EXPECT_TRUE(tables.ring.selected(18, 18));
  EXPECT_FALSE(tables.ring.selected(0, 7));
}

// A macrocell outside the camera is a caller's mistake, not "not selected".
TEST(ProjectTables, SelectedRefusesAMacrocellOutsideTheCamera) {
  const auto& tables = project_tables();
  EXPECT_THROW(static_cast<void>(tables.ring.selected(19, 0)), std::out_of_range);
  EXPECT_THROW(static_cast<void>(tables.ring.selected(0, 19)), std::out_of_range);
}

TEST(ProjectTables, EverySelectedPairIsSameOrNeighbour) {
  const auto& tables = project_tables();
  for (const auto& table : tables.az_tables) {
    for (int m1 = 0; m1 < topo::n_macrocells; ++m1) {
      EXPECT_TRUE((table.rows[m1] & ~tables.ring.rows[m1]).none()) << "M1 " << m1;
    }
  }
}

TEST(ProjectTables, ExactlyOneSymmetryException) {
  const auto& warnings = project_tables().warnings;
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_EQ(warnings[0],
            "bin 289-319 selects (M1 2, M2 9) but bin 109-139 does not select (M1 9, M2 2)");
  EXPECT_EQ(topo::symmetry_exceptions(project_tables()), warnings);
}

TEST(ProjectTables, SymmetryExceptionDisappearsWhenRepaired) {
  TableFixture fixture;
  fixture.replace_line("selection.txt", "109-139 9 : 8, 9", "109-139 9 : 2, 8, 9");
  EXPECT_TRUE(topo::load_tables(fixture.files()).warnings.empty());
}

TEST(ProjectTables, MissingFileIsAnError) {
  topo::TableFiles files = topo::TableFiles::project_defaults();
  files.geometry = "/nonexistent/geometry.txt";
  try {
    topo::load_tables(files);
    FAIL() << "loaded without geometry";
  } catch (const topo::TableError& error) {
    expect_error(error.what(), "/nonexistent/geometry.txt", 0, "cannot open");
    EXPECT_EQ(error.file(), "/nonexistent/geometry.txt");
    EXPECT_EQ(error.line(), 0);
  }
}

// ---------------------------------------------------------------------------------------------
// Azimuth helpers

TEST(Azimuth, WrapIntoZeroTo360) {
  EXPECT_DOUBLE_EQ(topo::wrap_az_deg(-90.0), 270.0);
  EXPECT_DOUBLE_EQ(topo::wrap_az_deg(360.0), 0.0);
  EXPECT_DOUBLE_EQ(topo::wrap_az_deg(720.5), 0.5);
  EXPECT_DOUBLE_EQ(topo::wrap_az_deg(45.0), 45.0);
  EXPECT_DOUBLE_EQ(topo::wrap_az_deg(-360.0), 0.0);
  // -1e-15 + 360 rounds to exactly 360.0, which must come back as North = 0.
  EXPECT_EQ(topo::wrap_az_deg(-1e-15), 0.0);
  EXPECT_TRUE(std::isnan(topo::wrap_az_deg(std::nan(""))));
}

TEST(Azimuth, BinOfHandlesEdgesAndWrapping) {
  const auto& bins = project_tables().az_bins;
  EXPECT_EQ(bins.bin_of(19.0), 0);       // 19-49 starts at 19
  EXPECT_EQ(bins.bin_of(18.999), 11);    // still 349-19
  EXPECT_EQ(bins.bin_of(0.0), 11);
  EXPECT_EQ(bins.bin_of(360.0), 11);
  EXPECT_EQ(bins.bin_of(349.0), 11);
  EXPECT_EQ(bins.bin_of(348.999), 10);
  EXPECT_EQ(bins.bin_of(-90.0), 8);      // 270 is in 259-289
  EXPECT_EQ(bins.bin_of(199.0), 6);
  EXPECT_EQ(bins.bin_of(198.5), 5);
}

TEST(Azimuth, BinOfNonFiniteIsMinusOne) {
  const auto& bins = project_tables().az_bins;
  EXPECT_EQ(bins.bin_of(std::numeric_limits<double>::quiet_NaN()), -1);
  EXPECT_EQ(bins.bin_of(std::numeric_limits<double>::infinity()), -1);
  EXPECT_EQ(bins.bin_of(-std::numeric_limits<double>::infinity()), -1);
}

TEST(Azimuth, WrappingBinContains) {
  const topo::AzBin north{349, 19};
  EXPECT_TRUE(north.contains(349.0));
  EXPECT_TRUE(north.contains(0.0));
  EXPECT_TRUE(north.contains(18.9));
  EXPECT_FALSE(north.contains(19.0));
  EXPECT_FALSE(north.contains(348.9));
  EXPECT_EQ(north.label(), "349-19");
}

// ---------------------------------------------------------------------------------------------
// az_bins.txt errors

const std::string az = "az_bins.txt";

TEST(AzBinsErrors, MissingBinLeavesGap) {
  TableFixture f;
  const int before = f.line_of(az, "49 79");
  f.delete_line(az, "79 109");
  expect_error(load_error(f), f.path(az), before, "gap in Az coverage from 79 to 109 degrees");
}

TEST(AzBinsErrors, DuplicatedBin) {
  TableFixture f;
  const int first = f.line_of(az, "49 79");
  const int line = f.replace_line(az, "79 109", "49 79");
  expect_error(load_error(f), f.path(az), line,
               "bin 49-79 duplicated (first at line " + std::to_string(first) + ")");
}

TEST(AzBinsErrors, OverlappingBins) {
  TableFixture f;
  const int first = f.replace_line(az, "49 79", "49 80");
  const int second = f.line_of(az, "79 109");
  expect_error(load_error(f), f.path(az), second,
               "bin 79-109 overlaps bin 49-80 (line " + std::to_string(first) + ")");
}

TEST(AzBinsErrors, OverlapOfTheWrappingBinIsReportedAtItsLine) {
  // The wrapping bin is the last line but overlaps the first: the later line is its own.
  TableFixture f;
  const int first = f.line_of(az, "19 49");
  const int line = f.replace_line(az, "349 19", "349 20");
  expect_error(load_error(f), f.path(az), line,
               "bin 349-20 overlaps bin 19-49 (line " + std::to_string(first) + ")");
}

TEST(AzBinsErrors, DegreesBeyondIntAreNotANumber) {
  TableFixture f;
  const int line = f.replace_line(az, "79 109", "79 99999999999");
  expect_error(load_error(f), f.path(az), line, "az_to '99999999999' is not a whole number");
}

TEST(AzBinsErrors, NegativeDegrees) {
  TableFixture f;
  const int line = f.replace_line(az, "79 109", "-1 109");
  expect_error(load_error(f), f.path(az), line, "az_from -1 out of range 0-359");
}

TEST(AzBinsErrors, GapBetweenBins) {
  TableFixture f;
  const int before = f.line_of(az, "49 79");
  f.replace_line(az, "79 109", "80 109");
  expect_error(load_error(f), f.path(az), before, "gap in Az coverage from 79 to 80 degrees");
}

TEST(AzBinsErrors, GapAtTheWrap) {
  TableFixture f;
  const int line = f.replace_line(az, "349 19", "349 18");
  expect_error(load_error(f), f.path(az), line, "gap in Az coverage from 18 to 19 degrees");
}

TEST(AzBinsErrors, FromEqualsTo) {
  TableFixture f;
  const int line = f.replace_line(az, "79 109", "79 79");
  expect_error(load_error(f), f.path(az), line, "bin 79-79 is empty");
}

TEST(AzBinsErrors, NonIntegerDegrees) {
  TableFixture f;
  const int line = f.replace_line(az, "79 109", "79.5 109");
  expect_error(load_error(f), f.path(az), line, "az_from '79.5' is not a whole number of degrees");
}

TEST(AzBinsErrors, FromOutOfRange) {
  TableFixture f;
  const int line = f.replace_line(az, "349 19", "360 19");
  expect_error(load_error(f), f.path(az), line, "az_from 360 out of range 0-359");
}

TEST(AzBinsErrors, ToOutOfRange) {
  TableFixture f;
  const int line = f.replace_line(az, "349 19", "349 361");
  expect_error(load_error(f), f.path(az), line, "az_to 361 out of range 0-360");
}

TEST(AzBinsErrors, TrailingGarbage) {
  TableFixture f;
  const int line = f.replace_line(az, "79 109", "79 109 x");
  expect_error(load_error(f), f.path(az), line, "unexpected 'x' after the bin edges");
}

TEST(AzBinsErrors, MissingEdge) {
  TableFixture f;
  const int line = f.replace_line(az, "79 109", "79");
  expect_error(load_error(f), f.path(az), line, "expected '<az_from> <az_to>'");
}

TEST(AzBinsErrors, EmptyFile) {
  TableFixture f;
  f.write(az, "# only a comment\n\n   \n");
  expect_error(load_error(f), f.path(az), 0, "no data lines");
}

TEST(AzBins, OtherValidTilingsLoad) {
  TableFixture f;
  f.write(az, "180 360  # comment after data\n0 180\n");
  const topo::AzBins bins = topo::load_az_bins(f.path(az));
  ASSERT_EQ(bins.bins.size(), 2u);
  EXPECT_EQ(bins.bin_of(359.9), 0);
  EXPECT_EQ(bins.bin_of(0.0), 1);
  f.write(az, "0 360\n");
  EXPECT_EQ(topo::load_az_bins(f.path(az)).bin_of(123.0), 0);
}

// ---------------------------------------------------------------------------------------------
// geometry.txt errors

const std::string geo = "geometry.txt";
const std::string cell7 = "7 2 2 0 : 1 8 18";

TEST(GeometryErrors, IdOutOfRange) {
  TableFixture f;
  const int line = f.replace_line(geo, "18 2 1 1 : 1 6 7 17", "19 2 1 1 : 1 6 7 17");
  expect_error(load_error(f), f.path(geo), line, "macrocell 19 out of range 0-18");
}

TEST(GeometryErrors, IdDefinedTwice) {
  TableFixture f;
  const int first = f.line_of(geo, "17 2 0 2 : 6 16 18");
  const int line = f.replace_line(geo, "18 2 1 1 : 1 6 7 17", "17 2 0 2 : 6 16 18");
  expect_error(load_error(f), f.path(geo), line,
               "macrocell 17 defined twice (first at line " + std::to_string(first) + ")");
}

TEST(GeometryErrors, IdMissing) {
  TableFixture f;
  f.delete_line(geo, "18 2 1 1 : 1 6 7 17");
  expect_error(load_error(f), f.path(geo), 0, "macrocell 18 missing");
}

TEST(GeometryErrors, RingInvalid) {
  TableFixture f;
  const int line = f.replace_line(geo, cell7, "7 3 2 0 : 1 8 18");
  expect_error(load_error(f), f.path(geo), line, "ring 3 invalid");
}

TEST(GeometryErrors, RingDoesNotMatchId) {
  TableFixture f;
  const int line = f.replace_line(geo, cell7, "7 1 2 0 : 1 8 18");
  expect_error(load_error(f), f.path(geo), line, "macrocell 7 has ring 1 but belongs to ring 2");
}

TEST(GeometryErrors, NeighboursNotSymmetric) {
  TableFixture f;
  f.replace_line(geo, "1 1 1 0 : 0 2 6 7 8 18", "1 1 1 0 : 0 2 6 8 18");
  expect_error(load_error(f), f.path(geo), f.line_of(geo, cell7),
               "macrocell 7 lists 1 as a neighbour, but macrocell 1 does not list 7");
}

TEST(GeometryErrors, NeighboursDoNotMatchCoordinates) {
  TableFixture f;  // 7 and 9 listed as (symmetric) neighbours although two hexagons apart
  const int line = f.replace_line(geo, cell7, "7 2 2 0 : 1 8 9 18");
  f.replace_line(geo, "9 2 2 -2 : 2 8 10", "9 2 2 -2 : 2 7 8 10");
  expect_error(load_error(f), f.path(geo), line,
               "neighbours of macrocell 7 do not match its coordinates (2, 0): adjacent but not "
               "listed: [], listed but not adjacent: [9]");
}

TEST(GeometryErrors, CoordinatesMovedAwayFromNeighbours) {
  TableFixture f;
  f.replace_line(geo, cell7, "7 2 3 0 : 1 8 18");
  // Macrocell 1 (read before 7) no longer touches 7's hexagon.
  expect_error(load_error(f), f.path(geo), f.line_of(geo, "1 1 1 0 : 0 2 6 7 8 18"),
               "listed but not adjacent: [7]");
}

TEST(GeometryErrors, TwoCellsAtSamePosition) {
  TableFixture f;
  f.replace_line(geo, cell7, "7 2 2 -1 : 1 8 18");
  expect_error(load_error(f), f.path(geo), f.line_of(geo, "8 2 2 -1 : 1 2 7 9"),
               "macrocell 8 has the same coordinates (2, -1) as macrocell 7");
}

TEST(GeometryErrors, SelfAsNeighbour) {
  TableFixture f;
  const int line = f.replace_line(geo, cell7, "7 2 2 0 : 1 7 8 18");
  expect_error(load_error(f), f.path(geo), line, "macrocell 7 lists itself as a neighbour");
}

TEST(GeometryErrors, DuplicateNeighbour) {
  TableFixture f;
  const int line = f.replace_line(geo, cell7, "7 2 2 0 : 1 8 8 18");
  expect_error(load_error(f), f.path(geo), line, "neighbour 8 listed twice");
}

TEST(GeometryErrors, NeighbourOutOfRange) {
  TableFixture f;
  const int line = f.replace_line(geo, cell7, "7 2 2 0 : 1 8 18 19");
  expect_error(load_error(f), f.path(geo), line, "neighbour 19 out of range 0-18");
}

TEST(GeometryErrors, TrailingGarbageAfterNeighbours) {
  TableFixture f;
  const int line = f.replace_line(geo, cell7, "7 2 2 0 : 1 8 18 x");
  expect_error(load_error(f), f.path(geo), line, "neighbour 'x' is not an integer");
}

TEST(GeometryErrors, TrailingGarbageBeforeColon) {
  TableFixture f;
  const int line = f.replace_line(geo, cell7, "7 2 2 0 5 : 1 8 18");
  expect_error(load_error(f), f.path(geo), line, "unexpected '5' before ':'");
}

TEST(GeometryErrors, MissingColon) {
  TableFixture f;
  const int line = f.replace_line(geo, cell7, "7 2 2 0 1 8 18");
  expect_error(load_error(f), f.path(geo), line, "missing ':'");
}

TEST(GeometryErrors, CoordinateOutOfRange) {
  TableFixture f;
  int line = f.replace_line(geo, cell7, "7 2 100 0 : 1 8 18");
  expect_error(load_error(f), f.path(geo), line, "q 100 out of range -99 to 99");
  line = f.replace_line(geo, "7 2 100 0 : 1 8 18", "7 2 2 -100 : 1 8 18");
  expect_error(load_error(f), f.path(geo), line, "r -100 out of range -99 to 99");
}

TEST(GeometryErrors, TooFewFieldsBeforeColon) {
  TableFixture f;
  const int line = f.replace_line(geo, cell7, "7 2 2 : 1 8 18");
  expect_error(load_error(f), f.path(geo), line, "expected '<id> <ring> <q> <r> : <neighbours>'");
}

TEST(GeometryErrors, NonIntegerCoordinate) {
  TableFixture f;
  const int line = f.replace_line(geo, cell7, "7 2 2.5 0 : 1 8 18");
  expect_error(load_error(f), f.path(geo), line, "q '2.5' is not an integer");
}

TEST(GeometryErrors, EmptyFile) {
  TableFixture f;
  f.write(geo, "");
  expect_error(load_error(f), f.path(geo), 0, "no data lines");
}

// ---------------------------------------------------------------------------------------------
// selection.txt errors

const std::string sel = "selection.txt";
const std::string row_19_49_0 = "19-49 0 : 0, 1, 2";
const std::string row_19_49_18 = "19-49 18 : 7, 18";

TEST(SelectionErrors, UnknownAzRange) {
  TableFixture f;
  const int line = f.replace_line(sel, row_19_49_0, "20-49 0 : 0, 1, 2");
  expect_error(load_error(f), f.path(sel), line,
               "Az range '20-49' is not one of the Az bins (19-49, 49-79, 79-109");
}

TEST(SelectionErrors, M1OutOfRange) {
  TableFixture f;
  const int line = f.replace_line(sel, row_19_49_18, "19-49 19 : 7, 18");
  expect_error(load_error(f), f.path(sel), line, "macrocell 19 out of range 0-18");
}

TEST(SelectionErrors, M2OutOfRange) {
  TableFixture f;
  const int line = f.replace_line(sel, row_19_49_18, "19-49 18 : 7, 19");
  expect_error(load_error(f), f.path(sel), line, "macrocell 19 out of range 0-18");
}

TEST(SelectionErrors, RowMissing) {
  TableFixture f;
  f.delete_line(sel, row_19_49_18);
  expect_error(load_error(f), f.path(sel), 0, "row 19-49 M1 18 missing");
}

TEST(SelectionErrors, RowMissingInWrappingBin) {
  TableFixture f;
  f.delete_line(sel, "349-19 7 : 7, 8");
  expect_error(load_error(f), f.path(sel), 0, "row 349-19 M1 7 missing");
}

TEST(SelectionErrors, RowDuplicated) {
  TableFixture f;
  const int first = f.line_of(sel, row_19_49_0);
  const int line = f.replace_line(sel, "49-79 0 : 0, 1, 2, 6", row_19_49_0);
  expect_error(load_error(f), f.path(sel), line,
               "row 19-49 M1 0 duplicated (first at line " + std::to_string(first) + ")");
}

TEST(SelectionErrors, EntryDuplicatedInRow) {
  TableFixture f;
  const int line = f.replace_line(sel, row_19_49_0, "19-49 0 : 0, 1, 1");
  expect_error(load_error(f), f.path(sel), line, "macrocell 1 listed twice in this row");
}

TEST(SelectionErrors, EntryNotANeighbour) {
  TableFixture f;
  const int line = f.replace_line(sel, row_19_49_0, "19-49 0 : 0, 1, 9");
  expect_error(load_error(f), f.path(sel), line,
               "M2 macrocell 9 is neither M1 macrocell 0 nor one of its neighbours");
}

TEST(SelectionErrors, TrailingGarbageBeforeColon) {
  TableFixture f;
  const int line = f.replace_line(sel, row_19_49_0, "19-49 0 x : 0, 1, 2");
  expect_error(load_error(f), f.path(sel), line, "unexpected 'x' before ':'");
}

TEST(SelectionErrors, TrailingGarbageAfterList) {
  TableFixture f;
  const int line = f.replace_line(sel, row_19_49_0, "19-49 0 : 0, 1, 2x");
  expect_error(load_error(f), f.path(sel), line, "macrocell '2x' is not an integer");
}

TEST(SelectionErrors, MissingColon) {
  TableFixture f;
  const int line = f.replace_line(sel, row_19_49_0, "19-49 0 0, 1, 2");
  expect_error(load_error(f), f.path(sel), line, "missing ':'");
}

TEST(SelectionErrors, TooFewFieldsBeforeColon) {
  TableFixture f;
  const int line = f.replace_line(sel, row_19_49_0, "19-49 : 0, 1, 2");
  expect_error(load_error(f), f.path(sel), line, "expected '<az_from>-<az_to> <m1> : <m2>");
}

TEST(SelectionErrors, ListStartsWithAComma) {
  TableFixture f;
  const int line = f.replace_line(sel, row_19_49_0, "19-49 0 : , 0, 1, 2");
  expect_error(load_error(f), f.path(sel), line, "M2 list starts with a comma");
}

TEST(SelectionErrors, DoubleComma) {
  TableFixture f;
  const int line = f.replace_line(sel, row_19_49_0, "19-49 0 : 0,,1");
  expect_error(load_error(f), f.path(sel), line, "empty entry in the M2 list");
}

TEST(SelectionErrors, MissingComma) {
  TableFixture f;
  const int line = f.replace_line(sel, row_19_49_0, "19-49 0 : 0, 1 2");
  expect_error(load_error(f), f.path(sel), line, "missing ',' between M2 entries in '1 2'");
}

TEST(SelectionErrors, TrailingComma) {
  TableFixture f;
  const int line = f.replace_line(sel, row_19_49_0, "19-49 0 : 0, 1, 2,");
  expect_error(load_error(f), f.path(sel), line, "trailing comma");
}

TEST(SelectionErrors, EmptyListWithoutDash) {
  TableFixture f;
  const int line = f.replace_line(sel, row_19_49_0, "19-49 0 :");
  expect_error(load_error(f), f.path(sel), line, "empty M2 list");
}

TEST(SelectionErrors, EmptyFile) {
  TableFixture f;
  f.write(sel, "# nothing here\n");
  expect_error(load_error(f), f.path(sel), 0, "no data lines");
}

TEST(Selection, DashMeansEmptyRow) {
  TableFixture f;
  f.replace_line(sel, row_19_49_0, "19-49 0 : -   # nothing accepted");
  const topo::Tables tables = topo::load_tables(f.files());
  EXPECT_TRUE(tables.az_tables[0].rows[0].none());
  EXPECT_EQ(tables.az_tables[0].combinations(), 46);
}

// The default table set: the first folder that exists, and a clear error naming every folder
// tried when none does (an installed tool whose share/topo/tables was removed, say).
TEST(DefaultTables, TheFirstExistingFolderIsTaken) {
  const std::string real = fs::path(topo::TableFiles::project_defaults().geometry).parent_path();
  EXPECT_EQ(topo::first_tables_dir({"/nonexistent/topo/a", real, "/nonexistent/topo/b"}), real);
}

TEST(DefaultTables, NoExistingFolderIsAnErrorNamingEach) {
  try {
    topo::first_tables_dir({"/nonexistent/topo/a", "/nonexistent/topo/b"});
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("/nonexistent/topo/a"), std::string::npos) << what;
    EXPECT_NE(what.find("/nonexistent/topo/b"), std::string::npos) << what;
    EXPECT_NE(what.find("--tables"), std::string::npos) << what;
  }
}

// In the build tree no share/topo/tables sits beside the executable: the build's set is taken.
TEST(DefaultTables, TheBuildTreeUsesTheBuildsSet) {
  EXPECT_EQ(fs::weakly_canonical(topo::default_tables_dir()), fs::weakly_canonical(TOPO_TABLES_DIR));
}

}  // namespace

// Recorded events for the offline (piggy-back) analysis of topo-filter: one event per line,
//
//   <id> <az> <MAGIC-I macrocells> <MAGIC-II macrocells>
//
// separated by blanks or tabs. <id> is any token; <az> the pointing Az in degrees (any real
// value, wrapped modulo 360; '-' when no valid Az was recorded, which fails open). Macrocells
// are either a comma-separated list of ids 0-18 ("0,1,2", "7"), a 19-bit hex mask with a 0x
// prefix ("0x00007" = cells 0, 1, 2), or '-' for none. Blank lines and lines starting with
// '#' are ignored; anything after a '#' that follows the four fields is a comment.
// Read with the weight column (topo-derive), an optional fifth field is the event's weight, a
// finite number >= 0.
#pragma once

#include <cmath>
#include <functional>
#include <istream>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "topo/fast_decision.hpp"

namespace topo::chain {

struct RecordedEvent {
  std::string id;
  double az_deg = std::numeric_limits<double>::quiet_NaN();  // NaN: no valid Az
  Mask m1 = 0;
  Mask m2 = 0;
  long line = 0;      // in the input
  double weight = 1;  // the fifth field when read with the weight column
};

// What is wrong with one line (no file or line number: the caller adds them).
class LineError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The cells of one field; throws LineError naming the problem.
Mask parse_cells(std::string_view field);
// One line: nullopt for a blank or comment line; throws LineError for a bad one.
std::optional<RecordedEvent> parse_event_line(std::string_view line, bool weight_column = false);

struct SkippedLine {
  long line = 0;
  std::string reason;
};

struct EventFile {
  std::vector<RecordedEvent> events;
  std::vector<SkippedLine> skipped;  // only with skip_bad
};

// A bad line, as "<file>:<line>: <what is wrong>".
class EventFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Reads every line. A bad line throws EventFileError, or with skip_bad is recorded in
// `skipped` and the reading goes on. `progress`, if set, is called with the line number every
// 2^20 lines.
EventFile read_events(std::istream& in, const std::string& name, bool skip_bad,
                      const std::function<void(long)>& progress = {}, bool weight_column = false);

}  // namespace topo::chain

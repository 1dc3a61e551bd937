// Invariants of topo-filter's event-file parser (topo::chain::read_events). The file is read
// twice, strictly and with skip_bad; the two readings must agree, and every accepted event,
// written back in both cell notations, must parse to the same event.
#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <sstream>

#include "invariants.hpp"
#include "topo/event_file.hpp"

namespace topo_fuzz {

namespace {

using topo::chain::EventFile;
using topo::chain::Mask;
using topo::chain::RecordedEvent;

const std::string fuzz_name = "fuzz-events.txt";

EventFile read(std::string_view input, bool skip_bad) {
  std::istringstream in{std::string(input)};
  return topo::chain::read_events(in, fuzz_name, skip_bad);
}

// "<name>:<line>: <reason>" with 1 <= line <= the input's lines; returns the line.
long error_line(const topo::chain::EventFileError& e, std::string_view input) {
  const std::string what = e.what();
  const std::string prefix = fuzz_name + ":";
  expect(what.rfind(prefix, 0) == 0, "EventFileError lacks the file name: " + what);
  char* end = nullptr;
  const long line = std::strtol(what.c_str() + prefix.size(), &end, 10);
  expect(end != what.c_str() + prefix.size() && std::strncmp(end, ": ", 2) == 0 && end[2] != 0,
         "EventFileError lacks '<line>: <reason>': " + what);
  expect(line >= 1 && line <= count_lines(input),
         "EventFileError line " + std::to_string(line) + " outside the input: " + what);
  return line;
}

bool same_event(const RecordedEvent& a, const RecordedEvent& b) {
  const bool same_az = (std::isnan(a.az_deg) && std::isnan(b.az_deg)) || a.az_deg == b.az_deg;
  return a.id == b.id && same_az && a.m1 == b.m1 && a.m2 == b.m2;
}

std::string cell_list(Mask m) {
  if (m == 0) return "-";
  std::string text;
  for (int cell = 0; cell < topo::n_macrocells; ++cell) {
    if ((m >> cell & 1u) == 0) continue;
    text += (text.empty() ? "" : ",") + std::to_string(cell);
  }
  return text;
}

std::string az_text(double az) {
  if (std::isnan(az)) return "-";
  char text[40];
  std::snprintf(text, sizeof text, "%.17g", az);
  return text;
}

std::string hex_mask(Mask m) {
  char text[16];
  std::snprintf(text, sizeof text, "0x%05" PRIx32, m);
  return text;
}

void expect_round_trip(const RecordedEvent& e, const std::string& line) {
  try {
    const auto again = topo::chain::parse_event_line(line);
    expect(again && same_event(*again, e), "event written back as '" + line + "' differs");
  } catch (const topo::chain::LineError& err) {
    violated("event written back as '" + line + "' no longer parses: " + err.what());
  }
}

void validate_event(const RecordedEvent& e, long previous_line, long lines) {
  expect(e.line > previous_line && e.line <= lines, "event line numbers out of order");
  expect(!e.id.empty() && e.id[0] != '#' && e.id.find_first_of(" \t\r\n") == std::string::npos,
         "event id '" + e.id + "' is empty, a comment or holds a blank");
  expect(std::isnan(e.az_deg) || std::isfinite(e.az_deg), "event Az is infinite");
  expect(e.m1 <= topo::chain::all_cells_mask && e.m2 <= topo::chain::all_cells_mask,
         "event mask has bits above the 19 macrocells");
  const std::string head = e.id + " " + az_text(e.az_deg) + " ";
  expect_round_trip(e, head + hex_mask(e.m1) + " " + hex_mask(e.m2));
  expect_round_trip(e, head + cell_list(e.m1) + "\t" + cell_list(e.m2) + " # written back");
}

// With skip_bad nothing throws: every line is an event, skipped, or blank/comment, in order.
void validate_lenient(const EventFile& file, long lines) {
  long previous = 0;
  for (const RecordedEvent& e : file.events) {
    validate_event(e, previous, lines);
    previous = e.line;
  }
  previous = 0;
  for (const auto& skipped : file.skipped) {
    expect(skipped.line > previous && skipped.line <= lines && !skipped.reason.empty(),
           "skipped lines out of order or without a reason");
    previous = skipped.line;
    for (const RecordedEvent& e : file.events) {
      expect(e.line != skipped.line, "a line is both an event and skipped");
    }
  }
}

// The strict reading fails on the first line that skip_bad skips, or takes the same events.
void compare_readings(std::string_view input, const EventFile& lenient) {
  try {
    const EventFile strict = read(input, false);
    expect(lenient.skipped.empty(), "strict reading accepted a line that skip_bad skips");
    expect(strict.skipped.empty(), "strict reading reports skipped lines");
    expect(strict.events.size() == lenient.events.size(), "the readings differ in events");
    for (std::size_t i = 0; i < strict.events.size(); ++i) {
      expect(same_event(strict.events[i], lenient.events[i]) &&
                 strict.events[i].line == lenient.events[i].line,
             "the readings differ in event " + std::to_string(i));
    }
  } catch (const topo::chain::EventFileError& e) {
    const long line = error_line(e, input);
    expect(!lenient.skipped.empty() && lenient.skipped.front().line == line,
           std::string("strict reading fails at a line that skip_bad does not skip first: ") +
               e.what());
  }
}

}  // namespace

std::string check_event_file(std::string_view input) {
  return guarded([&] {
    const EventFile lenient = read(input, true);
    validate_lenient(lenient, count_lines(input));
    compare_readings(input, lenient);
  });
}

}  // namespace topo_fuzz

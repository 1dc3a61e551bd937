#include "topo/event_file.hpp"

#include <charconv>

namespace topo::chain {

namespace {

bool blank(char c) { return c == ' ' || c == '\t' || c == '\r'; }

// Splits off the next blank-separated token; empty at the end of the line.
std::string_view next_token(std::string_view& rest) {
  std::size_t i = 0;
  while (i < rest.size() && blank(rest[i])) ++i;
  std::size_t j = i;
  while (j < rest.size() && !blank(rest[j])) ++j;
  const std::string_view token = rest.substr(i, j - i);
  rest.remove_prefix(j);
  return token;
}

std::string quoted(std::string_view s) { return "'" + std::string(s) + "'"; }

Mask parse_hex_mask(std::string_view field) {
  const std::string_view digits = field.substr(2);
  unsigned long value = 0;
  const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), value, 16);
  if (digits.empty() || ec != std::errc() || end != digits.data() + digits.size())
    throw LineError("macrocell mask " + quoted(field) + " is not a hex number");
  if (value > all_cells_mask)
    throw LineError("macrocell mask " + quoted(field) + " has bits above the 19 macrocells");
  return static_cast<Mask>(value);
}

Mask parse_cell_list(std::string_view field) {
  Mask m = 0;
  const char* p = field.data();
  const char* const end = field.data() + field.size();
  for (;;) {
    int cell = -1;
    const auto [next, ec] = std::from_chars(p, end, cell);
    if (ec != std::errc() || next == p)
      throw LineError("macrocell list " + quoted(field) + ": expected a cell number at " +
                      quoted(std::string_view(p, static_cast<std::size_t>(end - p))));
    if (cell < 0 || cell >= n_macrocells)
      throw LineError("macrocell list " + quoted(field) + ": cell " + std::to_string(cell) +
                      " is not in 0-18");
    m |= Mask{1} << cell;
    if (next == end) return m;
    if (*next != ',' || next + 1 == end)
      throw LineError("macrocell list " + quoted(field) + ": expected ',' between cells");
    p = next + 1;
  }
}

double parse_az(std::string_view field) {
  if (field == "-") return std::numeric_limits<double>::quiet_NaN();
  double az = 0;
  const auto [end, ec] = std::from_chars(field.data(), field.data() + field.size(), az);
  if (ec != std::errc() || end != field.data() + field.size() || !std::isfinite(az))
    throw LineError("Az " + quoted(field) + " is not a finite number of degrees (or '-')");
  return az;
}

double parse_weight(std::string_view field) {
  double w = 0;
  const auto [end, ec] = std::from_chars(field.data(), field.data() + field.size(), w);
  if (ec != std::errc() || end != field.data() + field.size() || !std::isfinite(w) || w < 0)
    throw LineError("weight " + quoted(field) + " is not a finite number >= 0");
  return w;
}

}  // namespace

Mask parse_cells(std::string_view field) {
  if (field == "-") return 0;
  if (field.size() > 2 && field[0] == '0' && (field[1] == 'x' || field[1] == 'X'))
    return parse_hex_mask(field);
  return parse_cell_list(field);
}

std::optional<RecordedEvent> parse_event_line(std::string_view line, bool weight_column) {
  std::string_view rest = line;
  const std::string_view id = next_token(rest);
  if (id.empty() || id[0] == '#') return std::nullopt;
  const std::string_view az = next_token(rest), m1 = next_token(rest), m2 = next_token(rest);
  if (m2.empty())
    throw LineError("expected 4 fields (id, Az, MAGIC-I cells, MAGIC-II cells), got " +
                    std::to_string(m1.empty() ? (az.empty() ? 1 : 2) : 3));
  std::string_view extra = next_token(rest);
  RecordedEvent e;
  if (weight_column && !extra.empty() && extra[0] != '#') {
    e.weight = parse_weight(extra);
    extra = next_token(rest);
  }
  if (!extra.empty() && extra[0] != '#')
    throw LineError("unexpected " + std::string(weight_column ? "6th" : "5th") + " field " +
                    quoted(extra) + " (comments start with '#')");
  e.id = std::string(id);
  e.az_deg = parse_az(az);
  e.m1 = parse_cells(m1);
  e.m2 = parse_cells(m2);
  return e;
}

EventFile read_events(std::istream& in, const std::string& name, bool skip_bad,
                      const std::function<void(long)>& progress, bool weight_column) {
  EventFile file;
  std::string text;
  for (long number = 1; std::getline(in, text); ++number) {
    if (progress && (number & ((1L << 20) - 1)) == 0) progress(number);
    try {
      std::optional<RecordedEvent> e = parse_event_line(text, weight_column);
      if (!e) continue;
      e->line = number;
      file.events.push_back(std::move(*e));
    } catch (const LineError& err) {
      if (!skip_bad) throw EventFileError(name + ":" + std::to_string(number) + ": " + err.what());
      file.skipped.push_back({number, err.what()});
    }
  }
  if (in.bad()) throw EventFileError(name + ": read error");
  return file;
}

}  // namespace topo::chain

#include "topo/board_io.hpp"

#include <cstdio>
#include <sstream>

namespace topo {

namespace {

// "0x00005 {0,2}": the raw 19-bit value and the macrocells it names.
std::string describe(const Pattern& p) {
  char hex[16];
  std::snprintf(hex, sizeof hex, "0x%05lx", p.to_ulong());
  std::string text = hex;
  text += " {";
  bool first = true;
  for (int i = 0; i < n_macrocells; ++i) {
    if (!p.test(i)) continue;
    if (!first) text += ",";
    text += std::to_string(i);
    first = false;
  }
  return text + "}";
}

// The list's formats (topo/board_interface.def): how describe() prints a field's value.
template <class T>
void describe_count(std::ostream& s, const T& v) {
  s << v;
}
void describe_turn(std::ostream& s, std::uint16_t v) {
  s << v << " (" << az_deg_of_turn(v) << " deg)";
}
void describe_ms(std::ostream& s, std::uint16_t v) { s << v << " ms"; }
void describe_pattern(std::ostream& s, const Pattern& p) { s << describe(p); }

// "name   = ": the name padded to the longest of its record, so that the values line up.
void label(std::ostream& s, const std::string& name, std::size_t width) {
  s << name << std::string(width - name.size(), ' ') << " = ";
}

// The telescope's two samples, in time order: "m1.rise.l1 = 0" and so on.
void describe_lines(std::ostream& s, const char* name, const TelescopeLines& lines) {
  for (int half = 0; half < 2; ++half) {
    const LineSample& x = lines.sample(half);
    const char* edge = half == 0 ? "rise" : "fall";
    s << name << "." << edge << ".l1 = " << x.l1 << "\n"
      << name << "." << edge << ".mc = " << describe(x.mc) << "\n";
  }
}

constexpr std::size_t longest_control_name() {
  std::size_t n = sizeof "reset" - 1;
#define TOPO_CONTROL(port, field, type, width, format, doc) \
  n = n > sizeof #port - 1 ? n : sizeof #port - 1;
#define TOPO_PULSE TOPO_CONTROL
#include "topo/board_interface.def"
  return n;
}

constexpr std::size_t longest_output_name() {
  std::size_t n = 0;
#define TOPO_OUTPUT(port, type, width, format, doc) \
  n = n > sizeof #port - 1 ? n : sizeof #port - 1;
#include "topo/board_interface.def"
  return n;
}

}  // namespace

std::string describe(const RawInputs& in) {
  std::ostringstream s;
  constexpr std::size_t w = longest_control_name();
  // A telescope's lines are printed whole, at their first port (l1).
#define TOPO_LINES(tel, kind, width, doc) TOPO_DESCRIBE_LINES_##kind(tel)
#define TOPO_DESCRIBE_LINES_l1(tel) describe_lines(s, #tel, in.tel);
#define TOPO_DESCRIBE_LINES_mc(tel)
#define TOPO_CONTROL(port, field, type, width, format, doc) \
  label(s, #port, w);                                       \
  describe_##format(s, in.field);                           \
  s << "\n";
#define TOPO_PULSE TOPO_CONTROL
#include "topo/board_interface.def"
#undef TOPO_DESCRIBE_LINES_l1
#undef TOPO_DESCRIBE_LINES_mc
  label(s, "reset", w);
  s << in.reset << "\n";
  return s.str();
}

std::string describe(const BoardOutputs& out) {
  std::ostringstream s;
  constexpr std::size_t w = longest_output_name();
#define TOPO_OUTPUT(port, type, width, format, doc) \
  label(s, #port, w);                               \
  describe_##format(s, out.port);                   \
  s << "\n";
#include "topo/board_interface.def"
  return s.str();
}

bool BoardOutputs::operator==(const BoardOutputs& o) const {
  bool same = true;
#define TOPO_OUTPUT(port, type, width, format, doc) same = same && port == o.port;
#include "topo/board_interface.def"
  return same;
}

std::vector<std::string> differing_outputs(const BoardOutputs& a, const BoardOutputs& b) {
  std::vector<std::string> fields;
#define TOPO_OUTPUT(port, type, width, format, doc) \
  if (a.port != b.port) fields.push_back(#port);
#include "topo/board_interface.def"
  return fields;
}

}  // namespace topo

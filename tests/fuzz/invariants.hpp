// What the fuzz targets and the replay test hold every parser to. A parse either throws the
// parser's documented error type with a "<file>:<line>: " message (line within the input), or
// returns data that passes an independent validation here. Anything else (another exception
// type, a crash, a sanitizer report) is a finding.
//
// Each check_* function takes the raw input bytes and returns "" when the invariants hold,
// otherwise one line saying which one failed; the fuzz targets abort on it, the replay test
// reports it as a GoogleTest failure.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <string_view>
#include <typeinfo>

namespace topo_fuzz {

// An invariant that does not hold (thrown inside a check, caught by guarded()).
struct Violation {
  std::string what;
};

[[noreturn]] inline void violated(const std::string& what) { throw Violation{what}; }

inline void expect(bool condition, const std::string& what) {
  if (!condition) violated(what);
}

// Runs one check: "" when it passes, the violation otherwise. An exception the parser must not
// throw is a violation too, named by its type, so the replay test can say what escaped.
template <typename Check>
std::string guarded(Check&& check) {
  try {
    check();
    return {};
  } catch (const Violation& v) {
    return v.what;
  } catch (const std::exception& e) {
    return std::string("unexpected exception ") + typeid(e).name() + ": " + e.what();
  } catch (...) {
    return "unexpected exception of a non-std type";
  }
}

// How many lines std::getline reads from the text (the last may lack its newline).
inline int count_lines(std::string_view text) {
  int lines = 0;
  for (char c : text) lines += c == '\n';
  if (!text.empty() && text.back() != '\n') ++lines;
  return lines;
}

// In a fuzz target: a violation aborts, which libFuzzer reports with the input that caused it.
inline void abort_on_violation(const std::string& violation) {
  if (violation.empty()) return;
  std::fprintf(stderr, "fuzz invariant violated: %s\n", violation.c_str());
  std::abort();
}

inline std::string_view bytes(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

// The checks, one per fuzz target (table_invariants.cpp, event_invariants.cpp).
std::string check_geometry(std::string_view input);
std::string check_az_bins(std::string_view input);
std::string check_selection(std::string_view input);  // against the project's geometry and bins
std::string check_table_set(std::string_view input);  // three files, see table_invariants.cpp
std::string check_event_file(std::string_view input);

}  // namespace topo_fuzz

// How the kernel declares its registers: each group of registers is one list, from which come
// the members, the visit() that names and describes them (the generated Verilog's register
// names and comments) and their reset values. Nothing else declares a register.
#pragma once

#include <array>
#include <cstdint>
#include <string>

namespace topo::hls {

// How the generator writes a register: with or without the synchronous reset, and whether
// synthesis must keep it apart from registers with the same next state.
struct RegKind {
  bool reset;  // set to reset_value by rst_i (state); false: a pure pipeline stage, guarded by a
               // valid bit
  bool keep;   // not to be merged with registers of the same next state (a replica that spreads
               // a high fan-out, or one placed by other logic)
  std::uint64_t reset_value = 0;  // the value rst_i loads
};
inline constexpr RegKind state_reg{true, false};      // reset to 0
inline constexpr RegKind pipe_reg{false, false};      // no reset
inline constexpr RegKind copy_reg{true, true};        // reset to 0, kept apart
inline constexpr RegKind kept_pipe_reg{false, true};  // no reset, kept apart
constexpr RegKind reset_to(std::uint64_t value) { return RegKind{true, false, value}; }

// A register array's comment for element `number`: every '#' replaced by the number.
inline std::string numbered(const std::string& comment, int number) {
  std::string out;
  for (char c : comment) out += c == '#' ? std::to_string(number) : std::string(1, c);
  return out;
}

}  // namespace topo::hls

// A register list is a macro LIST(REG, REG_IF, REGS) whose entries are
//   REG(name, width, kind, comment)      the register B<width> name
//   REG_IF(exists, name, width, kind, comment)
//                                        the same, but a register only when `exists` (a
//                                        constant of Cfg); otherwise a member nothing uses
//   REGS(name, count, first, width, kind, comment)
//                                        registers name[0 .. count - 1], in the Verilog
//                                        name<first>, name<first + 1>, ...; a '#' in the comment
//                                        stands for that number
// TOPO_HLS_REGISTERS(LIST) inside a struct declares the members and
//   visit(prefix, f) / visit(f): f(prefix + name, member, comment, kind) for each register.
#define TOPO_HLS_REG_MEMBER(name, width, kind, comment) B<width> name;
#define TOPO_HLS_REG_IF_MEMBER(exists, name, width, kind, comment) B<width> name;
#define TOPO_HLS_REGS_MEMBER(name, count, first, width, kind, comment) \
  std::array<B<width>, count> name;
#define TOPO_HLS_REG_VISIT(name, width, kind, comment) \
  f(prefix + #name, name, std::string(comment), kind);
#define TOPO_HLS_REG_IF_VISIT(exists, name, width, kind, comment) \
  if constexpr (exists) f(prefix + #name, name, std::string(comment), kind);
#define TOPO_HLS_REGS_VISIT(name, count, first, width, kind, comment) \
  for (int i = 0; i < (count); ++i)                                   \
    f(prefix + #name + std::to_string((first) + i), name[i],          \
      ::topo::hls::numbered(comment, (first) + i), kind);
#define TOPO_HLS_REGISTERS(LIST)                                                     \
  LIST(TOPO_HLS_REG_MEMBER, TOPO_HLS_REG_IF_MEMBER, TOPO_HLS_REGS_MEMBER)            \
  template <class F>                                                                 \
  void visit(const std::string& prefix, F&& f) {                                     \
    LIST(TOPO_HLS_REG_VISIT, TOPO_HLS_REG_IF_VISIT, TOPO_HLS_REGS_VISIT)             \
  }                                                                                  \
  template <class F>                                                                 \
  void visit(F&& f) {                                                                \
    visit(std::string(), f);                                                         \
  }

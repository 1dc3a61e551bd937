// ABC's proof of a miter's AIG (its one output never 1), shared by the core's and the board's
// equivalence proofs of the mutation run.
#pragma once

#include <string>

namespace topo::tb {

// Signal correspondence first (scorr: registers and gates of the two copies that hold the same
// value in every state reachable from the AIG's initial state, shown by induction, are merged;
// dc2 rewrites what is left), then PDR on what remains. Both keep the output's value on every
// input sequence from that state, so PDR's verdict is the miter's. What scorr merges is the
// bulk of a change's reach that the change never reaches in value: a reset value of one bit of
// the core's delay line input register duplicates the whole delay memory, of which one column
// can differ (100 MHz #2123: 3,537 registers, 2,311 after scorr; PDR alone 784 s of CPU, after
// scorr 0.2 s).
inline constexpr const char* abc_pdr_commands = "scorr; dc2; pdr";

// The script for `yosys-abc -c`: read `aiger`, then abc_pdr_commands within `seconds` of CPU
// (PDR's own -T). ABC prints "Property proved." or "... was asserted in frame N".
inline std::string abc_pdr_script(const std::string& aiger, long seconds) {
  return "read_aiger " + aiger + "; " + abc_pdr_commands + " -T " + std::to_string(seconds);
}

// The words of a /bin/sh command line that start yosys-abc (`abc`, its path) with the module
// `cpu_clock` preloaded (tb/src/abc_cpu_clock.cpp: its reads of the thread's CPU clock without
// a system call each, which halves a proof's time); its arguments follow.
inline std::string abc_command(const std::string& abc, const std::string& cpu_clock) {
  return "env LD_PRELOAD='" + cpu_clock + "' '" + abc + "'";
}

// The /bin/sh words that run abc_pdr_script on `aiger` within `seconds` in yosys-abc, started
// by abc_command, its output (stdout and stderr) written to `log`.
inline std::string abc_pdr_command(const std::string& abc, const std::string& cpu_clock,
                                   const std::string& aiger, long seconds, const std::string& log) {
  return abc_command(abc, cpu_clock) + " -c '" + abc_pdr_script(aiger, seconds) + "' > '" + log +
         "' 2>&1";
}

}  // namespace topo::tb

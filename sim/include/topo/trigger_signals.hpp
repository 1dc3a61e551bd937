// The MAGIC trigger signals that arrive at the veto board, as the paper describes them: the two
// telescopes and the figures of their L1 and macrocell pulses. The testbench's stimulus and the
// trigger-chain Monte Carlo both build on these (the board's own figures are the
// TimingContract's, topo/timing_contract.hpp).
#pragma once

#include <cstdint>

namespace topo {

enum class TelescopeId { m1 = 0, m2 = 1 };

struct TriggerSignals {
  static constexpr std::int64_t pulse_width_ps = 5'500;    // L1 / macrocell LVDS, 5.5 ns
  static constexpr double two_macrocell_fraction = 0.004;  // paper: P2M = 0.4% P1M
  static constexpr double l1_rate_m1_hz = 78e3;            // reduced DT, paper Table 1
  static constexpr double l1_rate_m2_hz = 125e3;
  static constexpr std::int64_t gamma_max_dt_ps = 5'000;   // |t(M2) - t(M1)| of a shower
};

}  // namespace topo

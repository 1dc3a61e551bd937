// The Az age (TIMING.md step 10): a free-running millisecond tick; the age restarts at every Az
// write and saturates. The Az is stale (decisions fail open) once its age reaches a non-zero
// limit; the compare (two register stages) and the flag (one) lag the age by
// az_stale_lag_cycles. Every carry chain ends in a register: the tick is known one step ahead,
// and the age's increment and saturation are registered every step, a write already taken into
// account (they are used only at a tick, never the step after one).
#pragma once

#include <cstdint>

#include "topo_hls/bits.hpp"
#include "topo_hls/kernel/controls.hpp"
#include "topo_hls/kernel/registers.hpp"

namespace topo::hls {

template <class Cfg, template <int> class B>
struct AzAgeLogic {
  using Controls = typename ControlLogic<Cfg, B>::Controls;
  static constexpr int age_bits = Cfg::az_age_bits;
  static constexpr int age_chunks = age_bits / 2;  // 2-bit chunks of the Az age
  static_assert(age_bits == 2 * age_chunks, "the age compare is split into 2-bit chunks");
  static_assert(Cfg::az_stale_lag_cycles == 3, "the age compare has three register stages");

  // The millisecond from two counters: ms_cycle_count, a free-running binary counter over the
  // largest power of two dividing the millisecond, and ms_wrap_count, its wraps.
#define TOPO_HLS_AZ_AGE_REGS(REG, REG_IF, REGS)                                                 \
  REG(ms_cycle_count, Cfg::ms_cycle_count_bits, state_reg,                                      \
      "cycles into the millisecond of Az age, low bits")                                        \
  REG(ms_wrap_count, Cfg::ms_wrap_count_bits, state_reg,                                        \
      "wraps of ms_cycle_count in the millisecond")                                             \
  REG(ms_wrap_count_plus1, Cfg::ms_wrap_count_bits, pipe_reg,                                   \
      "ms_wrap_count plus one, for the next wrap")                                              \
  REG(ms_wrap_count_at_last, 1, state_reg, "ms_wrap_count at its last value")                   \
  REG(ms_tick, 1, state_reg, "last cycle of a millisecond of Az age")                           \
  REG(az_age, age_bits, state_reg, "ms since the last Az write (saturating)")                   \
  REG(az_strobe_prev, 1, state_reg, "Az write strobe in force one step earlier")                \
  REG(az_age_plus1, age_bits, pipe_reg, "Az age plus one")                                      \
  REG(az_age_next, age_bits, pipe_reg, "Az age after the next tick (1 after a write)")          \
  REG(az_age_at_max, 1, pipe_reg, "Az age at its maximum")                                      \
  REG(az_age_full, 1, pipe_reg, "Az age at its maximum and not just written")                   \
  REG(age_above_limit, age_chunks, state_reg, "per 2-bit chunk: Az age above its limit")        \
  REG(age_equal_limit, age_chunks, state_reg, "per 2-bit chunk: Az age equal to its limit")     \
  REG(age_low_at_least_limit, 1, state_reg, "low byte of the Az age at or above the limit's")   \
  REG(age_high_above_limit, 1, state_reg, "high byte of the Az age above the limit's")          \
  REG(age_high_equal_limit, 1, state_reg, "high byte of the Az age equal to the limit's")       \
  REG(age_limit_set, 1, state_reg, "a non-zero Az age limit is set")                            \
  REG(age_limit_set_prev, 1, state_reg, "a non-zero limit was set one step earlier")            \
  REG(az_stale, 1, state_reg, "Az older than its limit: decisions fail open")
  struct AzAge {
    TOPO_HLS_REGISTERS(TOPO_HLS_AZ_AGE_REGS)
  };
#undef TOPO_HLS_AZ_AGE_REGS

  static void next(const Controls& ctrl, const AzAge& q, AzAge& d) {
    // The millisecond tick: its register is set one step ahead (the last wrap count is
    // registered too: it changes only at a wrap).
    using Cycles = B<Cfg::ms_cycle_count_bits>;
    using Wraps = B<Cfg::ms_wrap_count_bits>;
    constexpr std::uint64_t cycles_last = (std::uint64_t{1} << Cfg::ms_cycle_count_bits) - 1;
    const B<1> wraps = q.ms_cycle_count == Cycles(cycles_last);
    d.ms_cycle_count = q.ms_cycle_count + Cycles(1);
    // The wrap count's increment is registered every step: it is used only at a wrap, never
    // the step after one, so its carry chain ends in a register.
    d.ms_wrap_count_plus1 = q.ms_wrap_count + Wraps(1);
    d.ms_wrap_count = mux(wraps, mux(q.ms_wrap_count_at_last, Wraps(0), q.ms_wrap_count_plus1),
                          q.ms_wrap_count);
    d.ms_wrap_count_at_last = q.ms_wrap_count == Wraps(Cfg::ms_wraps - 1);
    d.ms_tick = (q.ms_cycle_count == Cycles(cycles_last - 1)) & q.ms_wrap_count_at_last;
    using Age = B<age_bits>;
    const Age age_max = Age((std::uint64_t{1} << age_bits) - 1);
    // The age after the next tick, one step ahead: after a write (this step or the last) the
    // age is 0, so it is 1, and the age is not full. Otherwise the age has not changed since
    // the last step (it changes only at a write or at a tick, and ticks are at least three
    // steps apart), so the increment and the maximum registered then still hold. Every carry
    // chain and wide AND ends in a register, and two LUT levels at most follow each: the tick
    // register's path is the advance (tick and not full, one LUT driving the 16 bits), then
    // each bit's LUT.
    static_assert((std::uint64_t{Cfg::ms_wraps} << Cfg::ms_cycle_count_bits) >= 3,
                  "the age's registered increment needs ticks at least three steps apart");
    d.az_strobe_prev = ctrl.az_strobe;
    const B<1> written = ctrl.az_strobe | q.az_strobe_prev;
    d.az_age_plus1 = q.az_age + Age(1);
    d.az_age_at_max = q.az_age == age_max;
    d.az_age_next = mux(written, Age(1), q.az_age_plus1);
    d.az_age_full = ~written & q.az_age_at_max;
    const B<1> advance = q.ms_tick & ~q.az_age_full;
    const Age aged = mux(advance, q.az_age_next, q.az_age);
    // A write clears the age. Written as an AND with the strobe spread over the width, so that
    // synthesis keeps it in the LUT rather than making the strobe a synchronous reset (whose
    // net it would promote to a slow global buffer: the core's worst path once).
    d.az_age = aged & mux(ctrl.az_strobe, Age(0), age_max);
    compare_next(ctrl, q, d);
  }

 private:
  // Age >= limit in three register stages (the lag az_stale_lag_cycles of the timing contract),
  // each at most two LUT4 levels: per 2-bit chunk above and equal; then the low byte at or
  // above, the high byte above and equal; then the whole compare with the limit set, the flag.
  static void compare_next(const Controls& ctrl, const AzAge& q, AzAge& d) {
    using Age = B<age_bits>;
    using Chunks = B<age_chunks>;
    Chunks above = Chunks(0), equal = Chunks(0);
    for (int i = 0; i < age_chunks; ++i) {
      const B<2> a = slice<2>(q.az_age, 2 * i), l = slice<2>(ctrl.az_timeout, 2 * i);
      const Chunks bit_i = Chunks(std::uint64_t{1} << i);
      above = above | mux(a > l, bit_i, Chunks(0));
      equal = equal | mux(a == l, bit_i, Chunks(0));
    }
    d.age_above_limit = above;
    d.age_equal_limit = equal;
    constexpr int half = age_chunks / 2;
    B<1> low_at_least = B<1>(1), high_above = B<1>(0), high_equal = B<1>(1);
    for (int i = 0; i < half; ++i)
      low_at_least = bit(q.age_above_limit, i) | (bit(q.age_equal_limit, i) & low_at_least);
    for (int i = half; i < age_chunks; ++i) {
      high_above = bit(q.age_above_limit, i) | (bit(q.age_equal_limit, i) & high_above);
      high_equal = high_equal & bit(q.age_equal_limit, i);
    }
    d.age_low_at_least_limit = low_at_least;
    d.age_high_above_limit = high_above;
    d.age_high_equal_limit = high_equal;
    d.age_limit_set = ctrl.az_timeout != Age(0);
    d.age_limit_set_prev = q.age_limit_set;
    const B<1> reached =
        q.age_high_above_limit | (q.age_high_equal_limit & q.age_low_at_least_limit);
    d.az_stale = name("az_too_old", reached & q.age_limit_set_prev);
  }
};

}  // namespace topo::hls

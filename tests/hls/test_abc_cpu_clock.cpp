// The module preloaded into yosys-abc (tb/src/abc_cpu_clock.cpp): its reading of the thread's
// CPU clock lags the real one by less than its refresh, it passes every other clock through,
// topo::tb::abc_command preloads it, and ABC's proof of a mutant's miter (the mutation run's
// ABC script) ends the same with it as without it.
#include <dlfcn.h>
#include <sys/syscall.h>
#include <time.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

#include "aiger.hpp"
#include "core200.hpp"
#include "mutants.hpp"
#include "run_tool.hpp"
#include "topo_tb/abc_pdr.hpp"

namespace {

namespace fs = std::filesystem;
using topo::hls::CoreMutant;
using topo::hls::MutantKind;
using topo_hls_test::core200;

using ClockGettime = int (*)(clockid_t, timespec*);

// The module's clock_gettime, from the module loaded into this test.
ClockGettime module_clock_gettime() {
  void* module = dlopen(TOPO_ABC_CPU_CLOCK, RTLD_NOW | RTLD_LOCAL);
  if (module == nullptr) return nullptr;
  return reinterpret_cast<ClockGettime>(dlsym(module, "clock_gettime"));
}

std::int64_t nanoseconds(const timespec& t) {
  return static_cast<std::int64_t>(t.tv_sec) * 1'000'000'000 + t.tv_nsec;
}

// The kernel's reading of `id`, by the system call itself.
std::int64_t kernel_reading(clockid_t id) {
  timespec t{};
  EXPECT_EQ(syscall(SYS_clock_gettime, id, &t), 0);
  return nanoseconds(t);
}

std::int64_t module_reading(ClockGettime module, clockid_t id) {
  timespec t{};
  EXPECT_EQ(module(id, &t), 0);
  return nanoseconds(t);
}

// Spends `ns` of this thread's CPU time.
void burn_cpu(std::int64_t ns) {
  const std::int64_t until = kernel_reading(CLOCK_THREAD_CPUTIME_ID) + ns;
  volatile std::uint64_t sink = 0;
  while (kernel_reading(CLOCK_THREAD_CPUTIME_ID) < until)
    for (int i = 0; i < 1000; ++i) sink = sink + static_cast<std::uint64_t>(i);
}

// The module's refresh (abc_cpu_clock.cpp refresh_ns): a reading lags by less.
constexpr std::int64_t refresh_ns = 1'000'000;

TEST(AbcCpuClock, ThreadClockLagsTheKernelsByLessThanTheRefresh) {
  const ClockGettime module = module_clock_gettime();
  ASSERT_NE(module, nullptr) << dlerror();
  std::int64_t previous = 0;
  for (int round = 0; round < 20; ++round) {
    // Within a refresh, readings are the last real one; after the CPU time spent, a new one.
    for (int i = 0; i < 1000; ++i) {
      const std::int64_t before = kernel_reading(CLOCK_THREAD_CPUTIME_ID);
      const std::int64_t reading = module_reading(module, CLOCK_THREAD_CPUTIME_ID);
      const std::int64_t after = kernel_reading(CLOCK_THREAD_CPUTIME_ID);
      EXPECT_LE(reading, after);
      EXPECT_GT(reading, before - refresh_ns) << "round " << round << ", read " << i;
      EXPECT_GE(reading, previous) << "the reading went back";
      previous = reading;
    }
    burn_cpu(2 * refresh_ns);
    EXPECT_GE(module_reading(module, CLOCK_THREAD_CPUTIME_ID), previous + refresh_ns)
        << "the reading did not follow 2 ms of CPU time";
  }
}

TEST(AbcCpuClock, OtherClocksAreTheKernels) {
  const ClockGettime module = module_clock_gettime();
  ASSERT_NE(module, nullptr) << dlerror();
  for (const clockid_t id : {CLOCK_MONOTONIC, CLOCK_REALTIME, CLOCK_PROCESS_CPUTIME_ID}) {
    const std::int64_t before = kernel_reading(id);
    const std::int64_t reading = module_reading(module, id);
    const std::int64_t after = kernel_reading(id);
    EXPECT_LE(before, reading) << "clock " << id;
    EXPECT_LE(reading, after) << "clock " << id;
  }
  timespec t{};
  EXPECT_NE(module(static_cast<clockid_t>(12345), &t), 0) << "an unknown clock is an error";
}

TEST(AbcCpuClock, AbcCommandPreloadsTheModule) {
  // abc_command with /bin/cat in ABC's place: the process it starts has the module mapped.
  const topo_test::ToolRun r =
      topo_test::run_tool(topo::tb::abc_command("/bin/cat", TOPO_ABC_CPU_CLOCK) + " /proc/self/maps");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find(fs::path(TOPO_ABC_CPU_CLOCK).filename().string()), std::string::npos) << r.out;
}

// ABC's output without its timings (every "Time = ... sec" and "... sec" figure).
std::string without_times(const std::string& log) {
  static const std::regex times(R"([0-9]+\.[0-9]+ *sec)");
  return std::regex_replace(log, times, "");
}

// ABC's output for the mutation run's script on `aiger`: with the module, by the mutation run's
// own command line (abc_pdr_command); without it, by the same without the preload.
std::string run_abc(const fs::path& aiger, bool preload) {
  const fs::path log = aiger.parent_path() / (preload ? "preloaded.log" : "plain.log");
  const std::string command =
      preload ? topo::tb::abc_pdr_command(TOPO_YOSYS_ABC_BIN, TOPO_ABC_CPU_CLOCK, aiger.string(), 60,
                                          log.string())
              : "'" + std::string(TOPO_YOSYS_ABC_BIN) + "' -c '" +
                    topo::tb::abc_pdr_script(aiger.string(), 60) + "' > '" + log.string() + "' 2>&1";
  const topo_test::ToolRun r = topo_test::run_tool(command);
  EXPECT_EQ(r.status, 0) << r.err;
  return topo_test::slurp(log);
}

// The miter of the reset_value mutant of `bit` of `reg` (the AIG of the mutation run's proof).
std::string reset_value_miter(const std::string& reg, int bit) {
  for (const CoreMutant& m : topo::hls::list_core_mutants(core200()))
    if (m.kind == MutantKind::reset_value && m.signal == reg && m.bit == bit)
      return topo::hls::write_aiger(topo::hls::miter_netlist(core200(), m), {"differ_after_reset"});
  ADD_FAILURE() << "no reset_value mutant of bit " << bit << " of " << reg;
  return {};
}

// ABC's output on that miter, without and with the module.
struct BothRuns {
  std::string plain, preloaded;
};
BothRuns run_both(const std::string& reg, int bit) {
  const fs::path dir = topo_test::make_temp_dir("topo-abc-cpu-clock");
  const fs::path aiger = dir / "miter.aig";
  std::ofstream(aiger, std::ios::binary) << reset_value_miter(reg, bit);
  BothRuns both{run_abc(aiger, false), run_abc(aiger, true)};
  fs::remove_all(dir);
  return both;
}

// The same steps in both: every frame, clause count and invariant PDR prints, in the same order.
TEST(AbcCpuClock, AbcProvesTheSameWithTheModule) {
  // Bit 1 of the delay line's input word: harmless (the mutation run proves it so).
  const BothRuns both = run_both("m1_memory_word_q", 1);
  EXPECT_NE(both.plain.find("Property proved."), std::string::npos) << both.plain;
  EXPECT_EQ(without_times(both.preloaded), without_times(both.plain));
}

TEST(AbcCpuClock, AbcFindsTheSameCounterexampleWithTheModule) {
  // Bit 0: it matters (the checks kill it as well).
  const BothRuns both = run_both("m1_memory_word_q", 0);
  EXPECT_NE(both.plain.find("was asserted in frame"), std::string::npos) << both.plain;
  EXPECT_EQ(without_times(both.preloaded), without_times(both.plain));
}

}  // namespace

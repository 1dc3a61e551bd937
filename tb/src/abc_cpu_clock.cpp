// A module preloaded into yosys-abc (LD_PRELOAD; topo::tb::abc_command in abc_pdr.hpp) that makes
// its reads of the thread's CPU clock cheap.
//
// Why: ABC times its steps with Abc_Clock(), clock_gettime(CLOCK_THREAD_CPUTIME_ID), around
// every SAT call of scorr and PDR: 2.2 million reads in a 6 s proof of a core mutant's miter.
// Linux has no vDSO path for the CPU-time clocks, so each read is a system call; they were
// 1.7 s of system time in that proof, and the entries and exits slowed the rest as well (a
// proof of 7.8 s takes 4.0 with this module; docs/measurements.md).
//
// What: a read of CLOCK_THREAD_CPUTIME_ID returns the thread's last real reading, and reads the
// clock again (a system call) once the monotonic clock, which the vDSO reads without one, has
// advanced by refresh_ns since then. A thread's CPU time grows no faster than the monotonic
// clock, so a reading lags the true CPU time by less than refresh_ns: ABC's -T limit ends at
// most that much later, and its verdicts do not change (tests/hls/test_abc_cpu_clock.cpp). The
// first read of every thread is real. Every other clock goes to libc's clock_gettime.
//
// Built without the sanitizers' and the coverage build's instrumentation (tb/CMakeLists.txt):
// it runs inside a program that has neither runtime.
#include <dlfcn.h>
#include <sys/syscall.h>
#include <time.h>
#include <unistd.h>

#include <cstdint>

namespace {

// How stale a reading may be, in monotonic nanoseconds (a thousand real reads per second).
constexpr std::int64_t refresh_ns = 1'000'000;

using ClockGettime = int (*)(clockid_t, timespec*);

// libc's clock_gettime, found once when the module is loaded (before main, single-threaded).
ClockGettime libc_clock_gettime = nullptr;

__attribute__((constructor)) void find_libc_clock_gettime() {
  libc_clock_gettime = reinterpret_cast<ClockGettime>(dlsym(RTLD_NEXT, "clock_gettime"));
}

std::int64_t nanoseconds(const timespec& t) {
  return static_cast<std::int64_t>(t.tv_sec) * 1'000'000'000 + t.tv_nsec;
}

int real_clock_gettime(clockid_t id, timespec* t) {
  if (libc_clock_gettime != nullptr) return libc_clock_gettime(id, t);
  return static_cast<int>(syscall(SYS_clock_gettime, id, t));
}

// Each thread's last real reading of its CPU clock and the monotonic time it was taken at.
struct ThreadReading {
  bool taken = false;
  timespec cpu{};
  std::int64_t at_ns = 0;
};
thread_local ThreadReading last;

}  // namespace

extern "C" int clock_gettime(clockid_t id, timespec* t) {
  if (id != CLOCK_THREAD_CPUTIME_ID) return real_clock_gettime(id, t);
  timespec now{};
  if (real_clock_gettime(CLOCK_MONOTONIC, &now) != 0) return real_clock_gettime(id, t);
  if (!last.taken || nanoseconds(now) - last.at_ns >= refresh_ns) {
    const int rc = real_clock_gettime(id, &last.cpu);
    if (rc != 0) return rc;
    last.taken = true;
    last.at_ns = nanoseconds(now);
  }
  *t = last.cpu;
  return 0;
}

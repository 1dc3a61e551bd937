# tests/hls/: unit tests of the kernel generator (hls/gen): constant folding and node sharing,
# the netlist's checks, its interpreter (also on the real kernel's core), and the Verilog it
# writes, Verilated and run in lockstep with the same small test kernels run natively and
# interpreted. All labelled "hls".

find_package(verilator HINTS $ENV{VERILATOR_ROOT} /usr/share/verilator REQUIRED)
find_package(Threads REQUIRED)
find_program(MAKE_BIN make REQUIRED)

set(hls_test_generated "${CMAKE_CURRENT_BINARY_DIR}/generated")

# The random register machines, drawn from a fixed seed and the next (a different seed is
# another pair of kernels).
set(TOPO_HLS_TEST_SEED 20240611 CACHE STRING "seed of tests/hls' random test kernel")
add_executable(topo-hls-random-kernel gen_random_kernel.cpp)
topo_warnings(topo-hls-random-kernel)
add_custom_command(
  OUTPUT "${hls_test_generated}/random_kernel.hpp"
  COMMAND ${CMAKE_COMMAND} -E make_directory "${hls_test_generated}"
  COMMAND topo-hls-random-kernel ${TOPO_HLS_TEST_SEED} "${hls_test_generated}/random_kernel.hpp"
  DEPENDS topo-hls-random-kernel
  COMMENT "Drawing tests/hls' random test kernel"
  VERBATIM)
add_custom_target(hls_test_random_kernel DEPENDS "${hls_test_generated}/random_kernel.hpp")

# The test kernels, their recorder and the generator library.
add_library(hls_test_kernels INTERFACE)
target_include_directories(hls_test_kernels INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}
  "${hls_test_generated}")
target_link_libraries(hls_test_kernels INTERFACE topo_netlist)
add_dependencies(hls_test_kernels hls_test_random_kernel)

# Their Verilog, and the port glue of each Verilated model, written at build time.
add_executable(topo-hls-test-gen gen_test_kernels.cpp)
target_link_libraries(topo-hls-test-gen PRIVATE hls_test_kernels)
topo_warnings(topo-hls-test-gen)
set(hls_test_modules ops_kernel regs_kernel enable_kernel resets_kernel random_kernel
  random_kernel_2 ram_kernel)
set(hls_test_written "")
foreach(module ${hls_test_modules})
  list(APPEND hls_test_written "${hls_test_generated}/${module}.v"
    "${hls_test_generated}/V${module}_ports.hpp")
endforeach()
add_custom_command(
  OUTPUT ${hls_test_written}
  COMMAND topo-hls-test-gen "${hls_test_generated}"
  DEPENDS topo-hls-test-gen
  COMMENT "Recording tests/hls' test kernels into Verilog"
  VERBATIM)

# Verilator's verilate() runs Verilator at configure time, so it cannot take Verilog that is
# written at build time: each model is Verilated and compiled here instead, with the arguments
# tb/ uses, into a static library (the runtime, verilated.cpp, is compiled once below).
set(hls_test_verilator_args -O3 --x-assign fast --x-initial fast --timescale 1ps/1ps)
set(hls_test_models "")
foreach(module ${hls_test_modules})
  set(mdir "${CMAKE_CURRENT_BINARY_DIR}/V${module}")
  add_custom_command(
    OUTPUT "${mdir}/V${module}__ALL.a" "${mdir}/V${module}.h"
    COMMAND ${VERILATOR_BIN} --cc ${hls_test_verilator_args} --Mdir "${mdir}"
            --prefix V${module} --top-module ${module} "${hls_test_generated}/${module}.v"
    # One compile at a time, outside the build's job server (small models, and a shared machine).
    COMMAND ${CMAKE_COMMAND} -E env MAKEFLAGS= ${MAKE_BIN} -s -C "${mdir}" -f V${module}.mk
            V${module}__ALL.a
    DEPENDS "${hls_test_generated}/${module}.v"
    COMMENT "Verilating tests/hls' ${module}"
    VERBATIM)
  list(APPEND hls_test_models "${mdir}/V${module}__ALL.a")
  list(APPEND hls_test_model_dirs "${mdir}")
endforeach()
add_custom_target(hls_test_models DEPENDS ${hls_test_models} ${hls_test_written})

add_library(hls_test_verilated STATIC "${VERILATOR_ROOT}/include/verilated.cpp"
  "${VERILATOR_ROOT}/include/verilated_threads.cpp")
target_include_directories(hls_test_verilated SYSTEM PUBLIC "${VERILATOR_ROOT}/include"
  "${VERILATOR_ROOT}/include/vltstd")
target_compile_definitions(hls_test_verilated PUBLIC VM_COVERAGE=0 VM_SC=0 VM_TRACE=0
  VM_TRACE_FST=0 VM_TRACE_VCD=0)
target_link_libraries(hls_test_verilated PUBLIC Threads::Threads)

function(topo_hls_test name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE hls_test_kernels GTest::gtest_main ${ARGN})
  topo_warnings(${name})
  gtest_discover_tests(${name} PROPERTIES LABELS hls)
endfunction()

topo_hls_test(test_hls_folding)
topo_hls_test(test_hls_checks)
topo_hls_test(test_hls_interpret)

# The Verilated test kernels against the same kernels run natively.
topo_hls_test(test_hls_rtl ${hls_test_models} hls_test_verilated)
add_dependencies(test_hls_rtl hls_test_models)
target_include_directories(test_hls_rtl SYSTEM PRIVATE ${hls_test_model_dirs})

# The core's mutants (hls/gen/mutate.cpp) and topo-rtlgen --mutate.
topo_hls_test(test_hls_mutate topo_mutate topo_kernel)
target_compile_definitions(test_hls_mutate PRIVATE TOPO_RTLGEN_BIN="$<TARGET_FILE:topo-rtlgen>")
add_dependencies(test_hls_mutate topo-rtlgen)

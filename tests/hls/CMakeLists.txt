# tests/hls/: unit tests of the kernel generator (hls/gen): constant folding and node sharing,
# the netlist's checks, its interpreter (also on the real kernel's core), and the Verilog it
# writes, Verilated and run in lockstep with the same small test kernels run natively and
# interpreted. All labelled "hls".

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

# Each model Verilated at build time (its Verilog is written at build time).
add_custom_target(hls_test_written DEPENDS ${hls_test_written})
set(hls_test_models "")
foreach(module ${hls_test_modules})
  topo_verilate_library(hls_model_${module} PREFIX V${module} TOP ${module}
    SOURCES "${hls_test_generated}/${module}.v")
  list(APPEND hls_test_models hls_model_${module})
endforeach()

function(topo_hls_test name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE hls_test_kernels GTest::gtest_main ${ARGN})
  topo_warnings(${name})
  gtest_discover_tests(${name} PROPERTIES LABELS hls)
endfunction()

topo_hls_test(test_hls_folding)
topo_hls_test(test_hls_checks)
topo_hls_test(test_hls_interpret)
topo_hls_test(test_hls_constant_bits)

# The Verilated test kernels against the same kernels run natively.
topo_hls_test(test_hls_rtl ${hls_test_models} topo_verilated_runtime)
add_dependencies(test_hls_rtl hls_test_written)  # the models' port glue (V<module>_ports.hpp)

# The core's mutants (hls/gen/mutate.cpp) and topo-rtlgen --mutate.
topo_hls_test(test_hls_mutate topo_mutate topo_kernel topo_test_run_tool)
target_compile_definitions(test_hls_mutate PRIVATE TOPO_RTLGEN_BIN="$<TARGET_FILE:topo-rtlgen>")
add_dependencies(test_hls_mutate topo-rtlgen)
# The enumerated mutants (hls/gen/mutants.hpp) and topo-rtlgen --list-mutants / --mutate-id.
topo_hls_test(test_hls_mutants topo_mutate topo_kernel topo_test_run_tool)
topo_hls_test(test_hls_aiger topo_mutate topo_kernel)
target_compile_definitions(test_hls_mutants PRIVATE TOPO_RTLGEN_BIN="$<TARGET_FILE:topo-rtlgen>")
add_dependencies(test_hls_mutants topo-rtlgen)

# The module preloaded into yosys-abc by the mutation run (tb/src/abc_cpu_clock.cpp), and ABC's
# proof of a mutant's miter of this core with and without it (seconds).
find_program(YOSYS_ABC_BIN yosys-abc REQUIRED)
topo_hls_test(test_abc_cpu_clock topo_mutate topo_kernel topo_test_run_tool)
target_include_directories(test_abc_cpu_clock PRIVATE "${CMAKE_SOURCE_DIR}/tb/include")
target_compile_definitions(test_abc_cpu_clock PRIVATE TOPO_YOSYS_ABC_BIN="${YOSYS_ABC_BIN}"
  TOPO_ABC_CPU_CLOCK="$<TARGET_FILE:topo_abc_cpu_clock>")
add_dependencies(test_abc_cpu_clock topo_abc_cpu_clock)

# Tests that go through the generated RTL: the Verilated models in lockstep with the native
# kernel and the golden reference.

function(topo_cosim_test name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE topo_rtl_models GTest::gtest_main)
  topo_warnings(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

topo_cosim_test(test_rtl_tables)
topo_cosim_test(test_kernel_table_enable)
topo_cosim_test(test_rtl_timing)
topo_cosim_test(test_ddr_capture)
topo_cosim_test(test_delay_line)
topo_cosim_test(test_rtl_faults)
# 10^8 cycles through all three models, the longest co-simulation of the suite.
topo_cosim_test(test_soak)

# A deliberately corrupted copy of the RTL, to show that the comparison can fail: the mutant
# rom_bit of the 200 MHz core, written by topo-rtlgen --mutate at build time (hls/gen/mutate.cpp:
# one ROM bit cleared), so Verilated at build time too (the Verilator runtime comes with
# topo_rtl_models).
set(corrupt_dir "${CMAKE_CURRENT_BINARY_DIR}/mutant_rom_bit")
set(corrupt_v "${corrupt_dir}/topo_veto_core_200mhz.v")
add_custom_command(
  OUTPUT "${corrupt_v}"
  COMMAND ${CMAKE_COMMAND} -E make_directory "${corrupt_dir}"
  COMMAND topo-rtlgen --out-dir "${corrupt_dir}" --mutate rom_bit --clock 200
  DEPENDS topo-rtlgen ${TOPO_RTL_INPUTS}
  COMMENT "Writing a broken copy of the 200 MHz core (mutant rom_bit) for test_rtl_corrupted"
  VERBATIM)
topo_verilate_library(corrupt_rom_model PREFIX Vcorrupt_rom TOP topo_veto_core_200mhz
  SOURCES "${corrupt_v}")
add_executable(test_rtl_corrupted test_rtl_corrupted.cpp)
target_link_libraries(test_rtl_corrupted PRIVATE corrupt_rom_model topo_rtl_models
  GTest::gtest_main)
topo_warnings(test_rtl_corrupted)
gtest_discover_tests(test_rtl_corrupted DISCOVERY_TIMEOUT 60)

# The Az age's high bits and saturation, loaded through Verilator's root (milliseconds): the
# cores of every clock (topo_rtl_models, listed in a generated header), and two broken copies
# of the 200 MHz core it must fail on, written and Verilated at build time as rom_bit above:
# age_high_stuck (the high byte of the age compare never above the limit's) and
# age_no_saturate (the age wraps to 0 after 65,535 ms).
set(TOPO_AGE_BACKDOOR_INCLUDES "")
set(TOPO_AGE_BACKDOOR_CORES "")
foreach(mhz ${TOPO_SUPPORTED_CLOCKS_MHZ})
  set(v Vtopo_veto_core_${mhz}mhz)
  string(APPEND TOPO_AGE_BACKDOOR_INCLUDES "#include \"${v}.h\"\n#include \"${v}___024root.h\"\n")
  string(APPEND TOPO_AGE_BACKDOOR_CORES " X(${mhz}, ${v}, topo_veto_core_${mhz}mhz)")
endforeach()
set(age_backdoor_generated "${CMAKE_CURRENT_BINARY_DIR}/age_backdoor_generated")
configure_file(az_age_backdoor_models.hpp.in "${age_backdoor_generated}/az_age_backdoor_models.hpp"
  @ONLY)
add_executable(test_az_age_backdoor test_az_age_backdoor.cpp)
target_include_directories(test_az_age_backdoor PRIVATE "${age_backdoor_generated}")
target_link_libraries(test_az_age_backdoor PRIVATE topo_rtl_models GTest::gtest_main)
foreach(mutant age_high_stuck age_no_saturate)
  set(mutant_dir "${CMAKE_CURRENT_BINARY_DIR}/mutant_${mutant}")
  add_custom_command(
    OUTPUT "${mutant_dir}/topo_veto_core_200mhz.v"
    COMMAND ${CMAKE_COMMAND} -E make_directory "${mutant_dir}"
    COMMAND topo-rtlgen --out-dir "${mutant_dir}" --mutate ${mutant} --clock 200
    DEPENDS topo-rtlgen ${TOPO_RTL_INPUTS}
    COMMENT "Writing a broken copy of the 200 MHz core (mutant ${mutant}) for test_az_age_backdoor"
    VERBATIM)
  topo_verilate_library(${mutant}_model PREFIX V${mutant} TOP topo_veto_core_200mhz
    SOURCES "${mutant_dir}/topo_veto_core_200mhz.v")
  target_link_libraries(test_az_age_backdoor PRIVATE ${mutant}_model)
endforeach()
topo_warnings(test_az_age_backdoor)
gtest_discover_tests(test_az_age_backdoor DISCOVERY_TIMEOUT 60)

topo_cosim_test(test_topo_cosim_cli)
target_compile_definitions(test_topo_cosim_cli PRIVATE TOPO_COSIM_BIN="$<TARGET_FILE:topo-cosim>")
target_link_libraries(test_topo_cosim_cli PRIVATE topo_test_run_tool)
add_dependencies(test_topo_cosim_cli topo-cosim)

# The mutation run's seeded draw: stable when one entry of the list changes (milliseconds).
topo_cosim_test(test_mutant_draw)
# topo-mutants: its command line, and single mutants the checks must kill.
topo_cosim_test(test_topo_mutants_cli)
target_compile_definitions(test_topo_mutants_cli PRIVATE TOPO_MUTANTS_BIN="$<TARGET_FILE:topo-mutants>"
  TOPO_RTLGEN_BIN="$<TARGET_FILE:topo-rtlgen>")
target_link_libraries(test_topo_mutants_cli PRIVATE topo_test_run_tool)
add_dependencies(test_topo_mutants_cli topo-mutants topo-rtlgen)

# The mutation run's sample in the default suite: a fixed, seeded sample over the core's logic,
# its ROM bits and the board. Every mutant must be killed, or be a reviewed known survivor
# (mutants_known_survivors.txt, with why), or be proven equivalent: a new survivor, or a
# listed one that is now killed, fails. The unlisted survivors go to the proof: the core's to
# ABC's PDR on the miter (seconds each, from the iCE40's power-up: the candidate induction,
# which also covers any power-up value, took four times as long on this sample's survivors and
# has a test of its own in test_topo_mutants_cli), the board's to the local one only (the
# mutated cell alone, seconds); the whole board's takes minutes and gigabytes per mutant, so the
# sample leaves it to the full run (target mutation-run).
add_test(NAME mutants_sample
  COMMAND topo-mutants --sample 150 --seed 1 --jobs 2 --quiet --equivalence-module all
          --board-proof local --proof-engine pdr
          --known-survivors "${CMAKE_CURRENT_SOURCE_DIR}/mutants_known_survivors.txt"
          --json "${CMAKE_CURRENT_BINARY_DIR}/mutants_sample.json")
# RESOURCE_LOCK: the board's proofs write into the board mutants' folder (tests/board/mutants).
set_tests_properties(mutants_sample PROPERTIES LABELS mutants COST 300 TIMEOUT 900
  RESOURCE_LOCK board_mutants_equiv)

# The full mutation run, a build target (not a test): its figures go into docs/measurements.md.
# ABC's PDR for the core's survivors (seconds each; the claim from the iCE40's power-up); the
# board's survivors get the local proof, and the whole board's (minutes and about 1.7 GB each)
# only when the local one cannot show them: the figures of docs/measurements.md come from this
# command.
add_custom_target(mutation-run
  COMMAND topo-mutants --proof-engine pdr --json "${CMAKE_BINARY_DIR}/mutation_run.json"
  DEPENDS topo-mutants
  COMMENT "Running every mutant of the core and the board against the checks"
  USES_TERMINAL)

# topo-bench-cosim --instructions: callgrind counts the instructions of each co-simulation loop
# per cycle, a figure that does not depend on the machine's load or clock. Neither test exists
# in the sanitizer build: valgrind cannot run an ASan binary, and instrumented code would not be
# what the figures describe. Nor in the coverage build: its gcov-instrumented -Og lockstep is
# not what the budgets are for.
if(NOT TOPO_SANITIZE AND NOT TOPO_COVERAGE)
  topo_cosim_test(test_bench_cosim_cli)
  target_compile_definitions(test_bench_cosim_cli PRIVATE
    TOPO_BENCH_COSIM_BIN="$<TARGET_FILE:topo-bench-cosim>")
  target_link_libraries(test_bench_cosim_cli PRIVATE topo_test_run_tool)
  add_dependencies(test_bench_cosim_cli topo-bench-cosim)
  # The co-simulation must not get slower: a change that makes the Verilated RTL or the full
  # lockstep at 200 MHz cost more instructions per cycle than these budgets fails CI. They
  # leave about 6% above the figures in docs/measurements.md for compiler and library
  # differences; raise them only with a new measurement there and the reason in the commit.
  set(TOPO_COSIM_MAX_RTL_INSTRUCTIONS 2100)
  set(TOPO_COSIM_MAX_LOCKSTEP_INSTRUCTIONS 4900)
  add_test(NAME cosim_instructions_within_budget
    COMMAND topo-bench-cosim --instructions --clock-mhz 200
            --max-rtl ${TOPO_COSIM_MAX_RTL_INSTRUCTIONS}
            --max-lockstep ${TOPO_COSIM_MAX_LOCKSTEP_INSTRUCTIONS}
            --work-dir "${CMAKE_CURRENT_BINARY_DIR}/instructions-work"
            --json "${CMAKE_CURRENT_BINARY_DIR}/instructions.json")
endif()

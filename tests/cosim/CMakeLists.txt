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
# 10^8 cycles through all three models: about 20 s on a quiet core.
topo_cosim_test(test_soak)

# A deliberately corrupted copy of the RTL, to show that the comparison can fail.
set(corrupt_v "${CMAKE_CURRENT_BINARY_DIR}/corrupt_rom/topo_veto_core_200mhz.v")
execute_process(COMMAND ${CMAKE_COMMAND} -DIN=${CMAKE_SOURCE_DIR}/rtl/topo_veto_core_200mhz.v
  -DOUT=${corrupt_v} -P ${CMAKE_CURRENT_SOURCE_DIR}/corrupt_rom_bit.cmake
  COMMAND_ERROR_IS_FATAL ANY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
  "${CMAKE_SOURCE_DIR}/rtl/topo_veto_core_200mhz.v" corrupt_rom_bit.cmake)
add_executable(test_rtl_corrupted test_rtl_corrupted.cpp)
verilate(test_rtl_corrupted SOURCES "${corrupt_v}" TOP_MODULE topo_veto_core_200mhz
  PREFIX Vcorrupt_rom VERILATOR_ARGS -O3 --x-assign fast --x-initial fast --timescale 1ps/1ps)
target_include_directories(test_rtl_corrupted SYSTEM PRIVATE "${VERILATOR_ROOT}/include")
target_link_libraries(test_rtl_corrupted PRIVATE topo_rtl_models GTest::gtest_main)
# Warnings for the test's own source only: the Verilated sources of the target are not ours.
set_source_files_properties(test_rtl_corrupted.cpp PROPERTIES
  COMPILE_OPTIONS "-Wall;-Wextra;-Wshadow;-Werror")
gtest_discover_tests(test_rtl_corrupted DISCOVERY_TIMEOUT 60)

topo_cosim_test(test_topo_cosim_cli)
target_compile_definitions(test_topo_cosim_cli PRIVATE TOPO_COSIM_BIN="$<TARGET_FILE:topo-cosim>")
add_dependencies(test_topo_cosim_cli topo-cosim)

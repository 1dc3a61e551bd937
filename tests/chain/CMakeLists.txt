# Tests of the trigger-chain Monte Carlo (the paper's Table 1 and rejection figures), the fast
# decision path against topo::decide(), topo-filter's parsing and decisions, and one lockstep
# run of the firmware models on a trigger-chain stimulus.

function(topo_chain_test name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE topo_chain GTest::gtest_main ${ARGN})
  topo_warnings(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

topo_chain_test(test_chain)
topo_chain_test(test_fast_decision)

# Through the firmware: the Verilated RTL in lockstep (needs the tb/ models).
topo_chain_test(test_chain_firmware topo_rtl_models)

topo_chain_test(test_event_file)

# The simulation's L3 rule against the prescaler model's (tb/), pair for pair.
topo_chain_test(test_l3_rule topo_tb)

# The tools run as a user would.
topo_chain_test(test_tools_cli topo_test_run_tool)
target_compile_definitions(test_tools_cli PRIVATE TOPO_FILTER_BIN="$<TARGET_FILE:topo-filter>"
  TOPO_SIM_BIN="$<TARGET_FILE:topo-sim>")
add_dependencies(test_tools_cli topo-filter topo-sim)

# The exponential draws of the simulation (the ziggurat) against the exponential distribution.
topo_chain_test(test_rng)

# Selection tables from gamma events (the paper's rule, hit maps, merging) and the shower toy.
topo_chain_test(test_derive)
topo_chain_test(test_showers)

# topo-derive and topo-showers run as a user would.
topo_chain_test(test_derive_cli topo_file_hash topo_test_run_tool)
target_compile_definitions(test_derive_cli PRIVATE TOPO_DERIVE_BIN="$<TARGET_FILE:topo-derive>"
  TOPO_SHOWERS_BIN="$<TARGET_FILE:topo-showers>" TOPO_TABLES_BIN="$<TARGET_FILE:topo-tables>"
  TOPO_FILTER_BIN="$<TARGET_FILE:topo-filter>")
add_dependencies(test_derive_cli topo-derive topo-showers topo-tables topo-filter)

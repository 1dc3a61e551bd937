# Tests of the golden cycle reference (hand-worked timelines of sim/TIMING.md) and of the
# testbench pieces around it (tb/, topo_tb): the sampler, the stimulus generators, the
# prescaler model and the lockstep driver.

function(topo_ref_test name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE topo_tb GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  topo_warnings(${name})
  gtest_discover_tests(${name})
endfunction()

topo_ref_test(test_cycle_reference)
topo_ref_test(test_sampler)
topo_ref_test(test_stimulus)
topo_ref_test(test_prescaler)
topo_ref_test(test_lockstep)

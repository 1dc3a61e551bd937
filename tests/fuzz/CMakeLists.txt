# tests/fuzz/: a libFuzzer target for every file parser of the project (the three table files,
# the whole table set, topo-filter's event files) and a GoogleTest that replays their seed
# corpus and every crasher kept in regressions/ through the same invariants. The replay test is
# part of the default suite; the fuzz targets need clang (-DTOPO_FUZZ=ON). See README.md.

option(TOPO_FUZZ "Build the libFuzzer targets (needs clang++)" OFF)

set(fuzz_targets geometry az_bins selection table_set event_file)

# The invariants over one set of parser libraries (plain for the replay, instrumented for the
# fuzzers).
function(topo_fuzz_checks name core chain)
  add_library(${name} STATIC table_invariants.cpp event_invariants.cpp)
  target_include_directories(${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name} PUBLIC ${core} ${chain})
  topo_warnings(${name})
endfunction()

topo_fuzz_checks(topo_fuzz_checks topo_core topo_chain)
add_executable(test_fuzz_replay test_fuzz_replay.cpp)
target_link_libraries(test_fuzz_replay PRIVATE topo_fuzz_checks GTest::gtest_main)
target_compile_definitions(test_fuzz_replay PRIVATE TOPO_FUZZ_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
topo_warnings(test_fuzz_replay)
gtest_discover_tests(test_fuzz_replay)

if(NOT TOPO_FUZZ)
  return()
endif()
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "TOPO_FUZZ needs clang++ (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
endif()

# Coverage feedback and the sanitizers must reach inside the parsers, so the fuzzers link their
# own instrumented copy of them rather than the project's libraries: topo_core's sources as its
# target lists them, and from topo_chain only the event-file parser (the rest is the Monte Carlo
# and would pull in the cycle reference).
set(fuzz_flags -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all
  -fno-omit-frame-pointer -g)
get_target_property(core_dir topo_core SOURCE_DIR)
get_target_property(core_sources topo_core SOURCES)
list(TRANSFORM core_sources PREPEND "${core_dir}/")
add_library(topo_fuzz_core STATIC ${core_sources})
target_include_directories(topo_fuzz_core PUBLIC "${core_dir}/include")
target_link_libraries(topo_fuzz_core PUBLIC topo_spec)
# topo_core's own definitions (the default table set's paths), taken from it.
get_target_property(core_definitions topo_core COMPILE_DEFINITIONS)
target_compile_definitions(topo_fuzz_core PRIVATE ${core_definitions})
target_compile_options(topo_fuzz_core PUBLIC ${fuzz_flags})
target_link_options(topo_fuzz_core PUBLIC -fsanitize=address,undefined)
topo_warnings(topo_fuzz_core)

get_target_property(chain_dir topo_chain SOURCE_DIR)
add_library(topo_fuzz_events STATIC "${chain_dir}/src/event_file.cpp")
target_include_directories(topo_fuzz_events PUBLIC "${chain_dir}/include")
target_link_libraries(topo_fuzz_events PUBLIC topo_fuzz_core)
topo_warnings(topo_fuzz_events)
topo_fuzz_checks(topo_fuzz_checks_instrumented topo_fuzz_core topo_fuzz_events)

# fuzz_<target>, and fuzz-targets to build them all.
foreach(target ${fuzz_targets})
  add_executable(fuzz_${target} fuzz_${target}.cpp)
  target_link_libraries(fuzz_${target} PRIVATE topo_fuzz_checks_instrumented)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  topo_warnings(fuzz_${target})
endforeach()
list(TRANSFORM fuzz_targets PREPEND fuzz_ OUTPUT_VARIABLE fuzz_executables)
add_custom_target(fuzz-targets DEPENDS ${fuzz_executables})

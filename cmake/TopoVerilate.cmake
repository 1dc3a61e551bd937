# Verilator for the project: found once, one set of arguments for every model, and
# topo_verilate_library(), the one recipe for a model Verilated at build time (from Verilog the
# build writes, or with include folders Verilator's verilate() cannot take at configure time).
# tb/ Verilates the committed cores with Verilator's verilate() and the same arguments.

find_package(verilator HINTS $ENV{VERILATOR_ROOT} /usr/share/verilator REQUIRED)
find_package(Threads REQUIRED)
find_program(VERILATOR_BIN verilator REQUIRED)
find_program(MAKE_BIN make REQUIRED)

set(TOPO_VERILATOR_ARGS -O3 --x-assign fast --x-initial fast --timescale 1ps/1ps)

# The Verilator runtime (no tracing) for models made by topo_verilate_library(... RUNTIME); a
# target that also links tb/'s topo_rtl_models has the runtime from there instead.
add_library(topo_verilated_runtime STATIC "${VERILATOR_ROOT}/include/verilated.cpp"
  "${VERILATOR_ROOT}/include/verilated_threads.cpp")
target_include_directories(topo_verilated_runtime SYSTEM PUBLIC "${VERILATOR_ROOT}/include"
  "${VERILATOR_ROOT}/include/vltstd")
target_compile_definitions(topo_verilated_runtime PUBLIC VM_COVERAGE=$<BOOL:${TOPO_COVERAGE}> VM_SC=0 VM_TRACE=0
  VM_TRACE_FST=0 VM_TRACE_VCD=0)
target_link_libraries(topo_verilated_runtime PUBLIC Threads::Threads)
if(TOPO_COVERAGE)
  # The coverage build's models (topo_verilate_library(... COVERAGE)) need Verilator's
  # coverage runtime, and their harnesses tb/'s collection of the counts (as topo_rtl_models
  # has them); neither is the project's C++ that is measured (cmake/TopoCoverage.cmake).
  target_sources(topo_verilated_runtime PRIVATE "${VERILATOR_ROOT}/include/verilated_cov.cpp"
    "${CMAKE_SOURCE_DIR}/tb/src/verilated_coverage.cpp")
  target_include_directories(topo_verilated_runtime PRIVATE "${CMAKE_SOURCE_DIR}/tb/include")
  target_compile_definitions(topo_verilated_runtime PUBLIC TOPO_COVERAGE=1
    PRIVATE TOPO_VERILATED_COVERAGE_DIR="${TOPO_COVERAGE_RAW_DIR}")
  set_target_properties(topo_verilated_runtime PROPERTIES COMPILE_OPTIONS
    "${TOPO_COVERAGE_NOT_PROJECT_OPTIONS}")
endif()

# topo_verilate_library(<target> PREFIX <model class> TOP <module> SOURCES <file.v>...
#                       [INCLUDE_DIRS <dir>...] [DEPENDS <file>...] [ARGS <arg>...]
#                       [MAKE_ARGS <var=value>...] [RUNTIME] [COVERAGE])
# Verilates the sources into <current binary dir>/<prefix>/ and compiles them with Verilator's
# makefile into <prefix>__ALL.a; <target> is an INTERFACE library that links it and gives its
# header <prefix>.h (with RUNTIME, also topo_verilated_runtime). DEPENDS: further files that
# remake the model (included files). ARGS: further Verilator arguments (e.g. -G parameters of
# the top). MAKE_ARGS: variables for Verilator's makefile (e.g. OPT_FAST=-O2: the model's
# optimisation in place of Verilator's -Os). COVERAGE: in the coverage build, with Verilator's
# line and toggle coverage (the models of the real core or board top; not mutants or test
# kernels).
function(topo_verilate_library target)
  cmake_parse_arguments(arg "RUNTIME;COVERAGE" "PREFIX;TOP" "SOURCES;INCLUDE_DIRS;DEPENDS;ARGS;MAKE_ARGS"
    ${ARGN})
  foreach(required PREFIX TOP SOURCES)
    if(NOT arg_${required})
      message(FATAL_ERROR "topo_verilate_library(${target}): ${required} is required")
    endif()
  endforeach()
  set(mdir "${CMAKE_CURRENT_BINARY_DIR}/${arg_PREFIX}")
  set(includes "")
  foreach(dir ${arg_INCLUDE_DIRS})
    list(APPEND includes "-I${dir}")
  endforeach()
  set(coverage "")
  if(arg_COVERAGE)
    set(coverage ${TOPO_VERILATOR_COVERAGE_ARGS})
  endif()
  add_custom_command(
    OUTPUT "${mdir}/${arg_PREFIX}__ALL.a" "${mdir}/${arg_PREFIX}.h"
    COMMAND ${VERILATOR_BIN} --cc ${TOPO_VERILATOR_ARGS} ${coverage} --Mdir "${mdir}" --prefix ${arg_PREFIX}
            --top-module ${arg_TOP} ${includes} ${arg_ARGS} ${arg_SOURCES}
    # One compile at a time, outside the build's job server (a shared machine).
    COMMAND ${CMAKE_COMMAND} -E env MAKEFLAGS= ${MAKE_BIN} -s -C "${mdir}" -f ${arg_PREFIX}.mk
            ${arg_PREFIX}__ALL.a ${arg_MAKE_ARGS}
    DEPENDS ${arg_SOURCES} ${arg_DEPENDS}
    COMMENT "Verilating ${arg_TOP} (${arg_PREFIX})"
    VERBATIM)
  add_custom_target(${target}_verilated DEPENDS "${mdir}/${arg_PREFIX}__ALL.a"
    "${mdir}/${arg_PREFIX}.h")
  add_library(${target} INTERFACE)
  add_dependencies(${target} ${target}_verilated)
  target_include_directories(${target} SYSTEM INTERFACE "${mdir}" "${VERILATOR_ROOT}/include"
    "${VERILATOR_ROOT}/include/vltstd")
  target_link_libraries(${target} INTERFACE "${mdir}/${arg_PREFIX}__ALL.a")
  if(arg_RUNTIME)
    target_link_libraries(${target} INTERFACE topo_verilated_runtime)
  endif()
endfunction()

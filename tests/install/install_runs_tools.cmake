# cmake -DBUILD=<build> -DWORK=<scratch> -DCXX=<c++> -DBINDIR=bin -DINCLUDEDIR=include
#       -DTABLESDIR=share/topo/tables -P install_runs_tools.cmake
#
# 1. cmake --install into an empty folder.
# 2. The installed topo-tables checks its default set and names the installed folder; a short
#    topo-cosim run passes; the installed register header compiles by itself.
# 3. With the installed az_bins.txt broken, topo-cosim fails naming that file: the tools read
#    the installed tables, not the source tree's.
include("${CMAKE_CURRENT_LIST_DIR}/../../cmake/TopoScript.cmake")
topo_script_require(BUILD WORK CXX BINDIR INCLUDEDIR TABLESDIR)
set(prefix "${WORK}/prefix")
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${prefix}")

function(run expect_ok)
  execute_process(COMMAND ${ARGN} WORKING_DIRECTORY "${WORK}" RESULT_VARIABLE status
                  OUTPUT_VARIABLE out ERROR_VARIABLE err)
  set(out "${out}" PARENT_SCOPE)
  set(err "${err}" PARENT_SCOPE)
  if(expect_ok AND NOT status EQUAL 0)
    message(FATAL_ERROR "failed (${status}): ${ARGN}\n${out}\n${err}")
  elseif(NOT expect_ok AND status EQUAL 0)
    message(FATAL_ERROR "succeeded, but must fail: ${ARGN}\n${out}\n${err}")
  endif()
endfunction()

run(TRUE ${CMAKE_COMMAND} --install "${BUILD}" --prefix "${prefix}")
set(tables "${prefix}/${TABLESDIR}")
set(header "${prefix}/${INCLUDEDIR}/topo/topo_veto_board_regs.hpp")
foreach(f "${prefix}/${BINDIR}/topo-tables" "${prefix}/${BINDIR}/topo-cosim" "${header}"
        "${tables}/geometry.txt" "${tables}/az_bins.txt" "${tables}/selection.txt")
  if(NOT EXISTS "${f}")
    message(FATAL_ERROR "not installed: ${f}")
  endif()
endforeach()

run(TRUE "${prefix}/${BINDIR}/topo-tables" check)
if(NOT out MATCHES "^OK: ([^:]*):")
  message(FATAL_ERROR "topo-tables check: unexpected output\n${out}")
endif()
file(REAL_PATH "${CMAKE_MATCH_1}" used)
file(REAL_PATH "${tables}" installed)
if(NOT used STREQUAL installed)
  message(FATAL_ERROR "topo-tables checked ${used}, not the installed ${installed}")
endif()

run(TRUE "${prefix}/${BINDIR}/topo-cosim" --events 200 --seed 3 -q)
run(TRUE "${CXX}" -std=c++17 -fsyntax-only -Wall -Wextra -Werror "-I${prefix}/${INCLUDEDIR}"
    -x c++ -include topo/topo_veto_board_regs.hpp /dev/null)

file(APPEND "${tables}/az_bins.txt" "this line is not a bin\n")
run(FALSE "${prefix}/${BINDIR}/topo-cosim" --events 200 --seed 3 -q)
if(NOT err MATCHES "az_bins.txt")
  message(FATAL_ERROR "topo-cosim with broken installed tables: no az_bins.txt in\n${err}")
endif()
string(FIND "${err}" "${prefix}" at)
if(at LESS 0)
  message(FATAL_ERROR "topo-cosim's error does not name the installed tables:\n${err}")
endif()
message(STATUS "installed tools run from ${prefix} on ${installed}")

# cmake -DSOURCE=<project> -DWORK=<scratch> -DCOMMITTED=<a|b|...> -DREGS=<regs description>
#       -P comment_edits_change_nothing.cmake
#
# COMMITTED: the committed generated files, relative to the source tree (each written by the
# build into rtl_generated/ or board_generated/ under its own name). REGS: the register
# description, BOARD_TOP the board top (whose port list the board's instance include is
# written from), relative too.
# 1. A copy of the source tree, with a comment added to the kernel, the configuration, the
#    generators' sources (topo-rtlgen, topo-romgen, topo-regmap), the board top and a line to
#    README.md.
# 2. A build of the copy (the generated files only): every one equals the committed file.
# 3. One table entry, one reset value and one port's description changed in the copy: the same
#    build now writes cores, register files and the board's instance include that differ from
#    the committed ones (the up-to-date tests would fail).
include("${CMAKE_CURRENT_LIST_DIR}/../../cmake/TopoScript.cmake")
topo_script_require(SOURCE WORK COMMITTED REGS BOARD_TOP)
string(REPLACE "|" ";" committed "${COMMITTED}")
set(copy "${WORK}/source")
set(build "${WORK}/build")


# The copy: everything but the version control and build folders.
# A fresh copy and a fresh build: nothing left from an earlier run (or layout) may answer.
file(REMOVE_RECURSE "${copy}" "${build}")
file(MAKE_DIRECTORY "${copy}")
file(GLOB entries LIST_DIRECTORIES true "${SOURCE}/*" "${SOURCE}/.ci")
foreach(entry ${entries})
  get_filename_component(name "${entry}" NAME)
  if(name STREQUAL ".git" OR EXISTS "${entry}/CMakeCache.txt")
    continue()
  endif()
  file(COPY "${entry}" DESTINATION "${copy}")
endforeach()

function(edit file from to)
  file(READ "${copy}/${file}" text)
  string(FIND "${text}" "${from}" at)
  if(at LESS 0)
    message(FATAL_ERROR "${file} has no '${from}'")
  endif()
  string(REPLACE "${from}" "${to}" text "${text}")
  file(WRITE "${copy}/${file}" "${text}")
endfunction()
function(append file text)
  if(NOT EXISTS "${copy}/${file}")
    message(FATAL_ERROR "${file}: not in the source tree")
  endif()
  file(APPEND "${copy}/${file}" "${text}")
endfunction()

# 1. Comment-only edits: every header of the kernel and its configuration, every source of the
# generators (all compiled afresh in the nested build, so editing them all costs nothing).
file(GLOB_RECURSE edited RELATIVE "${copy}" "${copy}/hls/include/*.hpp" "${copy}/hls/gen/*.hpp"
     "${copy}/hls/gen/*.cpp")
list(APPEND edited sim/include/topo/timing_contract.hpp)
list(FIND edited hls/include/topo_hls/kernel.hpp kernel_at)
if(kernel_at LESS 0)
  message(FATAL_ERROR "no hls/include/topo_hls/kernel.hpp among ${edited}")
endif()
foreach(file ${edited})
  append(${file} "\n// A comment-only edit (tests/provenance).\n")
endforeach()
append(README.md "\nA line of prose added by tests/provenance.\n")
append(${BOARD_TOP} "\n// A comment-only edit (tests/provenance).\n")

# 2. The generated files equal the committed ones.
# Debug without debug information (-O0 alone): the generators compile about a fifth faster.
topo_script_run(${CMAKE_COMMAND} -S "${copy}" -B "${build}" -DCMAKE_BUILD_TYPE=Debug
    -DCMAKE_CXX_FLAGS_DEBUG=-O0)
topo_script_run(${CMAKE_COMMAND} --build "${build}" --target topo_rtl_generated topo_regs_generated)
function(compare expect_same)
  foreach(file ${committed})
    get_filename_component(name "${file}" NAME)
    set(written "${build}/rtl_generated/${name}")
    if(NOT EXISTS "${written}")
      set(written "${build}/board_generated/${name}")
    endif()
    execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files "${written}" "${SOURCE}/${file}"
                    RESULT_VARIABLE differs)
    if(expect_same AND differs)
      message(FATAL_ERROR "${file} changed after a comment-only edit (see ${written})")
    elseif(NOT expect_same AND NOT differs)
      message(FATAL_ERROR "${file} is unchanged after a change of the tables and of a reset value")
    endif()
  endforeach()
endfunction()
compare(TRUE)

# 3. A table entry (bin 19-49, MAGIC-I 0 no longer pairs with MAGIC-II 2) and a reset value.
edit(tables/selection.txt "\n19-49     0 : 0, 1, 2\n" "\n19-49     0 : 0, 1\n")
edit(${REGS} "m1_delay reset 0 " "m1_delay reset 1 ")
# ... and a port's description in the board top's port list (its instance include follows).
edit(${BOARD_TOP} "// board clock (from a PLL" "// the board clock (from a PLL")
topo_script_run(${CMAKE_COMMAND} --build "${build}" --target topo_rtl_generated topo_regs_generated)
compare(FALSE)
message(STATUS "comment edits changed no generated file; a table and a reset value did")

# Provenance without churn: a comment-only edit of the kernel, of a generator or of the README
# changes no generated file that is committed, and a change of a table or of a register's reset
# value still makes them differ until regen-rtl. A nested build of a copy of the source tree
# (the generators only, Debug); the committed files are those of tables/, so not in a build of
# another set.
if(TOPO_OTHER_TABLES)
  return()
endif()
# The committed generated files, relative to the source tree, as regen-rtl writes them.
set(committed "")
foreach(mhz ${TOPO_RTL_CLOCKS})
  list(APPEND committed "rtl/topo_veto_core_${mhz}mhz.v" "rtl/topo_veto_core_${mhz}mhz_inst.vh")
endforeach()
file(RELATIVE_PATH regs_header "${CMAKE_SOURCE_DIR}" "${TOPO_REGS_HEADER}")
get_filename_component(regs_dir "${regs_header}" DIRECTORY)
file(RELATIVE_PATH regs_description "${CMAKE_SOURCE_DIR}" "${TOPO_REGS_DESCRIPTION}")
file(RELATIVE_PATH board_top "${CMAKE_SOURCE_DIR}" "${TOPO_BOARD_TOP}")
list(APPEND committed "${regs_header}" "${regs_dir}/topo_veto_board_regs.vh"
  "${regs_dir}/topo_veto_board_inst.vh")
string(REPLACE ";" "|" committed "${committed}")
add_test(NAME provenance_comment_edits_change_nothing
  COMMAND ${CMAKE_COMMAND} -DSOURCE=${CMAKE_SOURCE_DIR} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/work
    "-DCOMMITTED=${committed}" -DREGS=${regs_description} -DBOARD_TOP=${board_top}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/comment_edits_change_nothing.cmake)
# COST (its run time in seconds): started early by ctest -j (a nested build of the generators).
set_tests_properties(provenance_comment_edits_change_nothing PROPERTIES TIMEOUT 900
  LABELS provenance COST 60)

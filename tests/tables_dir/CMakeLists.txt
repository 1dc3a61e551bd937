# -DTOPO_TABLES_DIR: the firmware follows the chosen table set. The test builds the project's
# ROM and core from an altered copy of tables/ in a build of its own, proves with Yosys that
# the core's decision equals that set's reference, and that the committed core (made from
# tables/) does not; the committed rtl/ must be left as it was.

find_program(YOSYS_BIN yosys REQUIRED)
find_program(YOSYS_ABC_BIN yosys-abc REQUIRED)
add_test(NAME tables_dir_firmware_follows_the_set
  COMMAND ${CMAKE_COMMAND} -DSOURCE=${CMAKE_SOURCE_DIR} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/work
    -DYOSYS=${YOSYS_BIN} -DYOSYS_ABC=${YOSYS_ABC_BIN}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/firmware_follows_the_set.cmake)
# COST (its run time in seconds): started early by ctest -j on a machine without cost data.
set_tests_properties(tables_dir_firmware_follows_the_set PROPERTIES TIMEOUT 600
  LABELS tables_dir COST 77)

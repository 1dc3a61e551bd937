# `cmake --install` into an empty folder gives working tools: they find the installed table set
# (not the source tree's), and the installed register header compiles alone.
add_test(NAME install_runs_tools
  COMMAND ${CMAKE_COMMAND} -DBUILD=${CMAKE_BINARY_DIR} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/work
    -DCXX=${CMAKE_CXX_COMPILER} -DBINDIR=${CMAKE_INSTALL_BINDIR}
    -DINCLUDEDIR=${CMAKE_INSTALL_INCLUDEDIR} -DTABLESDIR=${TOPO_INSTALL_TABLES_DIR}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/install_runs_tools.cmake)
set_tests_properties(install_runs_tools PROPERTIES LABELS install TIMEOUT 300)

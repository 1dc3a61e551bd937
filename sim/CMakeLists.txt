# The golden reference: table loading/validation and the event decision (topo_core), and the
# topo-tables command-line tool built on it.

add_library(topo_core STATIC
  src/tables.cpp
  src/decision.cpp)
target_include_directories(topo_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_definitions(topo_core PRIVATE TOPO_TABLES_DIR="${TOPO_TABLES_DIR}")
topo_warnings(topo_core)

add_executable(topo-tables
  tools/topo_tables.cpp
  src/camera_view.cpp)
target_include_directories(topo-tables PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(topo-tables PRIVATE topo_core Boost::program_options nlohmann_json::nlohmann_json)
topo_warnings(topo-tables)

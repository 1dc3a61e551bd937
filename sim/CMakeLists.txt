# The golden reference: table loading/validation and the event decision (topo_core), and the
# topo-tables command-line tool built on it.

add_library(topo_core STATIC
  src/tables.cpp
  src/decision.cpp)
target_include_directories(topo_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_definitions(topo_core PRIVATE TOPO_TABLES_DIR="${TOPO_TABLES_DIR}")
topo_warnings(topo_core)

# Camera pictures (text and SVG) of the tools.
add_library(topo_camera_view STATIC src/camera_view.cpp)
target_include_directories(topo_camera_view PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(topo_camera_view PUBLIC topo_core)
topo_warnings(topo_camera_view)

add_executable(topo-tables tools/topo_tables.cpp)
target_link_libraries(topo-tables PRIVATE topo_core topo_camera_view Boost::program_options
  nlohmann_json::nlohmann_json)
topo_warnings(topo-tables)

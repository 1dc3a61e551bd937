# The trigger-chain Monte Carlo (topo_chain), the topo-sim tool built on it, and topo-filter,
# the offline decision of recorded macrocell patterns. See README.md in this folder.

add_library(topo_chain STATIC
  src/fast_decision.cpp
  src/chain.cpp
  src/results.cpp
  src/plots.cpp
  src/event_file.cpp
  src/derive.cpp
  src/showers.cpp
)
target_include_directories(topo_chain PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(topo_chain PUBLIC topo_core topo_spec nlohmann_json::nlohmann_json)
topo_warnings(topo_chain)

add_executable(topo-sim tools/topo_sim.cpp)
target_link_libraries(topo-sim PRIVATE topo_chain Boost::program_options)
topo_warnings(topo-sim)
topo_tool(topo-sim)

add_executable(topo-filter tools/topo_filter.cpp)
target_link_libraries(topo-filter PRIVATE topo_chain Boost::program_options)
topo_warnings(topo-filter)
topo_tool(topo-filter)

# Selection tables from gamma events (topo-derive) and the geometric toy of gamma showers that
# feeds it (topo-showers).
add_executable(topo-derive tools/topo_derive.cpp)
target_link_libraries(topo-derive PRIVATE topo_chain topo_camera_view topo_file_hash
  Boost::program_options)
topo_warnings(topo-derive)
topo_tool(topo-derive)

add_executable(topo-showers tools/topo_showers.cpp)
target_link_libraries(topo-showers PRIVATE topo_chain Boost::program_options)
topo_warnings(topo-showers)
topo_tool(topo-showers)

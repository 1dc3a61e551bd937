# The golden cycle reference of the board (sim/TIMING.md) and the testbench pieces built around
# it: continuous-time stimulus and its generators, the sampler, the prescaler model and the
# lockstep driver that compares other models of the board with the reference.
add_library(topo_ref STATIC
  src/board_io.cpp
  src/cycle_reference.cpp
  src/stimulus.cpp
  src/sampler.cpp
  src/prescaler.cpp
  src/lockstep.cpp
)
target_include_directories(topo_ref PUBLIC
  ${CMAKE_CURRENT_SOURCE_DIR}/include
  ${CMAKE_CURRENT_SOURCE_DIR}/../../hls/include  # topo_hls/config.hpp: the timing contract
)
target_link_libraries(topo_ref PUBLIC topo_core nlohmann_json::nlohmann_json)
topo_warnings(topo_ref)

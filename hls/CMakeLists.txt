# hls/: the synthesizable kernel, its ROM data (generated from tables/ at build time) and the
# generator that records the kernel into Verilog.

set(TOPO_GENERATED_DIR "${CMAKE_BINARY_DIR}/generated")
set(TOPO_TABLE_FILES
  "${TOPO_TABLES_DIR}/geometry.txt"
  "${TOPO_TABLES_DIR}/az_bins.txt"
  "${TOPO_TABLES_DIR}/selection.txt")

# ROM contents and Az thresholds, from the tables.
add_executable(topo-romgen gen/romgen.cpp)
target_link_libraries(topo-romgen PRIVATE topo_core topo_file_hash Boost::program_options)
topo_warnings(topo-romgen)
topo_tool(topo-romgen)

set(TOPO_ROM_DATA "${TOPO_GENERATED_DIR}/topo_hls/rom_data.hpp")
add_custom_command(
  OUTPUT "${TOPO_ROM_DATA}"
  COMMAND ${CMAKE_COMMAND} -E make_directory "${TOPO_GENERATED_DIR}/topo_hls"
  COMMAND topo-romgen --tables "${TOPO_TABLES_DIR}" --out "${TOPO_ROM_DATA}"
          --source-root "${CMAKE_SOURCE_DIR}"
  DEPENDS topo-romgen ${TOPO_TABLE_FILES}
  COMMENT "Generating the kernel ROM data from tables/"
  VERBATIM)
add_custom_target(topo_rom_data DEPENDS "${TOPO_ROM_DATA}")

# The kernel: header-only, over bits<W> natively or sym<W> for the generator.
add_library(topo_kernel INTERFACE)
target_include_directories(topo_kernel INTERFACE include "${TOPO_GENERATED_DIR}")
target_link_libraries(topo_kernel INTERFACE topo_spec)  # topo/timing_contract.hpp
add_dependencies(topo_kernel topo_rom_data)

# Netlist recording, the Verilog writer (with the instantiation include), the AIGER writer
# and the netlist interpreter.
add_library(topo_netlist STATIC gen/netlist.cpp gen/constant_bits.cpp gen/verilog.cpp gen/instance.cpp
  gen/interpret.cpp gen/aiger.cpp)
target_include_directories(topo_netlist PUBLIC include gen)
target_link_libraries(topo_netlist PUBLIC topo_kernel)
topo_warnings(topo_netlist)

# The deliberately broken copies of the core (topo-rtlgen --mutate), as netlist transformations.
add_library(topo_mutate STATIC gen/mutate.cpp gen/mutants.cpp)
target_link_libraries(topo_mutate PUBLIC topo_netlist)
topo_warnings(topo_mutate)

add_executable(topo-rtlgen gen/rtlgen.cpp)
target_link_libraries(topo-rtlgen PRIVATE topo_mutate topo_netlist topo_file_hash topo_core Boost::program_options)
topo_warnings(topo-rtlgen)
topo_tool(topo-rtlgen)

# The inputs of the generated Verilog besides topo-rtlgen itself (which the kernel, its
# configuration and the generator are compiled into): the tables. The file names them and the
# netlist by content (SHA-256), never a source file.
set(TOPO_RTL_INPUTS ${TOPO_TABLE_FILES})

set(TOPO_RTL_CLOCKS ${TOPO_SUPPORTED_CLOCKS_MHZ})  # sim/CMakeLists.txt: the one list
set(TOPO_RTL_GENERATED_DIR "${CMAKE_BINARY_DIR}/rtl_generated")
set(TOPO_RTL_GENERATED "")
foreach(mhz ${TOPO_RTL_CLOCKS})
  list(APPEND TOPO_RTL_GENERATED "${TOPO_RTL_GENERATED_DIR}/topo_veto_core_${mhz}mhz.v"
    "${TOPO_RTL_GENERATED_DIR}/topo_veto_core_${mhz}mhz_inst.vh")
endforeach()
add_custom_command(
  OUTPUT ${TOPO_RTL_GENERATED}
  COMMAND ${CMAKE_COMMAND} -E make_directory "${TOPO_RTL_GENERATED_DIR}"
  COMMAND topo-rtlgen --out-dir "${TOPO_RTL_GENERATED_DIR}"
  DEPENDS topo-rtlgen ${TOPO_RTL_INPUTS}
  COMMENT "Recording the kernel into Verilog"
  VERBATIM)
add_custom_target(topo_rtl_generated ALL DEPENDS ${TOPO_RTL_GENERATED})

# The board's register map generator (board/CMakeLists.txt runs it on board/'s description).
add_library(topo_regmap STATIC gen/regmap.cpp)
target_include_directories(topo_regmap PUBLIC gen)
# The board interface and the timing contract: the core's controls and mode codes.
target_link_libraries(topo_regmap PUBLIC topo_spec)
topo_warnings(topo_regmap)
add_executable(topo-regmap gen/regmap_main.cpp)
target_link_libraries(topo-regmap PRIVATE topo_regmap topo_file_hash topo_core Boost::program_options)
topo_warnings(topo-regmap)
topo_tool(topo-regmap)

# The UART slow-control protocol's generator (board/CMakeLists.txt runs it on board/'s
# description).
add_library(topo_uartproto STATIC gen/uartproto.cpp)
target_link_libraries(topo_uartproto PUBLIC topo_regmap)
topo_warnings(topo_uartproto)
add_executable(topo-uartproto gen/uartproto_main.cpp)
target_link_libraries(topo-uartproto PRIVATE topo_uartproto topo_file_hash topo_core
  Boost::program_options)
topo_warnings(topo-uartproto)
topo_tool(topo-uartproto)

# Copies freshly generated Verilog over rtl/ (run after changing the kernel or the tables).
# rtl/ is made from tables/ only: in a build of another set (-DTOPO_TABLES_DIR) it refuses.
if(TOPO_OTHER_TABLES)
  add_custom_target(regen-rtl
    COMMAND ${CMAKE_COMMAND} -E echo "regen-rtl: this build's core is made from ${TOPO_TABLES_DIR}; rtl/ holds the core of tables/ only"
    COMMAND ${CMAKE_COMMAND} -E false
    VERBATIM)
else()
  add_custom_target(regen-rtl
    COMMAND ${CMAKE_COMMAND} -E copy ${TOPO_RTL_GENERATED} "${CMAKE_SOURCE_DIR}/rtl/"
    DEPENDS ${TOPO_RTL_GENERATED}
    COMMENT "Updating rtl/ from the kernel (board/ and docs/board.md through regen-board)")
endif()

set(TOPO_RTL_CLOCKS ${TOPO_RTL_CLOCKS} PARENT_SCOPE)
set(TOPO_RTL_GENERATED_DIR ${TOPO_RTL_GENERATED_DIR} PARENT_SCOPE)
set(TOPO_RTL_INPUTS ${TOPO_RTL_INPUTS} PARENT_SCOPE)

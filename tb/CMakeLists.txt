# tb/: the co-simulation. The committed Verilog under rtl/ (what goes onto the board) is
# Verilated and run in lockstep with the native kernel and the golden cycle reference.

# What drives and checks the models of the board: the continuous-time stimulus and its
# scenarios, the sampler, the prescaler model and the lockstep driver (topo_tb; it needs the
# specification and the reference only, not the firmware).
add_library(topo_tb STATIC
  src/stimulus/stimulus.cpp
  src/stimulus/random_processes.cpp
  src/stimulus/edge_cases.cpp
  src/stimulus/faults.cpp
  src/stimulus/scenarios.cpp
  src/sampler.cpp
  src/prescaler.cpp
  src/lockstep.cpp
)
target_include_directories(topo_tb PUBLIC include)
target_link_libraries(topo_tb PUBLIC topo_ref topo_core nlohmann_json::nlohmann_json)
topo_warnings(topo_tb)

find_package(Threads REQUIRED)

add_library(topo_rtl_models STATIC src/models.cpp)
# Each core twice: as it runs fastest, and with FST tracing for waveforms (Verilator's verilate()
# at configure time, with the project's arguments, cmake/TopoVerilate.cmake).
foreach(mhz ${TOPO_SUPPORTED_CLOCKS_MHZ})
  verilate(topo_rtl_models
    SOURCES "${CMAKE_SOURCE_DIR}/rtl/topo_veto_core_${mhz}mhz.v"
    TOP_MODULE topo_veto_core_${mhz}mhz
    PREFIX Vtopo_veto_core_${mhz}mhz
    VERILATOR_ARGS ${TOPO_VERILATOR_ARGS} ${TOPO_VERILATOR_COVERAGE_ARGS})
  verilate(topo_rtl_models
    SOURCES "${CMAKE_SOURCE_DIR}/rtl/topo_veto_core_${mhz}mhz.v"
    TOP_MODULE topo_veto_core_${mhz}mhz
    PREFIX Vtopo_veto_core_${mhz}mhz_traced
    TRACE_FST
    VERILATOR_ARGS ${TOPO_VERILATOR_ARGS} ${TOPO_VERILATOR_COVERAGE_ARGS})
endforeach()
# The cores by clock for models.cpp (VerilatedCore<MHz>::fast and ::traced).
set(TOPO_CORE_INCLUDES "")
set(TOPO_CORE_TYPES "")
foreach(mhz ${TOPO_SUPPORTED_CLOCKS_MHZ})
  set(v Vtopo_veto_core_${mhz}mhz)
  string(APPEND TOPO_CORE_INCLUDES "#include \"${v}.h\"\n#include \"${v}_traced.h\"\n")
  string(APPEND TOPO_CORE_TYPES "template <>\nstruct VerilatedCore<${mhz}> {\n"
    "  using fast = ${v};\n  using traced = ${v}_traced;\n};\n")
endforeach()
configure_file(src/verilated_cores.hpp.in "${CMAKE_CURRENT_BINARY_DIR}/generated/verilated_cores.hpp"
  @ONLY)
target_include_directories(topo_rtl_models PUBLIC include)
target_include_directories(topo_rtl_models PRIVATE "${CMAKE_CURRENT_BINARY_DIR}/generated")
target_link_libraries(topo_rtl_models PUBLIC topo_tb topo_kernel Threads::Threads)

add_executable(topo-cosim src/topo_cosim.cpp)
target_link_libraries(topo-cosim PRIVATE topo_rtl_models Boost::program_options)
topo_warnings(topo-cosim)
topo_tool(topo-cosim)

# Benchmark: lockstep speed, each model alone, and Icarus Verilog on the same RTL and stimulus.
find_program(IVERILOG_BIN iverilog REQUIRED)
find_program(VVP_BIN vvp REQUIRED)
add_executable(topo-bench-cosim src/bench_cosim.cpp)
target_link_libraries(topo-bench-cosim PRIVATE topo_rtl_models Boost::program_options)
# valgrind's callgrind counts the instructions per cycle of --instructions.
find_program(VALGRIND_BIN valgrind REQUIRED)
target_compile_definitions(topo-bench-cosim PRIVATE TOPO_IVERILOG="${IVERILOG_BIN}"
  TOPO_VVP="${VVP_BIN}" TOPO_VALGRIND="${VALGRIND_BIN}" TOPO_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
topo_warnings(topo-bench-cosim)
topo_tool(topo-bench-cosim)

if(TOPO_COVERAGE)
  # The coverage build (cmake/TopoCoverage.cmake): the cores' generated C++ and Verilator's
  # runtime are not the project's C++, so no gcov and -O3; every RtlModel hands its counts to
  # the collection, which writes them into the raw folder.
  get_target_property(rtl_model_sources topo_rtl_models SOURCES)
  foreach(src ${rtl_model_sources})
    if(src MATCHES "/Vtopo_veto_core_[^/]*\\.cpp$" OR src MATCHES "^${VERILATOR_ROOT}/include/")
      set_source_files_properties("${src}" PROPERTIES COMPILE_OPTIONS
        "${TOPO_COVERAGE_NOT_PROJECT_OPTIONS}")
    endif()
  endforeach()
  # The collection is part of the models' library (it calls Verilator's coverage runtime, which
  # is in there too); measurement machinery, not measured itself.
  target_sources(topo_rtl_models PRIVATE src/verilated_coverage.cpp)
  set_source_files_properties(src/verilated_coverage.cpp PROPERTIES
    COMPILE_OPTIONS "${TOPO_COVERAGE_NOT_PROJECT_OPTIONS}"
    COMPILE_DEFINITIONS "TOPO_VERILATED_COVERAGE_DIR=\"${TOPO_COVERAGE_RAW_DIR}\"")
  target_compile_definitions(topo_rtl_models PUBLIC TOPO_COVERAGE=1)
endif()

if(TOPO_SANITIZE)
  # The code Verilator writes for the cores and its runtime (verilated*.cpp, with gtkwave's FST
  # writer, which stores to unaligned addresses by design) are not the project's C++: they build
  # without the sanitizers, at -O3, as in the plain build. The project's side of the models
  # (models.cpp, the lockstep, the native kernel) keeps every check. The board, mutant and
  # tests/hls models are built by Verilator's own makefiles and so are never instrumented.
  get_target_property(rtl_model_sources topo_rtl_models SOURCES)
  foreach(src ${rtl_model_sources})
    if(src MATCHES "/Vtopo_veto_core_[^/]*\\.cpp$" OR src MATCHES "^${VERILATOR_ROOT}/include/")
      set_source_files_properties("${src}" PROPERTIES COMPILE_OPTIONS "-fno-sanitize=all;-O3")
    endif()
  endforeach()
  # Verilator's trace code (verilated_trace.h, chgQData) reads a 64-bit signal from its
  # 32-bit-aligned trace buffer by design, and models.cpp includes it: the alignment check alone
  # is off for that file's target.
  target_compile_options(topo_rtl_models PRIVATE -fno-sanitize=alignment)
endif()

# Draws the board's mutants with Yosys's `mutate` and writes them into one netlist behind the
# selector `mutsel` (cmake -P, run by the build; see CMakeLists.txt beside this file).
#   -DYOSYS=<yosys> -DSOURCE_DIR=<source root> -DOUT_DIR=<folder>
#   -DCOUNT=<mutants> -DSEED=<seed> -DSEL_BITS=<width of mutsel>
#   -DSOURCES=<board sources, relative to SOURCE_DIR, |-separated> -DBLACKBOX=<the core, relative>
#   -DINCLUDE_DIRS=<relative, |-separated>
# Writes in OUT_DIR:
#   board_mutants.v         the board's modules with every mutant, active when mutsel == id
#                           (0: none), the board top renamed topo_veto_board_mutated (the
#                           model's top is board_mutants_top.sv.in); the core is not in it (a black box here: its module is
#                           the committed rtl/ file, read beside this netlist)
#   board_mutants_list.txt  Yosys's list (`mutate -list`, filtered, see 2.), one mutant a line,
#                           id = line number
#   board_mutants.inc       the list as C++ initializers {id, module, kind, signal}
#   board_mutants.json      the same as JSON
# Yosys runs in SOURCE_DIR on relative paths, so that the list (which names source locations)
# does not depend on where the tree is checked out.
include("${CMAKE_CURRENT_LIST_DIR}/../../../cmake/TopoScript.cmake")
topo_script_require(YOSYS SOURCE_DIR OUT_DIR COUNT SEED SEL_BITS SOURCES BLACKBOX INCLUDE_DIRS)
string(REPLACE "|" ";" sources "${SOURCES}")
string(REPLACE "|" ";" include_dirs "${INCLUDE_DIRS}")
math(EXPR max_id "(1 << ${SEL_BITS}) - 1")
if(COUNT GREATER max_id)
  message(FATAL_ERROR "COUNT ${COUNT} mutants do not fit a ${SEL_BITS}-bit mutsel (at most ${max_id})")
endif()
file(MAKE_DIRECTORY "${OUT_DIR}")

set(read "read_verilog -lib ${BLACKBOX}\nread_verilog -sv")
foreach(dir ${include_dirs})
  string(APPEND read " -I${dir}")
endforeach()
foreach(src ${sources})
  string(APPEND read " ${src}")
endforeach()
string(APPEND read "\nhierarchy -check -top topo_veto_board\n")

# 1. The parametrised modules' names ($paramod\<module>\<Param>=s32'<binary>), to give them
# readable ones (<module>_<param><decimal>, e.g. topo_veto_board_counter_w32) before the list
# is drawn: the list names them, and the model's configuration (board_mutants.vlt) too.
file(WRITE "${OUT_DIR}/modules.ys" "${read}tee -q -o ${OUT_DIR}/modules.txt ls\n")
topo_script_run(${CMAKE_COMMAND} -E chdir "${SOURCE_DIR}" "${YOSYS}" -q "${OUT_DIR}/modules.ys")
file(STRINGS "${OUT_DIR}/modules.txt" module_lines REGEX "\\$paramod")
set(renames "")
foreach(line ${module_lines})
  string(STRIP "${line}" name)
  if(NOT name MATCHES "^\\$paramod\\\\([A-Za-z0-9_]+)\\\\([A-Za-z]+)=s32'([01]+)$")
    message(FATAL_ERROR "gen_board_mutants: a parametrised module with more than one parameter "
      "or of an unexpected form: ${name}")
  endif()
  set(module "${CMAKE_MATCH_1}")
  string(TOLOWER "${CMAKE_MATCH_2}" param)
  set(bits "${CMAKE_MATCH_3}")
  set(value 0)
  string(LENGTH "${bits}" n)
  math(EXPR last "${n} - 1")
  foreach(i RANGE ${last})
    string(SUBSTRING "${bits}" ${i} 1 bit)
    math(EXPR value "${value} * 2 + ${bit}")
  endforeach()
  string(SUBSTRING "${param}" 0 1 p)
  set(new "${module}_${p}${value}")
  string(APPEND renames "rename ${name} ${new}\nchtype -map ${name} ${new}\n")
endforeach()

# 2. The list: Yosys's even sampling over every module's mutation candidates (each module
# once, however often it is instantiated). Left out: mutations of a flip-flop's clock or
# asynchronous reset input (-port CLK, ARST; a handful in a draw): they make a clock of a gate's
# output, and Verilator then re-evaluates the whole model's logic at every change of it, for
# every mutant of the one model (several times slower). More are drawn than asked for, those
# dropped, the first COUNT kept and numbered 1..COUNT.
math(EXPR draw "${COUNT} + ${COUNT} / 20 + 10")
set(drawn "${OUT_DIR}/board_mutants_drawn.txt")
file(WRITE "${OUT_DIR}/draw.ys" "${read}proc\nopt_clean\n${renames}"
  "mutate -list ${draw} -seed ${SEED} -ctrl mutsel ${SEL_BITS} 1 -o ${drawn}\n")
topo_script_run(${CMAKE_COMMAND} -E chdir "${SOURCE_DIR}" "${YOSYS}" -q "${OUT_DIR}/draw.ys")
file(STRINGS "${drawn}" drawn_lines)
set(kept "")
set(n 0)
foreach(line ${drawn_lines})
  if(n EQUAL COUNT)
    break()
  endif()
  if(line MATCHES " -port (CLK|ARST) ")
    continue()
  endif()
  math(EXPR n "${n} + 1")
  string(REGEX REPLACE "^mutate -ctrl mutsel ${SEL_BITS} [0-9]+ " "mutate -ctrl mutsel ${SEL_BITS} ${n} "
    line "${line}")
  string(APPEND kept "${line}\n")
endforeach()
if(NOT n EQUAL COUNT)
  message(FATAL_ERROR "gen_board_mutants: ${n} mutants left of ${draw} drawn, ${COUNT} asked for")
endif()
set(list "${OUT_DIR}/board_mutants_list.txt")
file(WRITE "${list}" "${kept}")
# The netlist's nets one bit each (splitnets; seg_d, which the runner may force, kept whole):
# Yosys assigns a vector's bits from different cells, which Verilator takes for combinational
# loops through the vector and re-evaluates until they settle, many times slower.
# Every part-select read of a variable offset ($shiftx) becomes a right shift ($shr, the offset
# unsigned): a read out of range gives 0 instead of x. Verilator would otherwise take the
# offset's low bits only, so that a mutant that moves a read out of range (an undefined read
# data word in Yosys's semantics, which synthesis may resolve to anything) would read the
# unmutated word in the model and survive every check; a read in range is the same. (The
# whole board's proof reads this netlist too: it takes such a read as 0, as the bench does.)
file(WRITE "${OUT_DIR}/mutate.ys" "${read}proc\nopt_clean\n${renames}"
  "script ${list}\nopt_clean\n"
  "setparam -set B_SIGNED 0 t:$shiftx\nchtype -map $shiftx $shr t:$shiftx\n"
  "splitnets w:* w:seg_d %d\nopt_clean\n"
  "rename topo_veto_board topo_veto_board_mutated\n"
  "write_verilog -noattr ${OUT_DIR}/board_mutants.v.tmp\n")
topo_script_run(${CMAKE_COMMAND} -E chdir "${SOURCE_DIR}" "${YOSYS}" -q "${OUT_DIR}/mutate.ys")

# 3. The records. Each line: mutate -ctrl mutsel W <id> -mode <kind> -module <m> -cell <c>
# -port <p> -portbit <b> [-ctrlbit <b>] [-wire <w> -wirebit <b>] -src ...
file(STRINGS "${list}" lines)
list(LENGTH lines got)
if(NOT got EQUAL COUNT)
  message(FATAL_ERROR "gen_board_mutants: Yosys listed ${got} mutants, ${COUNT} asked for")
endif()
set(hash_note "")
foreach(src ${sources} ${BLACKBOX})
  file(SHA256 "${SOURCE_DIR}/${src}" h)
  string(APPEND hash_note " ${src} sha256 ${h};")
endforeach()
set(inc "// Generated by tests/board/mutants/gen_board_mutants.cmake (Yosys mutate -list ${COUNT} -seed ${SEED}) from:${hash_note} do not edit.\n")
set(json "{\n  \"generator\": \"tests/board/mutants/gen_board_mutants.cmake\",\n  \"count\": ${COUNT},\n  \"seed\": ${SEED},\n  \"mutants\": [\n")
set(expect 1)
foreach(line ${lines})
  string(REGEX REPLACE " -src .*$" "" head "${line}")
  separate_arguments(words UNIX_COMMAND "${head}")
  set(f_id "")
  set(f_mode "")
  set(f_module "")
  set(f_cell "")
  set(f_port "")
  set(f_portbit "")
  set(f_wire "")
  set(f_wirebit "")
  list(LENGTH words nw)
  math(EXPR nw1 "${nw} - 1")
  foreach(i RANGE 0 ${nw1})
    list(GET words ${i} w)
    math(EXPR j "${i} + 1")
    if(j LESS nw)
      list(GET words ${j} v)
    else()
      set(v "")
    endif()
    if(w STREQUAL "-ctrl")
      math(EXPR k "${i} + 3")
      list(GET words ${k} f_id)
    elseif(w MATCHES "^-(mode|module|cell|port|portbit|wire|wirebit)$")
      set(f_${CMAKE_MATCH_1} "${v}")
    endif()
  endforeach()
  if(NOT f_id EQUAL expect OR f_mode STREQUAL "" OR f_module STREQUAL "")
    message(FATAL_ERROR "gen_board_mutants: ${list}: mutant ${expect}: cannot read: ${line}")
  endif()
  if(NOT f_wire STREQUAL "")
    set(signal "${f_wire}[${f_wirebit}]")
  else()
    set(signal "${f_cell}.${f_port}[${f_portbit}]")
  endif()
  string(REPLACE "\\" "\\\\" signal "${signal}")
  string(REPLACE "\"" "\\\"" signal "${signal}")
  string(APPEND inc "{${f_id}, \"${f_module}\", \"${f_mode}\", \"${signal}\"},\n")
  set(sep ",")
  if(expect EQUAL COUNT)
    set(sep "")
  endif()
  string(APPEND json "    {\"id\": ${f_id}, \"module\": \"${f_module}\", \"kind\": \"${f_mode}\", \"signal\": \"${signal}\"}${sep}\n")
  math(EXPR expect "${expect} + 1")
endforeach()
string(APPEND json "  ]\n}\n")
file(WRITE "${OUT_DIR}/board_mutants.inc.tmp" "${inc}")
file(WRITE "${OUT_DIR}/board_mutants.json.tmp" "${json}")
# Only complete outputs replace the previous ones.
foreach(f board_mutants.v board_mutants.inc board_mutants.json)
  file(RENAME "${OUT_DIR}/${f}.tmp" "${OUT_DIR}/${f}")
endforeach()

# For the reproducibility test: the same as a previous draw (-DCOMPARE_WITH=<its OUT_DIR>).
if(DEFINED COMPARE_WITH)
  # (The netlist itself is not compared: Yosys writes some of its assignments in another order
  # from run to run.)
  foreach(f board_mutants_list.txt board_mutants.inc)
    execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files "${OUT_DIR}/${f}" "${COMPARE_WITH}/${f}"
      RESULT_VARIABLE differ)
    if(NOT differ EQUAL 0)
      message(FATAL_ERROR "gen_board_mutants: ${OUT_DIR}/${f} differs from ${COMPARE_WITH}/${f}: "
        "the same seed drew another list")
    endif()
  endforeach()
  message(STATUS "gen_board_mutants: the same ${COUNT} mutants as in ${COMPARE_WITH}")
endif()
